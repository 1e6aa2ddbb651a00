// paper §4.1: a motion path is a 3D spline through the user's vertices whose Smoothness controls
// the curvature between two vertices (0 makes straight segments). three's CatmullRomCurve3 does
// the spline: its tension scales the vertex tangents, so tension 0 gives straight segments and
// 0.5 the classic Catmull–Rom. The path is baked once per document into samples evenly spaced by
// arc length, so per-frame sampling is a table lookup that allocates nothing.
import { CatmullRomCurve3, Vector3 } from 'three';
import type { MotionPath } from './schema';

export const PATH_SAMPLES = 512;

export interface BakedPath {
  /** PATH_SAMPLES points evenly spaced by arc length, xyz each. */
  points: Float32Array;
  /** Unit tangents at the same samples. */
  tangents: Float32Array;
  length: number;
}

export function bakePath(path: MotionPath): BakedPath {
  const curve = new CatmullRomCurve3(
    path.points.map(([x, y, z]) => new Vector3(x, y, z)),
    path.closed,
    'catmullrom',
    0.5 * path.smoothness,
  );
  // Enough divisions for an accurate arc length, capped so a hostile 2000-point path stays cheap.
  curve.arcLengthDivisions = Math.min(20_000, Math.max(200, path.points.length * 40));
  const points = new Float32Array(PATH_SAMPLES * 3);
  const tangents = new Float32Array(PATH_SAMPLES * 3);
  const point = new Vector3();
  for (let i = 0; i < PATH_SAMPLES; i++) {
    curve.getPointAt(i / (PATH_SAMPLES - 1), point);
    point.toArray(points, i * 3);
  }
  // Tangents by central differences of the samples: robust at straight-segment corners, where
  // the spline's own derivative vanishes when Smoothness is 0.
  const tangent = new Vector3();
  for (let i = 0; i < PATH_SAMPLES; i++) {
    const a = path.closed ? (i - 1 + PATH_SAMPLES) % PATH_SAMPLES : Math.max(0, i - 1);
    const b = path.closed ? (i + 1) % PATH_SAMPLES : Math.min(PATH_SAMPLES - 1, i + 1);
    tangent.fromArray(points, b * 3).sub(point.fromArray(points, a * 3));
    if (tangent.lengthSq() === 0) tangent.set(1, 0, 0);
    tangent.normalize().toArray(tangents, i * 3);
  }
  return { points, tangents, length: curve.getLength() };
}

/** Position and tangent at progress u ∈ [0, 1] along the path's length. Allocation-free. */
export function samplePath(path: BakedPath, u: number, position: Vector3, tangent?: Vector3): void {
  const x = (u < 0 ? 0 : u > 1 ? 1 : u) * (PATH_SAMPLES - 1);
  const i = Math.min(Math.floor(x), PATH_SAMPLES - 2);
  const f = x - i;
  const a = i * 3, b = a + 3;
  const p = path.points;
  position.set(p[a]! + (p[b]! - p[a]!) * f, p[a + 1]! + (p[b + 1]! - p[a + 1]!) * f, p[a + 2]! + (p[b + 2]! - p[a + 2]!) * f);
  if (tangent) {
    const t = path.tangents;
    tangent.set(t[a]! + (t[b]! - t[a]!) * f, t[a + 1]! + (t[b + 1]! - t[a + 1]!) * f, t[a + 2]! + (t[b + 2]! - t[a + 2]!) * f).normalize();
  }
}
