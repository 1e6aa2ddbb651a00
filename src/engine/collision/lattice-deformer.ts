// The lattice deformation of ffd.ts (deformVertex, the reference) for a fixed set of rest points
// and a lattice that changes every frame: a point's Bernstein weights along the three axes (and
// their slopes, for normals) depend only on where it rests, so they are found once, and a frame
// costs only the weighted sums. No double crosses a call (see engine/unboxed.ts).
import { bernstein, boxSize, type LatticeBox } from '../ffd';

const clamp01 = (v: number) => (v < 0 ? 0 : v > 1 ? 1 : v);

export class LatticeDeformer {
  /** Per point: its four weights along x, then y, then z; and their derivatives along the same axis. */
  private readonly weights: Float64Array;
  private readonly slopes: Float64Array;

  constructor(box: LatticeBox, private readonly rest: ArrayLike<number>) {
    const count = rest.length / 3;
    this.weights = new Float64Array(12 * count);
    this.slopes = new Float64Array(12 * count);
    const b = new Float64Array(4), db = new Float64Array(4);
    for (let p = 0; p < count; p++) {
      for (let axis = 0; axis < 3; axis++) {
        bernstein(clamp01((rest[3 * p + axis]! - box.min[axis]!) / boxSize(box, axis)), b, db);
        this.weights.set(b, 12 * p + 4 * axis);
        for (let i = 0; i < 4; i++) this.slopes[12 * p + 4 * axis + i] = db[i]! / boxSize(box, axis);
      }
    }
  }

  /** Writes the rest points moved by the lattice `offsets` (64 × xyz, as in a pose) to `out`. */
  deform(offsets: ArrayLike<number>, out: Float64Array): void {
    const w = this.weights, rest = this.rest;
    for (let p = 0, count = rest.length / 3; p < count; p++) {
      const o = 12 * p;
      const x0 = w[o]!, x1 = w[o + 1]!, x2 = w[o + 2]!, x3 = w[o + 3]!;
      let dx = 0, dy = 0, dz = 0;
      for (let k = 0; k < 4; k++) {
        const wz = w[o + 8 + k]!;
        if (wz === 0) continue;
        for (let j = 0; j < 4; j++) {
          const wyz = w[o + 4 + j]! * wz;
          if (wyz === 0) continue;
          // The four control points along x of row (j, k), 3 floats apart.
          const c = 3 * (4 * j + 16 * k);
          dx += wyz * (x0 * offsets[c]! + x1 * offsets[c + 3]! + x2 * offsets[c + 6]! + x3 * offsets[c + 9]!);
          dy += wyz * (x0 * offsets[c + 1]! + x1 * offsets[c + 4]! + x2 * offsets[c + 7]! + x3 * offsets[c + 10]!);
          dz += wyz * (x0 * offsets[c + 2]! + x1 * offsets[c + 5]! + x2 * offsets[c + 8]! + x3 * offsets[c + 11]!);
        }
      }
      out[3 * p] = rest[3 * p]! + dx;
      out[3 * p + 1] = rest[3 * p + 1]! + dy;
      out[3 * p + 2] = rest[3 * p + 2]! + dz;
    }
  }

  /**
   * Writes point p's rest normal (xyz at 3p of `normals`) carried by the lattice to `out` (at 3p),
   * unit length: by the cofactor matrix of the deformation's Jacobian, as deformVertex carries it.
   */
  deformNormal(offsets: ArrayLike<number>, p: number, normals: ArrayLike<number>, out: Float64Array): void {
    const w = this.weights, g = this.slopes, o = 12 * p;
    // The Jacobian's columns c0 = ∂p'/∂x, c1 = ∂p'/∂y, c2 = ∂p'/∂z, starting from the identity.
    let c0x = 1, c0y = 0, c0z = 0, c1x = 0, c1y = 1, c1z = 0, c2x = 0, c2y = 0, c2z = 1;
    for (let k = 0; k < 4; k++) {
      const wz = w[o + 8 + k]!, gz = g[o + 8 + k]!;
      for (let j = 0; j < 4; j++) {
        const wy = w[o + 4 + j]!, gy = g[o + 4 + j]!;
        for (let i = 0; i < 4; i++) {
          const c = 3 * (i + 4 * j + 16 * k);
          const ox = offsets[c]!, oy = offsets[c + 1]!, oz = offsets[c + 2]!;
          if (ox === 0 && oy === 0 && oz === 0) continue;
          const wx = w[o + i]!, gx = g[o + i]!;
          const dx = gx * wy * wz, dy = wx * gy * wz, dz = wx * wy * gz;
          c0x += ox * dx; c0y += oy * dx; c0z += oz * dx;
          c1x += ox * dy; c1y += oy * dy; c1z += oz * dy;
          c2x += ox * dz; c2y += oy * dz; c2z += oz * dz;
        }
      }
    }
    const nx = normals[3 * p]!, ny = normals[3 * p + 1]!, nz = normals[3 * p + 2]!;
    const mx = nx * (c1y * c2z - c1z * c2y) + ny * (c2y * c0z - c2z * c0y) + nz * (c0y * c1z - c0z * c1y);
    const my = nx * (c1z * c2x - c1x * c2z) + ny * (c2z * c0x - c2x * c0z) + nz * (c0z * c1x - c0x * c1z);
    const mz = nx * (c1x * c2y - c1y * c2x) + ny * (c2x * c0y - c2y * c0x) + nz * (c0x * c1y - c0y * c1x);
    const length = Math.sqrt(mx * mx + my * my + mz * mz) || 1;
    out[3 * p] = mx / length;
    out[3 * p + 1] = my / length;
    out[3 * p + 2] = mz / length;
  }
}
