// The narrow phase between two colliders, in the first one's model frame (three-mesh-bvh does the
// geometry: bvhcast pairs the triangles of overlapping leaves, ExtendedTriangle intersects them,
// closestPointToGeometry measures a near touch). paper §4.1: the contact's point and normal.
import { Box3, Line3, Matrix4, Triangle, Vector3 } from 'three';
import type { ExtendedTriangle, HitPointInfo } from 'three-mesh-bvh';
import type { Collider } from './collider';

/**
 * Proxies closer than this share of the smaller one's size touch. A ball rolling on the floor, or
 * landing on it at a path's vertex, is tangent to it: without a gap its contacts would flicker.
 */
export const CONTACT_GAP_SHARE = 0.02;

const extent = (box: Box3) => Math.max(box.max.x - box.min.x, box.max.y - box.min.y, box.max.z - box.min.z);
/** The world distance within which a and b touch when neither moves. */
export const contactGap = (a: Collider, b: Collider) => CONTACT_GAP_SHARE * Math.min(extent(a.worldBox), extent(b.worldBox));
/**
 * The farthest apart a and b can be and still touch within half a frame of `halfFrame` seconds:
 * the gap, plus how far their speeds could close it.
 */
export const contactReach = (a: Collider, b: Collider, halfFrame: number) => contactGap(a, b) + (a.speed + b.speed) * halfFrame;
/** An upper bound of contactReach(c, anything) for colliders no faster than `fastest`. */
export const maxContactReach = (c: Collider, fastest: number, halfFrame: number) => CONTACT_GAP_SHARE * extent(c.worldBox) + (c.speed + fastest) * halfFrame;
/** Enough intersecting triangle pairs to place a contact; the rest would only refine it. */
const MAX_PAIRS = 256;

export interface ContactGeometry {
  /** World position of the contact. */
  point: Vector3;
  /**
   * World unit normal, pointing from b towards a: both surfaces' normals there, weighted by their
   * triangles' areas (a floor's flat face outweighs a ball's facets).
   */
  normal: Vector3;
  /** Whether the proxies overlap (else they are near enough: see contactBetween). */
  penetrating: boolean;
}

const bToA = new Matrix4();
const segment = new Line3();
const pointSum = new Vector3();
const normalSum = new Vector3();
const faceNormal = new Vector3();
const edge = new Vector3();
const separation = new Vector3();
const relative = new Vector3();
const onA: HitPointInfo = { point: new Vector3(), distance: 0, faceIndex: 0 };
const onB: HitPointInfo = { point: new Vector3(), distance: 0, faceIndex: 0 };
const face = new Triangle();
let pairs = 0;

const collect = (t1: ExtendedTriangle, t2: ExtendedTriangle): boolean => {
  if (!t1.intersectsTriangle(t2, segment)) return false;
  pointSum.add(segment.start).add(segment.end);
  // Both in a's frame (bvhcast moved t2 there).
  normalSum.add(areaNormal(t2)).sub(areaNormal(t1));
  return ++pairs >= MAX_PAIRS;
};
const castCallbacks = { intersectsTriangles: collect };

/**
 * Whether a and b touch in a frame: overlap, or come within the gap at some moment within
 * `halfFrame` seconds of it (by their velocities along the line between their nearest points,
 * so a ball that touches the floor between two frames is seen at the nearer one, and one that
 * glides past a wall is not). If so, writes where and which way to `out`.
 */
export function contactBetween(a: Collider, b: Collider, out: ContactGeometry, halfFrame = 0): boolean {
  bToA.multiplyMatrices(a.inverse, b.matrix);
  pointSum.set(0, 0, 0);
  normalSum.set(0, 0, 0);
  pairs = 0;
  a.bvh.bvhcast(b.bvh, bToA, castCallbacks);
  if (pairs > 0) {
    out.point.copy(pointSum).divideScalar(2 * pairs).applyMatrix4(a.matrix);
    out.normal.copy(normalSum).applyMatrix3(a.normalMatrix);
    // Opposite faces can cancel (a thin object pierced through): fall back to the centres.
    if (out.normal.lengthSq() < 1e-12) out.normal.setFromMatrixPosition(a.matrix).sub(b.worldBox.getCenter(faceNormal));
    out.normal.normalize();
    out.penetrating = true;
    return true;
  }
  // Not overlapping: near enough? (A distance query always gets a maxThreshold: an unbounded one
  // would search the whole of both proxies on every near miss.)
  const reach = contactReach(a, b, halfFrame) / a.maxScale;
  // It may report a triangle beyond the threshold whose leaf box was within it.
  if (!a.bvh.closestPointToGeometry(b.geometry, bToA, onA, onB, 0, reach) || onA.distance > reach) return false;
  onB.point.applyMatrix4(b.matrix);
  onA.point.applyMatrix4(a.matrix);
  separation.subVectors(onA.point, onB.point);
  const distance = separation.length();
  const closing = distance > 0 ? Math.abs(relative.subVectors(a.velocity, b.velocity).dot(separation)) / distance : 0;
  if (distance > contactGap(a, b) + closing * halfFrame) return false;
  out.point.copy(onA.point).add(onB.point).multiplyScalar(0.5);
  out.normal.copy(areaNormal(faceOf(b, onB.faceIndex))).applyMatrix3(b.normalMatrix);
  normalSum.copy(areaNormal(faceOf(a, onA.faceIndex))).applyMatrix3(a.normalMatrix);
  out.normal.sub(normalSum).normalize();
  out.penetrating = false;
  return true;
}

/** A triangle's normal scaled by its area (a shared scratch vector). */
function areaNormal(triangle: Triangle): Vector3 {
  return faceNormal.subVectors(triangle.c, triangle.b).cross(edge.subVectors(triangle.a, triangle.b)).multiplyScalar(0.5);
}

/** A collider's triangle, in its model frame (a shared scratch triangle). */
function faceOf(collider: Collider, triangle: number): Triangle {
  const index = collider.geometry.index!.array;
  return face.setFromAttributeAndIndices(collider.geometry.getAttribute('position'), index[3 * triangle]!, index[3 * triangle + 1]!, index[3 * triangle + 2]!);
}
