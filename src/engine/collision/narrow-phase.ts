// The narrow phase between two colliders: whether they touch, and the contact's point and normal
// (paper §4.1) from the triangle pairs pair-search.ts finds. The normal comes from the proxies'
// smooth normals (surface.ts), not their facets': a facet's normal is off by up to half the angle
// between its corners' normals. No double crosses a call (see engine/unboxed.ts).
import { Vector3 } from 'three';
import type { Collider } from './collider';
import { found, MAX_CROSSINGS, MAX_NEAR, searchLimits, searchPairs, TIE } from './pair-search';
import { Surface, surfaceAt } from './surface';

/**
 * Proxies closer than this share of the smaller one's size touch. A ball rolling on the floor, or
 * landing on it at a path's vertex, is tangent to it: without a gap its contacts would flicker.
 */
export const CONTACT_GAP_SHARE = 0.02;

/** The world distance within which a and b touch when neither moves. */
export function contactGap(a: Collider, b: Collider): number {
  a.prepare();
  b.prepare();
  return CONTACT_GAP_SHARE * Math.min(a.boxExtent, b.boxExtent);
}

/** How long a frame is (an object, so no double crosses a call; a class: see pair-search.ts's PairsFound). */
export class FrameTiming {
  /** Half a frame, in seconds: a frame's contacts are those within it of the frame's time. */
  halfFrame = 0.5;
}
class PairFrame {
  /** The pair being tested: its contact gap, and half a frame. */
  gap = 0.5;
  halfFrame = 0.5;
}
const frame = new PairFrame();

export interface ContactGeometry {
  /** World position of the contact. */
  point: Vector3;
  /**
   * World unit normal, pointing from b towards a: both surfaces' smooth normals there, each
   * weighted by its radius of curvature (a floor's flat face outweighs a ball; two balls' normals,
   * off the same way where their facets meet, cancel each other's error).
   */
  normal: Vector3;
  /** Whether the proxies overlap (else they are near enough: see contactBetween). */
  penetrating: boolean;
}

/** Where a contact is sampled: a's triangle, b's, a point on each (xyz, xyz), and a weight. */
const MAX_SAMPLES = 2 * Math.max(MAX_CROSSINGS, MAX_NEAR);
const samples = { count: 0, a: new Int32Array(MAX_SAMPLES), b: new Int32Array(MAX_SAMPLES), points: new Float64Array(6 * MAX_SAMPLES), weight: new Float64Array(MAX_SAMPLES) };
const surfaceA = new Surface(), surfaceB = new Surface();
const onA = new Vector3(), onB = new Vector3();

/**
 * Whether a and b touch in a frame: overlap, or come within the gap at some moment within half a
 * frame of it (by their velocities along the line between their nearest points, so a ball that
 * touches the floor between two frames is seen at the nearer one, and one that glides past a wall
 * is not). If so, writes where and which way to `out`.
 */
export function contactBetween(a: Collider, b: Collider, out: ContactGeometry, timing?: FrameTiming): boolean {
  a.prepare();
  b.prepare();
  const gap = (frame.gap = CONTACT_GAP_SHARE * Math.min(a.boxExtent, b.boxExtent));
  const halfFrame = (frame.halfFrame = timing ? timing.halfFrame : 0);
  // The farthest apart a and b can be and still touch: the gap, plus how far their speeds could close it.
  searchLimits.reach = gap + (a.speed + b.speed) * halfFrame;
  searchPairs(a, b);
  out.penetrating = found.crossings > 0;
  if (out.penetrating) sampleCrossings();
  else if (!sampleNear(a, b)) return false;
  placeContact(a, b, out);
  return true;
}

/** Samples where the proxies cross: both ends of every crossing segment, weighted by its length. */
function sampleCrossings(): void {
  const segment = found.crossingSegment;
  samples.count = 0;
  for (let c = 0; c < found.crossings; c++) {
    const o = 6 * c;
    const dx = segment[o + 3]! - segment[o]!, dy = segment[o + 4]! - segment[o + 1]!, dz = segment[o + 5]! - segment[o + 2]!;
    // A segment of no length (triangles touching at a point) still counts, a little.
    const half = Math.sqrt(dx * dx + dy * dy + dz * dz) / 2 + 1e-9;
    for (let end = 0; end < 2; end++) {
      const s = samples.count++;
      samples.a[s] = found.crossingA[c]!;
      samples.b[s] = found.crossingB[c]!;
      for (let i = 0; i < 3; i++) samples.points[6 * s + i] = samples.points[6 * s + 3 + i] = segment[o + 3 * end + i]!;
      samples.weight[s] = half;
    }
  }
}

