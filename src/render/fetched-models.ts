// The editor's bundled models: each GLB in public/models/ (what `npm run models` writes from
// model-recipes.ts), fetched and parsed once per page however many renders use it.
import type { BufferGeometry, Mesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { modelUrl } from './models';

const bundled = new Map<string, Promise<BufferGeometry>>();

/** A bundled model's geometry (shared: callers must not change it). */
export function loadBundledGeometry(model: string): Promise<BufferGeometry> {
  let entry = bundled.get(model);
  if (!entry) {
    entry = new GLTFLoader().loadAsync(modelUrl(model)).then((gltf) => {
      const mesh = gltf.scene.getObjectByName(model) as Mesh | undefined;
      if (!mesh?.geometry) throw new Error(`(model): the bundled model “${model}” holds no mesh of that name`);
      return mesh.geometry;
    });
    entry.catch(() => bundled.delete(model));
    bundled.set(model, entry);
  }
  return entry;
}
