// paper §5, Figure 4: a 4×4×4 free-form deformation lattice sized to a model's bounding box, with
// trivariate cubic Bernstein weights (Sederberg & Parry). Control points are stored as offsets from
// the rest grid, so an all-zero lattice is an exact no-op: since the Bernstein basis reproduces
// linear functions, the rest grid maps every point to itself and only the offsets move it.
// This is the CPU reference; src/shaders/ffd.glsl.ts is the same formula on the GPU.

export const LATTICE_SIZE = 4;
export const LATTICE_POINTS = 64;
export const LATTICE_FLOATS = LATTICE_POINTS * 3;

export interface LatticeBox {
  min: readonly [number, number, number];
  max: readonly [number, number, number];
}

export function latticeIndex(i: number, j: number, k: number): number {
  return i + LATTICE_SIZE * j + LATTICE_SIZE * LATTICE_SIZE * k;
}

/** Extent of the box, never zero, so a flat model still has a well-defined lattice. */
export function boxSize(box: LatticeBox, axis: number): number {
  return Math.max(box.max[axis]! - box.min[axis]!, 1e-6);
}

/** Rest position of control point `index` along `axis`. */
export function restCoordinate(box: LatticeBox, index: number, axis: number): number {
  const step = axis === 0 ? index % 4 : axis === 1 ? Math.floor(index / 4) % 4 : Math.floor(index / 16);
  return box.min[axis]! + (step / 3) * boxSize(box, axis);
}

/** Cubic Bernstein weights B0..B3 at s and their derivatives, written to `b` and `db`. */
export function bernstein(s: number, b: Float64Array, db: Float64Array): void {
  const r = 1 - s;
  b[0] = r * r * r;
  b[1] = 3 * s * r * r;
  b[2] = 3 * s * s * r;
  b[3] = s * s * s;
  db[0] = -3 * r * r;
  db[1] = 3 * r * r - 6 * s * r;
  db[2] = 6 * s * r - 3 * s * s;
  db[3] = 3 * s * s;
}

const bx = new Float64Array(4), by = new Float64Array(4), bz = new Float64Array(4);
const dbx = new Float64Array(4), dby = new Float64Array(4), dbz = new Float64Array(4);
const clamp01 = (v: number) => (v < 0 ? 0 : v > 1 ? 1 : v);

/**
 * Deforms one point (and optionally its normal) of a model in the lattice `box` whose control
 * points are displaced by `offsets` (64 × xyz). Writes [x, y, z] to `out` at `o`, and the unit
 * normal to `normalOut` when given: the normal is carried by the cofactor matrix of the Jacobian
 * J = I + Σ d ⊗ ∇w, i.e. n' ∝ nx (c1 × c2) + ny (c2 × c0) + nz (c0 × c1) for J's columns c.
 */
export function deformVertex(
  box: LatticeBox,
  offsets: ArrayLike<number>,
  px: number, py: number, pz: number,
  out: Float32Array | Float64Array | number[], o: number,
  nx = 0, ny = 0, nz = 0,
  normalOut?: Float32Array | Float64Array | number[], no = 0,
): void {
  const sxSize = boxSize(box, 0), sySize = boxSize(box, 1), szSize = boxSize(box, 2);
  bernstein(clamp01((px - box.min[0]) / sxSize), bx, dbx);
  bernstein(clamp01((py - box.min[1]) / sySize), by, dby);
  bernstein(clamp01((pz - box.min[2]) / szSize), bz, dbz);
  let dx = 0, dy = 0, dz = 0;
  // Jacobian columns c0 = ∂p'/∂x, c1 = ∂p'/∂y, c2 = ∂p'/∂z, starting from the identity.
  let c0x = 1, c0y = 0, c0z = 0, c1x = 0, c1y = 1, c1z = 0, c2x = 0, c2y = 0, c2z = 1;
  for (let k = 0; k < 4; k++) {
    for (let j = 0; j < 4; j++) {
      const wjk = by[j]! * bz[k]!;
      const gyjk = dby[j]! * bz[k]! / sySize;
      const gzjk = by[j]! * dbz[k]! / szSize;
      for (let i = 0; i < 4; i++) {
        const base = 3 * (i + 4 * j + 16 * k);
        const ox = offsets[base]!, oy = offsets[base + 1]!, oz = offsets[base + 2]!;
        if (ox === 0 && oy === 0 && oz === 0) continue;
        const w = bx[i]! * wjk;
        dx += w * ox; dy += w * oy; dz += w * oz;
        const gx = dbx[i]! * wjk / sxSize, gy = bx[i]! * gyjk, gz = bx[i]! * gzjk;
        c0x += ox * gx; c0y += oy * gx; c0z += oz * gx;
        c1x += ox * gy; c1y += oy * gy; c1z += oz * gy;
        c2x += ox * gz; c2y += oy * gz; c2z += oz * gz;
      }
    }
  }
  out[o] = px + dx;
  out[o + 1] = py + dy;
  out[o + 2] = pz + dz;
  if (!normalOut) return;
  // cofactor(J) · n, without inverting J
  const mx = nx * (c1y * c2z - c1z * c2y) + ny * (c2y * c0z - c2z * c0y) + nz * (c0y * c1z - c0z * c1y);
  const my = nx * (c1z * c2x - c1x * c2z) + ny * (c2z * c0x - c2x * c0z) + nz * (c0z * c1x - c0x * c1z);
  const mz = nx * (c1x * c2y - c1y * c2x) + ny * (c2x * c0y - c2y * c0x) + nz * (c0x * c1y - c0y * c1x);
  const length = Math.hypot(mx, my, mz) || 1;
  normalOut[no] = mx / length;
  normalOut[no + 1] = my / length;
  normalOut[no + 2] = mz / length;
}

/** Deforms a whole position buffer (xyz per vertex) into `target`; used for collision proxies. */
export function deformPositions(box: LatticeBox, offsets: ArrayLike<number>, positions: ArrayLike<number>, target: Float32Array): void {
  for (let v = 0; v < positions.length; v += 3) {
    deformVertex(box, offsets, positions[v]!, positions[v + 1]!, positions[v + 2]!, target, v);
  }
}
