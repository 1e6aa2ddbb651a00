// A proxy's surface at a point of one of its triangles, as the drawn mesh is shaded there: its
// corners' normals interpolated. And how it bends: the distance along which those normals turn a
// radian (its radius of curvature). No double crosses a call (see engine/unboxed.ts).
import { Triangle, Vector3 } from 'three';
import type { Collider } from './collider';

/** A surface at a point: its unit normal and radius of curvature (a class, not an object literal: see pair-search.ts's PairsFound). */
export class Surface {
  readonly normal = new Vector3();
  radius = 0.5;
  /** Whether the normals turn across the triangle at all (a flat face's radius is only a cap). */
  curved = false;
}

/** Below this turn of the normals across a triangle (in radians), it is flat. */
const FLAT_TURN = 0.01;
/** A flat face's radius of curvature: this many times its longest side. */
const FLAT_RADIUS = 1000;

const corners = new Triangle();
const u = new Vector3(), v = new Vector3(), w = new Vector3();

/** Writes the collider's surface at `point` on its triangle t to `out`. */
export function surfaceAt(collider: Collider, t: number, point: Vector3, out: Surface): Surface {
  const { a, b, c } = collider.worldTriangle(t, corners);
  // Barycentric coordinates of the point (clamped onto the triangle).
  const e0x = b.x - a.x, e0y = b.y - a.y, e0z = b.z - a.z;
  const e1x = c.x - a.x, e1y = c.y - a.y, e1z = c.z - a.z;
  const px = point.x - a.x, py = point.y - a.y, pz = point.z - a.z;
  const d00 = e0x * e0x + e0y * e0y + e0z * e0z, d01 = e0x * e1x + e0y * e1y + e0z * e1z, d11 = e1x * e1x + e1y * e1y + e1z * e1z;
  const d20 = px * e0x + py * e0y + pz * e0z, d21 = px * e1x + py * e1y + pz * e1z;
  const denominator = d00 * d11 - d01 * d01;
  let byB = 1 / 3, byC = 1 / 3;
  if (denominator !== 0) {
    byB = Math.max((d11 * d20 - d01 * d21) / denominator, 0);
    byC = Math.max((d00 * d21 - d01 * d20) / denominator, 0);
  }
  const byA = Math.max(1 - byB - byC, 0);
  const indices = collider.indices;
  collider.vertexNormal(indices[3 * t]!, u);
  collider.vertexNormal(indices[3 * t + 1]!, v);
  collider.vertexNormal(indices[3 * t + 2]!, w);
  const nx = byA * u.x + byB * v.x + byC * w.x, ny = byA * u.y + byB * v.y + byC * w.y, nz = byA * u.z + byB * v.z + byC * w.z;
  const length = Math.sqrt(nx * nx + ny * ny + nz * nz) || 1;
  out.normal.x = nx / length, out.normal.y = ny / length, out.normal.z = nz / length;
  // How far apart the corners are, and how far apart their normals.
  const ab = Math.sqrt(d00), ca = Math.sqrt(d11);
  const bcx = c.x - b.x, bcy = c.y - b.y, bcz = c.z - b.z, bc = Math.sqrt(bcx * bcx + bcy * bcy + bcz * bcz);
  const uvx = u.x - v.x, uvy = u.y - v.y, uvz = u.z - v.z, uv = Math.sqrt(uvx * uvx + uvy * uvy + uvz * uvz);
  const vwx = v.x - w.x, vwy = v.y - w.y, vwz = v.z - w.z, vw = Math.sqrt(vwx * vwx + vwy * vwy + vwz * vwz);
  const wux = w.x - u.x, wuy = w.y - u.y, wuz = w.z - u.z, wu = Math.sqrt(wux * wux + wuy * wuy + wuz * wuz);
  const bend = Math.max(ab > 0 ? uv / ab : 0, bc > 0 ? vw / bc : 0, ca > 0 ? wu / ca : 0);
  out.radius = 1 / (bend + 1 / (FLAT_RADIUS * Math.max(ab, bc, ca) || 1));
  out.curved = Math.max(uv, vw, wu) > FLAT_TURN;
  return out;
}
