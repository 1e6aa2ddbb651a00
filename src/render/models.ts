// Where a bundled model's file is, and the grey box that stands in for a model this browser does
// not have. (The editor fetches bundled models: fetched-models.ts; the player builds them: model-recipes.ts.)
import { BoxGeometry, type BufferGeometry } from 'three';
import modelCatalog from '../engine/model-catalog.json';
import { boxSize, type LatticeBox } from '../engine/ffd';
import { assetUrl } from './assets';

export const PLACEHOLDER_COLOR = '#9ea3ab';

export function modelUrl(model: string): string {
  const file = (modelCatalog as Record<string, { file: string }>)[model]?.file ?? `models/${model}.glb`;
  return assetUrl(file);
}

/** A box of the model's size, subdivided so the lattice bends it visibly. */
export function placeholderGeometry(box: LatticeBox): BufferGeometry {
  const geometry = new BoxGeometry(boxSize(box, 0), boxSize(box, 1), boxSize(box, 2), 6, 6, 6);
  geometry.translate((box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2);
  return geometry;
}
