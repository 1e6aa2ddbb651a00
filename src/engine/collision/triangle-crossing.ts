// Where two triangles cross (Möller's method): each meets the other's plane along a segment, both
// segments lie on the line the planes share, and where they overlap on it is the crossing. Two
// coplanar triangles that overlap share an area rather than a segment: a point of both stands for
// it. No double crosses a call (see engine/unboxed.ts): the segment comes back in `crossing`.
import { Vector3, type Triangle } from 'three';
import { pointOnTriangle } from './triangle-distance';

/** The segment the last `crossSegment` that returned true found. */
export const crossing = { start: new Vector3(), end: new Vector3() };

/** Below this distance (in world units) from a plane, a corner is on it. */
const ON_PLANE = 1e-12;
const ABOVE = 1, BELOW = -1, ACROSS = 0, ON = 2;

const normalS = new Vector3(), normalT = new Vector3(), line = new Vector3();
const distancesS = new Float64Array(3), distancesT = new Float64Array(3);
const startS = new Vector3(), endS = new Vector3(), startT = new Vector3(), endT = new Vector3();
const middle = new Vector3(), onS = new Vector3(), onT = new Vector3();

/** Whether s and t cross or touch; if so, writes where to `crossing`. */
export function crossSegment(s: Triangle, t: Triangle): boolean {
  if (!unitNormal(s, normalS) || !unitNormal(t, normalT)) return false;
  const sideS = sides(s, normalT, t.a, distancesS);
  if (sideS === ABOVE || sideS === BELOW) return false;
  if (sideS === ON) return coplanarOverlap(s, t);
  const sideT = sides(t, normalS, s.a, distancesT);
  if (sideT === ABOVE || sideT === BELOW) return false;
  meetPlane(s, distancesS, startS, endS);
  meetPlane(t, distancesT, startT, endT);
  // Both segments lie on the planes' common line: compare them along it.
  line.crossVectors(normalS, normalT);
  const s0 = line.x * startS.x + line.y * startS.y + line.z * startS.z, s1 = line.x * endS.x + line.y * endS.y + line.z * endS.z;
  const t0 = line.x * startT.x + line.y * startT.y + line.z * startT.z, t1 = line.x * endT.x + line.y * endT.y + line.z * endT.z;
  const sLow = s0 <= s1 ? startS : endS, sHigh = s0 <= s1 ? endS : startS, sMin = Math.min(s0, s1), sMax = Math.max(s0, s1);
  const tLow = t0 <= t1 ? startT : endT, tHigh = t0 <= t1 ? endT : startT, tMin = Math.min(t0, t1), tMax = Math.max(t0, t1);
  if (sMax < tMin || tMax < sMin) return false;
  crossing.start.copy(sMin > tMin ? sLow : tLow);
  crossing.end.copy(sMax < tMax ? sHigh : tHigh);
  return true;
}

/** t's unit normal into out; false if t has no area. */
function unitNormal(t: Triangle, out: Vector3): boolean {
  const { a, b, c } = t;
  const ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const x = uy * vz - uz * vy, y = uz * vx - ux * vz, z = ux * vy - uy * vx;
  const length = Math.sqrt(x * x + y * y + z * z);
  if (length === 0) return false;
  out.x = x / length, out.y = y / length, out.z = z / length;
  return true;
}

/** The signed distances of t's corners from the plane through `origin` with unit `normal`, into out; which side t is on. */
function sides(t: Triangle, normal: Vector3, origin: Vector3, out: Float64Array): number {
  let above = 0, below = 0;
  for (let k = 0; k < 3; k++) {
    const p = k === 0 ? t.a : k === 1 ? t.b : t.c;
    let d = normal.x * (p.x - origin.x) + normal.y * (p.y - origin.y) + normal.z * (p.z - origin.z);
    if (Math.abs(d) < ON_PLANE) d = 0;
    out[k] = d;
    if (d > 0) above++;
    else if (d < 0) below++;
  }
  return above === 3 ? ABOVE : below === 3 ? BELOW : above === 0 && below === 0 ? ON : ACROSS;
}

/** The segment where t (not all on the plane) meets the plane its corners are `distances` from, into start and end. */
function meetPlane(t: Triangle, distances: Float64Array, start: Vector3, end: Vector3): void {
  let found = 0;
  for (let k = 0; k < 3; k++) {
    const l = (k + 1) % 3;
    const p = k === 0 ? t.a : k === 1 ? t.b : t.c, q = l === 0 ? t.a : l === 1 ? t.b : t.c;
    const dk = distances[k]!, dl = distances[l]!;
    const out = found === 0 ? start : end;
    if (dk === 0) {
      out.copy(p);
      found++;
    } else if (dk * dl < 0) {
      const f = dk / (dk - dl);
      out.x = p.x + f * (q.x - p.x), out.y = p.y + f * (q.y - p.y), out.z = p.z + f * (q.z - p.z);
      found++;
    }
    if (found === 2) return;
  }
  end.copy(start); // t only touches the plane at a corner
}

/** Whether coplanar s and t overlap; if so, a point of both (each's point nearest the other's middle, halfway) into `crossing`. */
function coplanarOverlap(s: Triangle, t: Triangle): boolean {
  // In the plane's two coordinates that its normal tilts least.
  const ax = Math.abs(normalT.x), ay = Math.abs(normalT.y), az = Math.abs(normalT.z);
  const drop = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  let overlapping = inside(s.a, t, drop) || inside(t.a, s, drop);
  for (let i = 0; i < 3 && !overlapping; i++) {
    for (let j = 0; j < 3 && !overlapping; j++) overlapping = edgesCross(corner(s, i), corner(s, (i + 1) % 3), corner(t, j), corner(t, (j + 1) % 3), drop);
  }
  if (!overlapping) return false;
  pointOnTriangle(s.getMidpoint(middle), t, onT);
  pointOnTriangle(t.getMidpoint(middle), s, onS);
  const p = crossing.start;
  p.x = (onS.x + onT.x) / 2, p.y = (onS.y + onT.y) / 2, p.z = (onS.z + onT.z) / 2;
  crossing.end.copy(p);
  return true;
}

const corner = (t: Triangle, k: number) => (k === 0 ? t.a : k === 1 ? t.b : t.c);

/** Whether p lies in t (or on its sides), in the two coordinates kept. */
function inside(p: Vector3, t: Triangle, drop: number): boolean {
  const e0 = turn(t.a, t.b, p, drop), e1 = turn(t.b, t.c, p, drop), e2 = turn(t.c, t.a, p, drop);
  return (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
}

/** Whether segments pq and rs cross or touch, in the two coordinates kept. */
function edgesCross(p: Vector3, q: Vector3, r: Vector3, s: Vector3, drop: number): boolean {
  const d1 = turn(p, q, r, drop), d2 = turn(p, q, s, drop), d3 = turn(r, s, p, drop), d4 = turn(r, s, q, drop);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/** Which way c lies from the line ab: the sign of their cross product, in the two coordinates kept (−1, 0 or 1). */
function turn(a: Vector3, b: Vector3, c: Vector3, drop: number): number {
  const au = drop === 0 ? a.y : a.x, bu = drop === 0 ? b.y : b.x, cu = drop === 0 ? c.y : c.x;
  const av = drop === 2 ? a.y : a.z, bv = drop === 2 ? b.y : b.z, cv = drop === 2 ? c.y : c.z;
  const cross = (bu - au) * (cv - av) - (bv - av) * (cu - au);
  return cross > 0 ? 1 : cross < 0 ? -1 : 0;
}