/** Whether the nearest pair touches in the frame; if so, samples it and those that tie with it. */
function sampleNear(a: Collider, b: Collider): boolean {
  const k = found.nearestIndex, points = found.nearPoints, nearest = found.nearest;
  if (k < 0) return false;
  const sx = points[6 * k]! - points[6 * k + 3]!, sy = points[6 * k + 1]! - points[6 * k + 4]!, sz = points[6 * k + 2]! - points[6 * k + 5]!;
  const va = a.velocity, vb = b.velocity;
  const closing = nearest > 0 ? Math.abs((va.x - vb.x) * sx + (va.y - vb.y) * sy + (va.z - vb.z) * sz) / nearest : 0;
  if (nearest > frame.gap + closing * frame.halfFrame) return false;
  samples.count = 0;
  for (let n = 0; n < found.near; n++) {
    if (found.nearDistance[n]! > nearest + TIE) continue;
    const s = samples.count++;
    samples.a[s] = found.nearA[n]!;
    samples.b[s] = found.nearB[n]!;
    for (let i = 0; i < 6; i++) samples.points[6 * s + i] = points[6 * n + i]!;
    samples.weight[s] = 1;
  }
  return true;
}

/**
 * The contact from its samples. The normal: the mean of both surfaces' normals there, each
 * weighted by its radius of curvature. The point: the samples moved to where the two surfaces, as
 * spheres of their radii of curvature, face each other along that normal (a's at −normal, b's at
 * +normal), so where two facets happen to meet does not matter.
 */
function placeContact(a: Collider, b: Collider, out: ContactGeometry): void {
  let nx = 0, ny = 0, nz = 0, px = 0, py = 0, pz = 0, weights = 0;
  // The point is (px, py, pz) + along × normal, once the normal is known.
  let along = 0;
  for (let s = 0; s < samples.count; s++) {
    const o = 6 * s;
    onA.x = samples.points[o]!, onA.y = samples.points[o + 1]!, onA.z = samples.points[o + 2]!;
    onB.x = samples.points[o + 3]!, onB.y = samples.points[o + 4]!, onB.z = samples.points[o + 5]!;
    const { normal: na, radius: ra, curved: curvedA } = surfaceAt(a, samples.a[s]!, onA, surfaceA);
    const { normal: nb, radius: rb, curved: curvedB } = surfaceAt(b, samples.b[s]!, onB, surfaceB);
    // Shares of the sample's weight by radius: the flatter surface's normal counts the more, and
    // the other's point (a flat face's nearest point is anywhere under the curved one's).
    const weight = samples.weight[s]!, byB = (weight * rb) / (ra + rb), byA = weight - byB;
    nx += byB * nb.x - byA * na.x, ny += byB * nb.y - byA * na.y, nz += byB * nb.z - byA * na.z;
    px += byB * onA.x + byA * onB.x, py += byB * onA.y + byA * onB.y, pz += byB * onA.z + byA * onB.z;
    if (curvedA) {
      px -= byB * ra * na.x, py -= byB * ra * na.y, pz -= byB * ra * na.z;
      along -= byB * ra;
    }
    if (curvedB) {
      px -= byA * rb * nb.x, py -= byA * rb * nb.y, pz -= byA * rb * nb.z;
      along += byA * rb;
    }
    weights += weight;
  }
  if (nx * nx + ny * ny + nz * nz < 1e-12 * weights * weights) {
    // Opposite faces can cancel (a thin object pierced through): fall back to the centres.
    const p = a.worldBox, q = b.worldBox;
    nx = p.min.x + p.max.x - q.min.x - q.max.x, ny = p.min.y + p.max.y - q.min.y - q.max.y, nz = p.min.z + p.max.z - q.min.z - q.max.z;
  }
  const length = Math.sqrt(nx * nx + ny * ny + nz * nz) || 1;
  nx /= length, ny /= length, nz /= length;
  out.normal.x = nx, out.normal.y = ny, out.normal.z = nz;
  out.point.x = (px + along * nx) / weights, out.point.y = (py + along * ny) / weights, out.point.z = (pz + along * nz) / weights;
}
