// The player builds the bundled models from their recipes rather than fetching the GLBs the
// editor loads (the same geometry: tests/unit/model-recipes.test.ts), so its one script plays a
// scene wherever it is served from, and it needs no glTF loader.
import type { BufferGeometry } from 'three';
import { buildBundledModel } from '../render/model-recipes';

const built = new Map<string, BufferGeometry>();

export async function builtModel(model: string): Promise<BufferGeometry> {
  let geometry = built.get(model);
  if (!geometry) built.set(model, (geometry = buildBundledModel(model)));
  return geometry;
}
