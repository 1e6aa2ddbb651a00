// The bundled models, built in the page from their recipes (model-recipes.ts), once per model
// however many views use them: the editor's viewport, the exports and the player all draw these,
// and the collision proxies are built from the same recipes. Nothing is fetched, and no glTF loader
// is in the first load (it loads when a person brings a model of their own).
import type { BufferGeometry } from 'three';
import { buildBundledModel } from './model-recipes';

const built = new Map<string, BufferGeometry>();

/** A bundled model's geometry (shared: callers must not change it). */
export function bundledGeometry(model: string): BufferGeometry {
  let geometry = built.get(model);
  if (!geometry) built.set(model, (geometry = buildBundledModel(model)));
  return geometry;
}
