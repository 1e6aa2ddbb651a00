// A baked scene (gltf-bake.ts) as a binary glTF file, by three's GLTFExporter. The exporter reads
// its buffers back through Blob and FileReader, which browsers have (Node tests polyfill FileReader).
import type { AnimationClip, Object3D } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';

export async function exportGlb(scene: Object3D, clips: readonly AnimationClip[]): Promise<ArrayBuffer> {
  // glTF wants at least one channel per animation: a scene where nothing moves gets none.
  const animations = clips.filter((clip) => clip.tracks.length > 0);
  const result = await new GLTFExporter().parseAsync(scene, { binary: true, animations, trs: true });
  if (!(result instanceof ArrayBuffer)) throw new Error('GLTFExporter returned JSON where a binary glTF was asked for');
  return result;
}
