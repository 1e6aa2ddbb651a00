// Which triangles of two colliders cross, or failing that which come nearest: both BVHs walked
// together in world space with an explicit stack, node pairs farther apart than needed pruned, and
// nothing allocated (no double crosses a call: see engine/unboxed.ts; the limits live in objects,
// and see PairsFound for why those are instances of classes).
// What a search finds stays in `found` until the next one.
import { Triangle, Vector3 } from 'three';
import { LEAF_SIZE, opensFirst } from './bvh';
import type { Collider } from './collider';
import { crossing, crossSegment } from './triangle-crossing';
import { nearest, nearestPoints } from './triangle-distance';

/** Enough crossing pairs to place a contact; the rest would only refine it. */
export const MAX_CROSSINGS = 256;
/** Near pairs kept (the nearest ones, when there are more). */
export const MAX_NEAR = 64;
/**
 * Pairs this much (in world units) farther than the nearest tie with it: a vertex nearest to the
 * other proxy is nearest in every triangle around it, and each pair says the same.
 */
export const TIE = 1e-9;

/**
 * What a search found, kept until the next one. Its doubles, like every double the collision code
 * writes in a frame outside a typed array, live in an instance of a class of its own: object
 * literals whose keys begin alike share V8's hidden classes, and once one of them holds a
 * non-number under a key, every double written there in any of them is boxed (an allocation).
 */
class PairsFound {
  /** Crossing pairs: a's triangle, b's, and the segment where they cross (start xyz, end xyz). */
  crossings = 0;
  readonly crossingA = new Int32Array(MAX_CROSSINGS);
  readonly crossingB = new Int32Array(MAX_CROSSINGS);
  readonly crossingSegment = new Float64Array(6 * MAX_CROSSINGS);
  /** With no crossings: pairs within reach that may tie with the nearest, their nearest points (on a, on b) and distance. */
  near = 0;
  readonly nearA = new Int32Array(MAX_NEAR);
  readonly nearB = new Int32Array(MAX_NEAR);
  readonly nearPoints = new Float64Array(6 * MAX_NEAR);
  readonly nearDistance = new Float64Array(MAX_NEAR);
  /** The nearest pair's distance (Infinity if none is within reach) and its place in the near arrays. */
  nearest = Infinity;
  nearestIndex = -1;
}
export const found = new PairsFound();

let stack = new Int32Array(64);
const first = new Triangle();
const seconds = Array.from({ length: LEAF_SIZE }, () => new Triangle());
const ready = new Uint8Array(LEAF_SIZE);
const onA = new Vector3(), onB = new Vector3();

class SearchLimits {
  /** How far apart the nearest pairs a search looks for may be. */
  reach = 0.5;
}
export const searchLimits = new SearchLimits();

class Limit {
  /** How far apart a pair worth testing may be now (no farther than touching, once a crossing is found), and that squared. */
  value = 0.5;
  sq = 0.25;
}
const limit = new Limit();

/**
 * Finds the crossing pairs of a and b (prepared), or if none cross, the nearest pairs (those that
 * tie) no farther apart than searchLimits.reach.
 */
export function searchPairs(a: Collider, b: Collider): void {
  found.crossings = 0;
  found.near = 0;
  found.nearest = Infinity;
  found.nearestIndex = -1;
  updateLimit();
  const p = a.bvh, q = b.bvh;
  // Each step down replaces one pair by two: the stack never holds more pairs than both depths.
  if (stack.length < 2 * (p.depth + q.depth + 2)) stack = new Int32Array(2 * (p.depth + q.depth + 2));
  let top = 0;
  stack[top++] = 0;
  stack[top++] = 0;
  while (top > 0) {
    const j = stack[--top]!, i = stack[--top]!;
    if (!within(p.bounds, 6 * i, q.bounds, 6 * j)) continue;
    const leafI = p.isLeaf(i), leafJ = q.isLeaf(j);
    if (leafI && leafJ) {
      if (testLeaves(a, i, b, j)) return;
    } else if (leafJ || (!leafI && opensFirst(p, i, q, j))) {
      stack[top++] = p.right[i]!;
      stack[top++] = j;
      stack[top++] = i + 1;
      stack[top++] = j;
    } else {
      stack[top++] = i;
      stack[top++] = q.right[j]!;
      stack[top++] = i;
      stack[top++] = j + 1;
    }
  }
}

