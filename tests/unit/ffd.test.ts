// paper §5, Figure 4: the 4×4×4 free-form deformation lattice (Sederberg & Parry), checked against
// a brute-force triple Bernstein sum with seeded random lattices, as three-mesh-bvh checks its BVH.
import { describe, expect, it } from 'vitest';
import {
  LATTICE_FLOATS,
  bernstein,
  deformPositions,
  deformVertex,
  latticeIndex,
  restCoordinate,
  type LatticeBox,
} from '../../src/engine/ffd';
import { mulberry32, uniform, type Random } from './helpers/random';

type V3 = [number, number, number];
type M3 = [V3, V3, V3]; // rows

const BINOMIAL = [1, 3, 3, 1];
const bern = (i: number, s: number) => BINOMIAL[i]! * s ** i * (1 - s) ** (3 - i);

/** Rest position of control point (i, j, k), written from the box alone. */
function restPoint(box: LatticeBox, i: number, j: number, k: number): V3 {
  const at = (axis: number, step: number) => box.min[axis]! + (step / 3) * (box.max[axis]! - box.min[axis]!);
  return [at(0, i), at(1, j), at(2, k)];
}

/** Brute force, straight from the definition: p' = Σ_ijk B_i(s) B_j(t) B_k(u) (P_ijk + d_ijk). */
function bruteForce(box: LatticeBox, offsets: ArrayLike<number>, p: V3): V3 {
  const local = [0, 1, 2].map((a) => (p[a]! - box.min[a]!) / (box.max[a]! - box.min[a]!));
  const out: V3 = [0, 0, 0];
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++)
      for (let k = 0; k < 4; k++) {
        const w = bern(i, local[0]!) * bern(j, local[1]!) * bern(k, local[2]!);
        const rest = restPoint(box, i, j, k);
        const base = 3 * (i + 4 * j + 16 * k);
        for (let a = 0; a < 3; a++) out[a] = out[a]! + w * (rest[a]! + offsets[base + a]!);
      }
  return out;
}

function deform(box: LatticeBox, offsets: ArrayLike<number>, p: V3, n: V3 = [0, 0, 1]): { position: V3; normal: V3 } {
  const position = new Float64Array(3);
  const normal = new Float64Array(3);
  deformVertex(box, offsets, p[0], p[1], p[2], position, 0, n[0], n[1], n[2], normal, 0);
  return { position: [...position] as V3, normal: [...normal] as V3 };
}

const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalize = (a: V3): V3 => { const l = Math.hypot(...a); return [a[0] / l, a[1] / l, a[2] / l]; };
const mulMV = (m: M3, v: V3): V3 => [dot(m[0], v), dot(m[1], v), dot(m[2], v)];
const transpose = (m: M3): M3 => [[m[0][0], m[1][0], m[2][0]], [m[0][1], m[1][1], m[2][1]], [m[0][2], m[1][2], m[2][2]]];
const det = (m: M3) => dot(m[0], cross(m[1], m[2]));

/** Explicit inverse by the adjugate. */
function inverse(m: M3): M3 {
  const [r0, r1, r2] = m;
  const d = det(m);
  const c0 = cross(r1, r2), c1 = cross(r2, r0), c2 = cross(r0, r1); // columns of the inverse, times det
  return transpose([c0, c1, c2]).map((row) => row.map((x) => x / d)) as M3;
}

/** Oracle for the normal: normalize(J⁻ᵀ n), with J by central differences of the brute-force map. */
function normalOracle(box: LatticeBox, offsets: ArrayLike<number>, p: V3, n: V3): V3 {
  const h = 1e-6;
  const columns = [0, 1, 2].map((a) => {
    const plus = [...p] as V3, minus = [...p] as V3;
    plus[a] = p[a]! + h; minus[a] = p[a]! - h;
    return sub(bruteForce(box, offsets, plus), bruteForce(box, offsets, minus)).map((x) => x / (2 * h)) as V3;
  });
  const jacobian = transpose(columns as M3); // J[r][c] = ∂p'_r/∂x_c
  return normalize(mulMV(transpose(inverse(jacobian)), n));
}

