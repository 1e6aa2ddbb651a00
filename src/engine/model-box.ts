// The lattice box of an object's model: a bundled model's comes from the catalog, a custom
// model's travels in the document (so the lattice, and a missing model's placeholder, keep it).
import type { LatticeBox } from './ffd';
import modelCatalog from './model-catalog.json';
import { CUSTOM_MODEL, type SceneObject } from './schema';

const catalog = modelCatalog as Record<string, { min: number[]; max: number[] } | undefined>;

export function objectBox(object: Pick<SceneObject, 'model' | 'custom'>): LatticeBox {
  if (object.model === CUSTOM_MODEL && object.custom) return { min: object.custom.min, max: object.custom.max };
  const entry = catalog[object.model];
  if (!entry) throw new Error(`unknown model "${object.model}"`);
  return { min: entry.min as unknown as LatticeBox['min'], max: entry.max as unknown as LatticeBox['max'] };
}