function updateLimit(): void {
  limit.value = found.crossings > 0 ? 0 : Math.min(searchLimits.reach, found.nearest + TIE);
  limit.sq = limit.value * limit.value;
}

/** Whether boxes p (at i) and q (at j), min xyz then max xyz, are no farther apart than the limit. */
function within(p: Float64Array, i: number, q: Float64Array, j: number): boolean {
  let sum = 0;
  for (let axis = 0; axis < 3; axis++) {
    const gap = Math.max(p[i + axis]! - q[j + 3 + axis]!, q[j + axis]! - p[i + 3 + axis]!, 0);
    sum += gap * gap;
  }
  return sum <= limit.sq;
}

/** Whether boxes p (at i) and q (at j) overlap or touch. */
function overlap(p: Float64Array, i: number, q: Float64Array, j: number): boolean {
  for (let axis = 0; axis < 3; axis++) if (p[i + axis]! > q[j + 3 + axis]! || q[j + axis]! > p[i + 3 + axis]!) return false;
  return true;
}

/** Tests every triangle of leaf i of a against every one of leaf j of b; true once there are enough crossings. */
function testLeaves(a: Collider, i: number, b: Collider, j: number): boolean {
  const p = a.bvh, q = b.bvh;
  const count = q.count[j]!, start = q.first[j]!;
  // Triangles are read from the colliders when a pair first needs them.
  for (let m = 0; m < count; m++) ready[m] = 0;
  for (let n = p.first[i]!, end = n + p.count[i]!; n < end; n++) {
    const ta = p.order[n]!;
    let firstReady = false;
    for (let m = 0; m < count; m++) {
      const tb = q.order[start + m]!;
      if (!within(p.triangleBounds, 6 * ta, q.triangleBounds, 6 * tb)) continue;
      if (!firstReady) {
        a.worldTriangle(ta, first);
        firstReady = true;
      }
      const second = seconds[m]!;
      if (!ready[m]) {
        b.worldTriangle(tb, second);
        ready[m] = 1;
      }
      if (overlap(p.triangleBounds, 6 * ta, q.triangleBounds, 6 * tb) && crossSegment(first, second)) {
        const c = found.crossings++;
        found.crossingA[c] = ta;
        found.crossingB[c] = tb;
        crossing.start.toArray(found.crossingSegment, 6 * c);
        crossing.end.toArray(found.crossingSegment, 6 * c + 3);
        if (found.crossings >= MAX_CROSSINGS) return true;
        updateLimit();
        continue;
      }
      if (found.crossings > 0) continue;
      nearestPoints(first, second, onA, onB);
      if (nearest.distanceSq <= limit.sq) keepNear(ta, tb);
    }
  }
  return false;
}

/** Keeps the near pair just measured (onA, onB), in place of the farthest kept one when there is no room. */
function keepNear(ta: number, tb: number): void {
  const distance = Math.sqrt(nearest.distanceSq);
  let k = found.near;
  if (k === MAX_NEAR) {
    k = 0;
    for (let n = 1; n < MAX_NEAR; n++) if (found.nearDistance[n]! > found.nearDistance[k]!) k = n;
    if (found.nearDistance[k]! <= distance) return;
  } else found.near++;
  found.nearA[k] = ta;
  found.nearB[k] = tb;
  found.nearDistance[k] = distance;
  onA.toArray(found.nearPoints, 6 * k);
  onB.toArray(found.nearPoints, 6 * k + 3);
  if (distance < found.nearest) {
    found.nearest = distance;
    found.nearestIndex = k;
    updateLimit();
  }
}