function randomBox(random: Random): LatticeBox {
  const min: V3 = [uniform(random, -2, 1), uniform(random, -2, 1), uniform(random, -2, 1)];
  return { min, max: [min[0] + uniform(random, 0.3, 3), min[1] + uniform(random, 0.3, 3), min[2] + uniform(random, 0.3, 3)] };
}

/** Offsets up to `scale` of the box size per axis (small enough that J stays invertible). */
function randomOffsets(random: Random, box: LatticeBox, scale: number): Float64Array {
  const offsets = new Float64Array(LATTICE_FLOATS);
  for (let p = 0; p < 64; p++)
    for (let a = 0; a < 3; a++) offsets[3 * p + a] = uniform(random, -scale, scale) * (box.max[a]! - box.min[a]!);
  return offsets;
}

/** A point inside the box, `margin` (as a fraction) away from its faces. */
function randomPoint(random: Random, box: LatticeBox, margin = 0): V3 {
  return [0, 1, 2].map((a) => box.min[a]! + uniform(random, margin, 1 - margin) * (box.max[a]! - box.min[a]!)) as V3;
}

const randomUnit = (random: Random): V3 => normalize([uniform(random, -1, 1), uniform(random, -1, 1), uniform(random, -1, 1)]);

const DUCK: LatticeBox = { min: [-0.51182, -0.43, -0.32], max: [0.51182, 0.43, 0.32] };

describe('lattice layout', () => {
  it('lays the 64 rest control points on an even 4×4×4 grid over the box, x fastest', () => {
    for (let k = 0; k < 4; k++)
      for (let j = 0; j < 4; j++)
        for (let i = 0; i < 4; i++) {
          const index = latticeIndex(i, j, k);
          expect(index).toBe(i + 4 * j + 16 * k);
          const rest = restPoint(DUCK, i, j, k);
          for (let a = 0; a < 3; a++) expect(restCoordinate(DUCK, index, a)).toBeCloseTo(rest[a]!, 15);
        }
  });

  it('bernstein gives the cubic Bernstein weights and their derivatives', () => {
    const b = new Float64Array(4), db = new Float64Array(4);
    for (const s of [0, 0.2, 0.5, 0.9, 1]) {
      bernstein(s, b, db);
      for (let i = 0; i < 4; i++) {
        expect(b[i]).toBeCloseTo(bern(i, s), 15);
        expect(db[i]).toBeCloseTo((bern(i, s + 1e-6) - bern(i, s - 1e-6)) / 2e-6, 8);
      }
    }
  });
});

describe('deformVertex with zero offsets', () => {
  it('is an exact no-op on positions and leaves normals unchanged (seed 7)', () => {
    const random = mulberry32(7);
    const zero = new Float64Array(LATTICE_FLOATS);
    for (let n = 0; n < 200; n++) {
      const box = randomBox(random);
      const p = randomPoint(random, box);
      const normal = randomUnit(random);
      const result = deform(box, zero, p, normal);
      expect(result.position).toEqual(p); // bit-exact: every zero offset is skipped
      for (let a = 0; a < 3; a++) expect(Math.abs(result.normal[a]! - normal[a]!)).toBeLessThanOrEqual(1e-15);
    }
  });

  it('maps every rest control point to itself', () => {
    const zero = new Float64Array(LATTICE_FLOATS);
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 4; j++)
        for (let k = 0; k < 4; k++) {
          const rest = restPoint(DUCK, i, j, k);
          const out = deform(DUCK, zero, rest).position;
          for (let a = 0; a < 3; a++) expect(out[a]).toBeCloseTo(rest[a]!, 14);
        }
  });

  it('moves a corner of the box exactly by its corner control point offset (seed 11)', () => {
    const offsets = randomOffsets(mulberry32(11), DUCK, 0.2);
    for (const [i, j, k] of [[0, 0, 0], [3, 0, 0], [0, 3, 3], [3, 3, 3]] as const) {
      const base = 3 * latticeIndex(i, j, k);
      const rest = restPoint(DUCK, i, j, k);
      const out = deform(DUCK, offsets, rest).position;
      for (let a = 0; a < 3; a++) expect(out[a]).toBeCloseTo(rest[a]! + offsets[base + a]!, 14);
    }
  });
});

