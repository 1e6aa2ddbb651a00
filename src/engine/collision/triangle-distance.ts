// The nearest points of two triangles that do not cross: a corner of one and its nearest point on
// the other, or the nearest points of an edge of each (Ericson, Real-Time Collision Detection
// §5.1.5 and §5.1.9). Written so that no double crosses a call (see engine/unboxed.ts): the
// distance comes back in `nearest`.
import { Vector3, type Triangle } from 'three';

/** The squared distance the last `nearestPoints` found (a class, not an object literal: see pair-search.ts's PairsFound). */
class Nearest {
  distanceSq = 0.5;
}
export const nearest = new Nearest();

const onFirst = new Vector3(), onSecond = new Vector3();

/** Writes the nearest points of s and t (which must not cross) to onS and onT. */
export function nearestPoints(s: Triangle, t: Triangle, onS: Vector3, onT: Vector3): void {
  nearest.distanceSq = Infinity;
  for (let k = 0; k < 3; k++) {
    const p = corner(t, k);
    pointOnTriangle(p, s, onFirst);
    keep(onFirst, p, onS, onT);
    const q = corner(s, k);
    pointOnTriangle(q, t, onSecond);
    keep(q, onSecond, onS, onT);
  }
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      segmentPoints(corner(s, i), corner(s, (i + 1) % 3), corner(t, j), corner(t, (j + 1) % 3), onFirst, onSecond);
      keep(onFirst, onSecond, onS, onT);
    }
  }
}

const corner = (t: Triangle, k: number) => (k === 0 ? t.a : k === 1 ? t.b : t.c);

/** Takes p (on s) and q (on t) as the nearest yet if they are nearer. */
function keep(p: Vector3, q: Vector3, onS: Vector3, onT: Vector3): void {
  const dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
  const distanceSq = dx * dx + dy * dy + dz * dz;
  if (distanceSq >= nearest.distanceSq) return;
  nearest.distanceSq = distanceSq;
  onS.copy(p);
  onT.copy(q);
}

/** The point of triangle t nearest to p, into out (by the Voronoi regions of t's corners and edges). */
export function pointOnTriangle(p: Vector3, t: Triangle, out: Vector3): void {
  const a = t.a, b = t.b, c = t.c;
  const abx = b.x - a.x, aby = b.y - a.y, abz = b.z - a.z;
  const acx = c.x - a.x, acy = c.y - a.y, acz = c.z - a.z;
  const apx = p.x - a.x, apy = p.y - a.y, apz = p.z - a.z;
  const d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
  if (d1 <= 0 && d2 <= 0) return void out.copy(a);
  const bpx = p.x - b.x, bpy = p.y - b.y, bpz = p.z - b.z;
  const d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
  if (d3 >= 0 && d4 <= d3) return void out.copy(b);
  const vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const v = d1 / (d1 - d3);
    out.x = a.x + v * abx, out.y = a.y + v * aby, out.z = a.z + v * abz;
    return;
  }
  const cpx = p.x - c.x, cpy = p.y - c.y, cpz = p.z - c.z;
  const d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
  if (d6 >= 0 && d5 <= d6) return void out.copy(c);
  const vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const w = d2 / (d2 - d6);
    out.x = a.x + w * acx, out.y = a.y + w * acy, out.z = a.z + w * acz;
    return;
  }
  const va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const w = (d4 - d3) / (d4 - d3 + (d5 - d6));
    out.x = b.x + w * (c.x - b.x), out.y = b.y + w * (c.y - b.y), out.z = b.z + w * (c.z - b.z);
    return;
  }
  const sum = va + vb + vc;
  if (sum === 0) return void out.copy(a); // a degenerate triangle
  const v = vb / sum, w = vc / sum;
  out.x = a.x + abx * v + acx * w, out.y = a.y + aby * v + acy * w, out.z = a.z + abz * v + acz * w;
}

/** The nearest points of segments p1q1 and p2q2, into c1 and c2. */
function segmentPoints(p1: Vector3, q1: Vector3, p2: Vector3, q2: Vector3, c1: Vector3, c2: Vector3): void {
  const d1x = q1.x - p1.x, d1y = q1.y - p1.y, d1z = q1.z - p1.z;
  const d2x = q2.x - p2.x, d2y = q2.y - p2.y, d2z = q2.z - p2.z;
  const rx = p1.x - p2.x, ry = p1.y - p2.y, rz = p1.z - p2.z;
  const a = d1x * d1x + d1y * d1y + d1z * d1z, e = d2x * d2x + d2y * d2y + d2z * d2z, f = d2x * rx + d2y * ry + d2z * rz;
  let s = 0, t = 0;
  if (a <= 1e-18 && e > 1e-18) t = Math.min(Math.max(f / e, 0), 1);
  else if (a > 1e-18) {
    const c = d1x * rx + d1y * ry + d1z * rz;
    if (e <= 1e-18) s = Math.min(Math.max(-c / a, 0), 1);
    else {
      const b = d1x * d2x + d1y * d2y + d1z * d2z, denominator = a * e - b * b;
      s = denominator !== 0 ? Math.min(Math.max((b * f - c * e) / denominator, 0), 1) : 0;
      t = (b * s + f) / e;
      if (t < 0) (t = 0), (s = Math.min(Math.max(-c / a, 0), 1));
      else if (t > 1) (t = 1), (s = Math.min(Math.max((b - c) / a, 0), 1));
    }
  }
  c1.x = p1.x + d1x * s, c1.y = p1.y + d1y * s, c1.z = p1.z + d1z * s;
  c2.x = p2.x + d2x * t, c2.y = p2.y + d2y * t, c2.z = p2.z + d2z * t;
}
