// The geometry each object is drawn with: a bundled model's mesh (public/models/<name>.glb), or a
// model the user brought (by content hash, from this browser's store), or a grey box of the
// model's size standing in for one this browser does not have.
import { BoxGeometry, type BufferGeometry, type Mesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import modelCatalog from '../engine/model-catalog.json';
import { boxSize, type LatticeBox } from '../engine/ffd';
import { assetUrl } from './assets';

export const PLACEHOLDER_COLOR = '#9ea3ab';

export function modelUrl(model: string): string {
  const file = (modelCatalog as Record<string, { file: string }>)[model]?.file ?? `models/${model}.glb`;
  return assetUrl(file);
}

const bundled = new Map<string, Promise<BufferGeometry>>();

/** A bundled model's geometry, loaded once per page however many renders use it. */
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

/** A box of the model's size, subdivided so the lattice bends it visibly. */
export function placeholderGeometry(box: LatticeBox): BufferGeometry {
  const geometry = new BoxGeometry(boxSize(box, 0), boxSize(box, 1), boxSize(box, 2), 6, 6, 6);
  geometry.translate((box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2);
  return geometry;
}