describe('deformVertex against the brute-force Bernstein sum', () => {
  for (const seed of [3, 1234, 987654]) {
    it(`positions agree within 1e-9 (seed ${seed})`, () => {
      const random = mulberry32(seed);
      for (let lattice = 0; lattice < 20; lattice++) {
        const box = randomBox(random);
        const offsets = randomOffsets(random, box, 0.4);
        for (let n = 0; n < 25; n++) {
          const p = randomPoint(random, box);
          const got = deform(box, offsets, p).position;
          const want = bruteForce(box, offsets, p);
          for (let a = 0; a < 3; a++) expect(Math.abs(got[a]! - want[a]!)).toBeLessThan(1e-9);
        }
      }
    });

    it(`normals agree with the inverse-transpose of a finite-difference Jacobian within 1e-6 (seed ${seed})`, () => {
      const random = mulberry32(seed + 1);
      for (let lattice = 0; lattice < 20; lattice++) {
        const box = randomBox(random);
        const offsets = randomOffsets(random, box, 0.08);
        for (let n = 0; n < 10; n++) {
          const p = randomPoint(random, box, 0.01); // inside, where the weights are not clamped
          const normal = randomUnit(random);
          const got = deform(box, offsets, p, normal).normal;
          const want = normalOracle(box, offsets, p, normal);
          for (let a = 0; a < 3; a++) expect(Math.abs(got[a]! - want[a]!)).toBeLessThan(1e-6);
        }
      }
    });
  }
});

describe('linear precision: an affine lattice reproduces the affine map', () => {
  for (const seed of [5, 31337]) {
    it(`lattice A·P_rest + b deforms every point to A·p + b and normals by A⁻ᵀ (seed ${seed})`, () => {
      const random = mulberry32(seed);
      for (let round = 0; round < 10; round++) {
        const box = randomBox(random);
        // A near the identity (det > 0), so the deformed normal keeps its orientation.
        const A = [0, 1, 2].map((r) => [0, 1, 2].map((c) => (r === c ? 1 : 0) + uniform(random, -0.4, 0.4))) as M3;
        const b: V3 = [uniform(random, -1, 1), uniform(random, -1, 1), uniform(random, -1, 1)];
        expect(det(A)).toBeGreaterThan(0);
        const offsets = new Float64Array(LATTICE_FLOATS);
        for (let i = 0; i < 4; i++)
          for (let j = 0; j < 4; j++)
            for (let k = 0; k < 4; k++) {
              const rest = restPoint(box, i, j, k);
              const moved = mulMV(A, rest);
              for (let a = 0; a < 3; a++) offsets[3 * latticeIndex(i, j, k) + a] = moved[a]! + b[a]! - rest[a]!;
            }
        const inverseTranspose = transpose(inverse(A));
        for (let n = 0; n < 20; n++) {
          const p = randomPoint(random, box);
          const normal = randomUnit(random);
          const got = deform(box, offsets, p, normal);
          const want = mulMV(A, p);
          for (let a = 0; a < 3; a++) expect(Math.abs(got.position[a]! - (want[a]! + b[a]!))).toBeLessThan(1e-9);
          const wantNormal = normalize(mulMV(inverseTranspose, normal));
          for (let a = 0; a < 3; a++) expect(Math.abs(got.normal[a]! - wantNormal[a]!)).toBeLessThan(1e-9);
        }
      }
    });
  }
});

describe('deformPositions', () => {
  it('deforms a whole buffer like deformVertex point by point (seed 99)', () => {
    const random = mulberry32(99);
    const offsets = randomOffsets(random, DUCK, 0.3);
    const positions = new Float32Array(3 * 50);
    for (let v = 0; v < 50; v++) positions.set(randomPoint(random, DUCK), 3 * v);
    const target = new Float32Array(positions.length);
    deformPositions(DUCK, offsets, positions, target);
    for (let v = 0; v < 50; v++) {
      const want = bruteForce(DUCK, offsets, [positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!]);
      for (let a = 0; a < 3; a++) expect(target[3 * v + a]).toBeCloseTo(want[a]!, 5);
    }
  });
});
