// The grey box that stands in for a model this browser does not have. (The bundled models are
// built from their recipes: built-models.ts.)
import { BoxGeometry, type BufferGeometry } from 'three';
import { boxSize, type LatticeBox } from '../engine/ffd';

export const PLACEHOLDER_COLOR = '#9ea3ab';

/** A box of the model's size, subdivided so the lattice bends it visibly. */
export function placeholderGeometry(box: LatticeBox): BufferGeometry {
  const geometry = new BoxGeometry(boxSize(box, 0), boxSize(box, 1), boxSize(box, 2), 6, 6, 6);
  geometry.translate((box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2);
  return geometry;
}
