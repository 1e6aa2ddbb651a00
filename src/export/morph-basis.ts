// The lattice deformation as glTF morph targets, without loss. A vertex's FFD displacement is
// linear in the 192 lattice offsets, d(v) = Σ_c B_c(v) · o_c (B_c the product of the three cubic
// Bernstein weights at the vertex's clamped box coordinates, as in engine/ffd.ts), so if an
// object's sampled offsets o(t) span an r-dimensional subspace with orthonormal basis e_1..e_r,
// o(t) = Σ_k w_k(t) e_k and d(v, t) = Σ_k w_k(t) · d_k(v) with d_k(v) = Σ_c B_c(v) · e_k[c]:
// r morph targets (d_k) and per-frame weights (w_k), exact up to float rounding.
import { Matrix, SingularValueDecomposition } from 'ml-matrix';
import { bernstein, boxSize, LATTICE_FLOATS, LATTICE_POINTS, type LatticeBox } from '../engine/ffd';

export interface MorphBasis {
  /** The number of morph targets: the numerical rank of the sampled offsets. */
  rank: number;
  /** rank × 192, row k the k-th basis vector (orthonormal rows, by descending singular value). */
  basis: Float64Array;
  /** frames × rank: frame f's offsets are Σ_k weights[f·rank + k] · basis row k. */
  weights: Float64Array;
  /** The kept singular values, descending (how much each target carries). */
  singularValues: Float64Array;
}

export interface RankTolerance {
  /** Singular values at or below relative · σ_max are dropped (float rounding of the offsets). */
  relative: number;
  /** …and at or below this, whatever σ_max (a lattice that never moves has rank 0). */
  absolute: number;
}

export const DEFAULT_TOLERANCE: RankTolerance = { relative: 1e-9, absolute: 1e-12 };

/** Rows folded into the running factor at a time: the SVDs stay ≤ (192 + this) × 192 however long the bake. */
const CHUNK_ROWS = 256;

/**
 * An orthonormal basis of the row space of `offsets` (frames × 192, row-major) and each frame's
 * coordinates in it. The SVD runs on chunks of rows against a running factor diag(σ)·Vᵀ of the rows
 * so far, which has the same row space (and singular values) as all of them, so a long bake
 * never builds a frames × 192 matrix for ml-matrix.
 */
export function morphBasis(offsets: Float64Array, frames: number, tolerance: RankTolerance = DEFAULT_TOLERANCE): MorphBasis {
  if (offsets.length !== frames * LATTICE_FLOATS) throw new Error(`expected ${frames} × ${LATTICE_FLOATS} offsets, got ${offsets.length}`);
  let factor: number[][] = []; // rows σ_k · v_kᵀ
  let basis: number[][] = [];
  let sigma: number[] = [];
  for (let first = 0; first < frames; first += CHUNK_ROWS) {
    const rows = factor.slice();
    for (let f = first; f < Math.min(frames, first + CHUNK_ROWS); f++) {
      const row = offsets.subarray(f * LATTICE_FLOATS, (f + 1) * LATTICE_FLOATS);
      if (row.some((v) => v !== 0)) rows.push(Array.from(row));
    }
    if (rows.length === factor.length) continue; // nothing new in this chunk
    const svd = new SingularValueDecomposition(new Matrix(rows), { computeLeftSingularVectors: false, autoTranspose: true });
    const s = svd.diagonal;
    const v = svd.rightSingularVectors; // 192 × min(rows, 192), a right singular vector per column
    // σ_max only grows as rows are added, so what falls below the running threshold falls below the final one.
    const threshold = Math.max(tolerance.relative * (s[0] ?? 0), tolerance.absolute);
    const kept = s.filter((value) => value > threshold).length;
    sigma = s.slice(0, kept);
    basis = Array.from({ length: kept }, (_, k) => v.getColumn(k));
    factor = basis.map((column, k) => column.map((x) => x * sigma[k]!));
  }
  const rank = basis.length;
  const flat = new Float64Array(rank * LATTICE_FLOATS);
  basis.forEach((column, k) => flat.set(column, k * LATTICE_FLOATS));
  const weights = new Float64Array(frames * rank);
  for (let f = 0; f < frames; f++) {
    const row = f * LATTICE_FLOATS;
    for (let k = 0; k < rank; k++) {
      let dot = 0;
      for (let c = 0; c < LATTICE_FLOATS; c++) dot += offsets[row + c]! * flat[k * LATTICE_FLOATS + c]!;
      weights[f * rank + k] = dot;
    }
  }
  return { rank, basis: flat, weights, singularValues: Float64Array.from(sigma) };
}

const bx = new Float64Array(4), by = new Float64Array(4), bz = new Float64Array(4), db = new Float64Array(4);
const clamp01 = (v: number) => (v < 0 ? 0 : v > 1 ? 1 : v);

/** The 64 lattice weights B_c of the point (x, y, z) in `box` (clamped as engine/ffd.ts clamps), into `out`. */
export function latticeWeights(box: LatticeBox, x: number, y: number, z: number, out: Float64Array): void {
  bernstein(clamp01((x - box.min[0]) / boxSize(box, 0)), bx, db);
  bernstein(clamp01((y - box.min[1]) / boxSize(box, 1)), by, db);
  bernstein(clamp01((z - box.min[2]) / boxSize(box, 2)), bz, db);
  for (let k = 0; k < 4; k++) {
    for (let j = 0; j < 4; j++) {
      const wjk = by[j]! * bz[k]!;
      for (let i = 0; i < 4; i++) out[i + 4 * j + 16 * k] = bx[i]! * wjk;
    }
  }
}

/**
 * The morph targets: for each basis vector, every vertex's displacement under it
 * (xyz per vertex, relative to the rest position), for `positions` (xyz per vertex, model space).
 */
export function basisDisplacements(box: LatticeBox, positions: ArrayLike<number>, basis: Float64Array, rank: number): Float32Array[] {
  const targets = Array.from({ length: rank }, () => new Float32Array(positions.length));
  const w = new Float64Array(LATTICE_POINTS);
  for (let v = 0; v < positions.length; v += 3) {
    latticeWeights(box, positions[v]!, positions[v + 1]!, positions[v + 2]!, w);
    for (let k = 0; k < rank; k++) {
      const e = k * LATTICE_FLOATS;
      let dx = 0, dy = 0, dz = 0;
      for (let c = 0; c < LATTICE_POINTS; c++) {
        const weight = w[c]!;
        dx += weight * basis[e + 3 * c]!;
        dy += weight * basis[e + 3 * c + 1]!;
        dz += weight * basis[e + 3 * c + 2]!;
      }
      const target = targets[k]!;
      target[v] = dx;
      target[v + 1] = dy;
      target[v + 2] = dz;
    }
  }
  return targets;
}
