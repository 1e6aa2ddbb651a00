// How far a bending lattice writer (bend, follow through, anticipation, arc) may bend: the one rule
// that keeps each of them invertible on its own (DESIGN.md "Geometry stays invertible").
//
// A slice stack bent onto a circle of radius r maps a point at a distance a towards the centre of
// the circle to radius r − a: the local volume scales by 1 − a/r, and the stack folds (turns inside
// out) where a reaches r. So the radius is kept at least FOLD_MARGIN times the object's thickness
// on the inner side of the bend: the Jacobian stays above 1 − 1/FOLD_MARGIN there.
// The 4×4×4 lattice is one cubic Bézier volume: its control points on the circle only approximate
// the arc between them (the body shortens along the bend, its cross-sections shrink), well while
// neighbouring layers turn by a small angle, badly past it; so the turn between two neighbouring
// layers is kept within MAX_LAYER_TURN.
// A bend whose neutral line is off the object's middle (a bottom centre bending up) changes the
// volume by 1 − κ·ā (ā the mean distance towards the centre of the circle): kept within VOLUME_SHIFT.

/** The bend's radius stays at least this many times the object's thickness on its inner side. */
export const FOLD_MARGIN = 1.5;
/** The largest turn between two neighbouring lattice layers (radians): 75° over the whole lattice. */
export const MAX_LAYER_TURN = (25 * Math.PI) / 180;
/** The largest volume change a bend off the object's middle makes on its own. */
export const VOLUME_SHIFT = 0.1;

/**
 * The largest curvature (1 / radius, ≥ 0) a bend may take towards a side where the object reaches
 * `inner` beyond the neutral line (≤ 0 when it does not), with mean distance `mean` towards it and
 * its layers `spacing` apart along the length.
 */
export function curvatureLimit(inner: number, mean: number, spacing: number): number {
  let limit = MAX_LAYER_TURN / Math.max(spacing, 1e-9);
  if (inner > 0) limit = Math.min(limit, 1 / (FOLD_MARGIN * inner));
  if (mean !== 0) limit = Math.min(limit, VOLUME_SHIFT / Math.abs(mean));
  return limit;
}
