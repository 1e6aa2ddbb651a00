// The FFD's Jacobian, analytically (src/engine/ffd.ts: J = I + Σ dₚ ⊗ ∇wₚ), for the invertibility
// checks: its determinant at a point, its minimum over a grid, and the deformed box's volume.
import { bernstein, boxSize, type LatticeBox } from '../../../src/engine/ffd';

const bx = new Float64Array(4), by = new Float64Array(4), bz = new Float64Array(4);
const dbx = new Float64Array(4), dby = new Float64Array(4), dbz = new Float64Array(4);

/** det J of the deformation at the point with box coordinates (s, t, u) ∈ [0, 1]³. */
export function jacobianDeterminant(box: LatticeBox, offsets: ArrayLike<number>, s: number, t: number, u: number): number {
  const sx = boxSize(box, 0), sy = boxSize(box, 1), sz = boxSize(box, 2);
  bernstein(s, bx, dbx);
  bernstein(t, by, dby);
  bernstein(u, bz, dbz);
  let a = 1, b = 0, c = 0, d = 0, e = 1, f = 0, g = 0, h = 0, k = 1;
  for (let n = 0; n < 64; n++) {
    const i = n % 4, j = Math.floor(n / 4) % 4, l = Math.floor(n / 16);
    const ox = offsets[3 * n]!, oy = offsets[3 * n + 1]!, oz = offsets[3 * n + 2]!;
    const gx = (dbx[i]! * by[j]! * bz[l]!) / sx, gy = (bx[i]! * dby[j]! * bz[l]!) / sy, gz = (bx[i]! * by[j]! * dbz[l]!) / sz;
    a += ox * gx; b += ox * gy; c += ox * gz;
    d += oy * gx; e += oy * gy; f += oy * gz;
    g += oz * gx; h += oz * gy; k += oz * gz;
  }
  return a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g);
}

/** The smallest det J on an n × n × n grid over the box, its faces included. */
export function minJacobian(box: LatticeBox, offsets: ArrayLike<number>, n = 5): number {
  let least = Infinity;
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++)
      for (let l = 0; l < n; l++) least = Math.min(least, jacobianDeterminant(box, offsets, i / (n - 1), j / (n - 1), l / (n - 1)));
  return least;
}

// Five-point Gauss–Legendre on [0, 1]: exact for degree 9, and det J has degree 8 in each coordinate.
const ROOT = Math.sqrt(5 - 2 * Math.sqrt(10 / 7)) / 3, FAR = Math.sqrt(5 + 2 * Math.sqrt(10 / 7)) / 3;
const INNER = (322 + 13 * Math.sqrt(70)) / 900, OUTER = (322 - 13 * Math.sqrt(70)) / 900;
const NODES = [-FAR, -ROOT, 0, ROOT, FAR].map((x) => (x + 1) / 2);
const WEIGHTS = [OUTER, INNER, 128 / 225, INNER, OUTER].map((w) => w / 2);

/**
 * The deformed box's volume over its rest volume, ∫ det J: exact (Gauss–Legendre of degree 9 per
 * axis), and the true volume ratio while the deformation is invertible.
 */
export function volumeRatio(box: LatticeBox, offsets: ArrayLike<number>): number {
  let sum = 0;
  for (let i = 0; i < 5; i++)
    for (let j = 0; j < 5; j++)
      for (let l = 0; l < 5; l++) sum += WEIGHTS[i]! * WEIGHTS[j]! * WEIGHTS[l]! * jacobianDeterminant(box, offsets, NODES[i]!, NODES[j]!, NODES[l]!);
  return sum;
}
