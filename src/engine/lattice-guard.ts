// The composition guard (DESIGN.md "Geometry stays invertible"). Lattice writers add their
// displacements (paper §5: "combining each vertex's translation vectors"), and each bending writer
// keeps itself invertible (registry/actions/bend-limit.ts); but a sum of two large turns is not a
// turn: two slice stacks turned by ±α about one axis and added give the map I + (R(α) − I) +
// (R(−α) − I), whose determinant 3 + 2 cos 2α − 4 cos α is 0 at α = 60°. No bound on each writer
// short of keeping every one small prevents that, so the sum is checked where it is made.
//
// With the scalings factored out (lattice-accumulator.ts), det J = det S · det(I + ∇G), G the
// writers' summed displacement. The guard takes det(I + ∇G) at the 4 × 4 × 4 Gauss–Lobatto points
// of the box (its faces, edges and corners included, and a quadrature exact to degree 5 for the
// volume) and calls the sum sound when it is at least DET_FLOOR at every point and the volume
// within VOLUME_BAND, or no worse than one writer alone makes them (each keeps within its own
// limits, and is left as it is while the others rest). Where it is not, the accumulator turns all
// the writers back together (lattice-accumulator.ts turnBack) until it is.
//
// The check runs every frame for every object with two lattice writers, so it is made cheap. (A
// norm bound on ∇G from the control points' differences would let it skip only small
// deformations, and a bend of a few tens of degrees is not one.) Every bending writer (bend,
// follow through, anticipation, arc) moves each layer of the lattice across one box axis as one
// piece, by an affine map (a turn, a shift, the object's scale), and the Bernstein weights
// reproduce affine functions: its displacement is G(σ) = Σᵢ Bᵢ(σ_a) (tᵢ + σ_p Pᵢ + σ_q Qᵢ) in the
// box coordinates σ (p and q the next two axes after a), four layers of three vectors: its layer
// maps. For writers layered along one axis, ∇G's columns p and q are then fixed across each layer
// and column a affine across it, and so is the determinant; along two axes a and b, columns a and
// b are affine along the third axis c and column c fixed, so the determinant is a quadratic in σ_c.
// Those give the 64 determinants from a few hundred products (measureLayered, measurePair, the
// same numbers as sampling to rounding); any other sum (three axes, a writer without layers) is
// sampled in full, by sum factorisation (measureSampled).
import { boxSize, type LatticeBox } from './ffd';

/** The smallest det(I + ∇G) the guard lets a point have (lower only where one writer alone goes lower). */
export const DET_FLOOR = 0.25;
/** The volume ratio the guard keeps (of the box, the scalings' own change aside). */
export const VOLUME_BAND = [0.77, 1.3] as const;
/** A writer's layer maps: per layer (4 along its axis), t, P and Q (xyz each). */
export const LAYER_MAPS = 36;
/** The guard's constraints: one per point, two on the volume. */
export const CONSTRAINTS = 66;

/** Four-point Gauss–Lobatto on [0, 1]: the faces and two inner layers, exact for degree 5. */
const NODES = Float64Array.of(0, (1 - 1 / Math.sqrt(5)) / 2, (1 + 1 / Math.sqrt(5)) / 2, 1);
const NODE_WEIGHTS = Float64Array.of(1 / 12, 5 / 12, 5 / 12, 1 / 12);
const SAMPLES = 64;
/** Each point's quadrature weight (point p = i + 4j + 16k). */
const WEIGHTS = Float64Array.from({ length: SAMPLES }, (_, p) => NODE_WEIGHTS[p & 3]! * NODE_WEIGHTS[(p >> 2) & 3]! * NODE_WEIGHTS[p >> 4]!);
const STRIDE = [1, 4, 16] as const;

// The cubic Bernstein weights and their derivatives at the inner node l (at 1 − l: reversed, the
// derivatives negated; at 0 and 1 they pick the end values).
const L = NODES[1]!, R = 1 - L;
const B0 = R * R * R, B1 = 3 * L * R * R, B2 = 3 * L * L * R, B3 = L * L * L;
const D0 = -3 * R * R, D1 = 3 * R * R - 6 * L * R, D2 = 6 * L * R - 3 * L * L, D3 = 3 * L * L;

// Sum factorisation scratch: contracted along x (4 per row j + 4k), then y, then z.
const alongX = new Float64Array(64), slopeX = new Float64Array(64);
const plain = new Float64Array(64), slopeOfX = new Float64Array(64), slopeOfY = new Float64Array(64);
/** Per family and node (4 × 15): Σ Bᵢ Pᵢ, Σ Bᵢ Qᵢ (over the box sizes across) and Σ Bᵢ' tᵢ, Pᵢ, Qᵢ (over the size along). */
const nodeTable = new Float64Array(2 * 60);

export class LatticeGuard {
  /** det(I + ∇G) at the 64 points, from the last `measure…` call, and the volume ratio, [0]. */
  readonly dets = new Float64Array(SAMPLES);
  readonly volume = new Float64Array(1);
  /** ∇G at each point, row-major (∂G_c/∂x_d at 9 · point + 3c + d), for measureSampled. */
  private readonly gradient = new Float64Array(SAMPLES * 9);
  /** Each point's floor, and the volume's band, widened by `widen` to what each part alone makes. */
  private readonly floor = new Float64Array(SAMPLES);
  private readonly band = new Float64Array(2);
  private readonly inverseSize: Float64Array;

  constructor(box: LatticeBox) {
    this.inverseSize = Float64Array.of(1 / boxSize(box, 0), 1 / boxSize(box, 1), 1 / boxSize(box, 2));
  }

  /** What `save` kept: the determinants and then the volume. */
  private readonly saved = new Float64Array(SAMPLES + 1);

  /** Keeps the last `measure…` call's determinants and volume, for `restore`. */
  save(): void {
    const dets = this.dets, saved = this.saved;
    for (let p = 0; p < SAMPLES; p++) saved[p] = dets[p]!;
    saved[SAMPLES] = this.volume[0]!;
  }

  /** Puts back what `save` kept, as if that measure were made again. */
  restore(): void {
    const dets = this.dets, saved = this.saved;
    for (let p = 0; p < SAMPLES; p++) dets[p] = saved[p]!;
    this.volume[0] = saved[SAMPLES]!;
  }

  /** Sets the floors and the band back to DET_FLOOR and VOLUME_BAND. */
  reset(): void {
    // By hand: TypedArray.fill is a runtime call, dear at this rate.
    for (let p = 0; p < SAMPLES; p++) this.floor[p] = DET_FLOOR;
    this.band[0] = VOLUME_BAND[0];
    this.band[1] = VOLUME_BAND[1];
  }

  /** Widens the floors and the band to the determinants and volume the last `measure…` call found (one part alone). */
  widen(): void {
    const floor = this.floor, dets = this.dets;
    for (let p = 0; p < SAMPLES; p++) if (dets[p]! < floor[p]!) floor[p] = dets[p]!;
    const volume = this.volume[0]!;
    if (volume < this.band[0]!) this.band[0] = volume;
    if (volume > this.band[1]!) this.band[1] = volume;
  }

  /** Whether the last `measure…` call found a sound sum: every point at its floor or above, the volume in its band. */
  sound(): boolean {
    const floor = this.floor, dets = this.dets;
    for (let p = 0; p < SAMPLES; p++) if (dets[p]! < floor[p]!) return false;
    const volume = this.volume[0]!;
    return volume >= this.band[0]! && volume <= this.band[1]!;
  }

  /**
   * The guard's constraints on the last `measure…` call, to `out` (CONSTRAINTS floats): each
   * point's determinant over its floor, then the volume over the band's low end and under its
   * high end (negative where outside).
   */
  constraints(out: Float64Array): void {
    const floor = this.floor, dets = this.dets;
    for (let p = 0; p < SAMPLES; p++) out[p] = dets[p]! - floor[p]!;
    out[SAMPLES] = this.volume[0]! - this.band[0]!;
    out[SAMPLES + 1] = this.band[1]! - this.volume[0]!;
  }

  /** The constraints of the rest lattice (every determinant 1, the volume 1), as `constraints`. */
  restConstraints(out: Float64Array): void {
    const floor = this.floor;
    for (let p = 0; p < SAMPLES; p++) out[p] = 1 - floor[p]!;
    out[SAMPLES] = 1 - this.band[0]!;
    out[SAMPLES + 1] = this.band[1]! - 1;
  }

  /**
   * One family: the displacement of writers layered along `axis`, as their summed layer maps
   * (`maps` at `offset`, LAYER_MAPS floats).
   */
  measureLayered(maps: Float64Array, offset: number, axis: number): void {
    this.fillNodes(maps, offset, axis, 0);
    const p = (axis + 1) % 3, q = (axis + 2) % 3;
    const sa = STRIDE[axis]!, sp = STRIDE[p]!, sq = STRIDE[q]!;
    const dets = this.dets, t = nodeTable;
    let volume = 0;
    for (let n = 0, o = 0; n < 4; n++, o += 15) {
      // Columns p and q are the same all across the layer, and column a is affine across it:
      // det = col_a · (col_p × col_q), (a, p, q) being a cyclic order of (x, y, z).
      const px = t[o]!, py = t[o + 1]!, pz = t[o + 2]!, qx = t[o + 3]!, qy = t[o + 4]!, qz = t[o + 5]!;
      const cpx = px + (p === 0 ? 1 : 0), cpy = py + (p === 1 ? 1 : 0), cpz = pz + (p === 2 ? 1 : 0);
      const cqx = qx + (q === 0 ? 1 : 0), cqy = qy + (q === 1 ? 1 : 0), cqz = qz + (q === 2 ? 1 : 0);
      const wx = cpy * cqz - cpz * cqy, wy = cpz * cqx - cpx * cqz, wz = cpx * cqy - cpy * cqx;
      // col_a = e_a + T + σ_p U + σ_q V.
      const tx = t[o + 6]!, ty = t[o + 7]!, tz = t[o + 8]!;
      const ux = t[o + 9]!, uy = t[o + 10]!, uz = t[o + 11]!;
      const vx = t[o + 12]!, vy = t[o + 13]!, vz = t[o + 14]!;
      const d0 = (tx + (axis === 0 ? 1 : 0)) * wx + (ty + (axis === 1 ? 1 : 0)) * wy + (tz + (axis === 2 ? 1 : 0)) * wz;
      const dp = ux * wx + uy * wy + uz * wz;
      const dq = vx * wx + vy * wy + vz * wz;
      for (let j = 0; j < 4; j++) {
        const base = n * sa + j * sp, along = NODES[j]!;
        for (let k = 0; k < 4; k++) {
          const point = base + k * sq, across = NODES[k]!;
          const det = d0 + along * dp + across * dq;
          dets[point] = det;
          volume += WEIGHTS[point]! * det;
        }
      }
    }
    this.volume[0] = volume;
  }

  /**
   * Two families, layered along `axisF` and `axisG` (≠): the maps of each as in measureLayered.
   * At fixed nodes along the two axes, the third axis c's column is fixed and the other two are
   * affine along c: the determinant is a quadratic in σ_c.
   */
  measurePair(maps: Float64Array, offsetF: number, axisF: number, offsetG: number, axisG: number): void {
    this.fillNodes(maps, offsetF, axisF, 0);
    this.fillNodes(maps, offsetG, axisG, 60);
    const a = axisF, b = axisG, c = 3 - a - b;
    // det[col_x, col_y, col_z] = sign · det[col_a, col_b, col_c]
    const sign = (a + 1) % 3 === b ? 1 : -1;
    // Where each family keeps its blends along the other axes (P for the next axis, Q the one after).
    const fb = (a + 1) % 3 === b ? 0 : 3, fc = 3 - fb; // family F: the blend across b, across c
    const gaOff = (b + 1) % 3 === a ? 0 : 3, gc = 3 - gaOff; // family G: across a, across c
    const fSlopeB = 9 + fb, fSlopeC = 9 + fc; // F's slope terms times σ_b, σ_c
    const gSlopeA = 9 + gaOff, gSlopeC = 9 + gc;
    const t = nodeTable, dets = this.dets;
    const sa = STRIDE[a]!, sb = STRIDE[b]!, sc = STRIDE[c]!;
    let volume = 0;
    for (let na = 0; na < 4; na++) {
      const f = 15 * na, sA = NODES[na]!;
      for (let nb = 0; nb < 4; nb++) {
        const h = 60 + 15 * nb, sB = NODES[nb]!;
        // Column a: e_a + F's slope (t' + σ_b X + σ_c Y) + G's blend across a; α0 + σ_c α1.
        const a0x = t[f + 6]! + sB * t[f + fSlopeB]! + t[h + gaOff]!;
        const a0y = t[f + 7]! + sB * t[f + fSlopeB + 1]! + t[h + gaOff + 1]!;
        const a0z = t[f + 8]! + sB * t[f + fSlopeB + 2]! + t[h + gaOff + 2]!;
        const a1x = t[f + fSlopeC]!, a1y = t[f + fSlopeC + 1]!, a1z = t[f + fSlopeC + 2]!;
        // Column b: e_b + G's slope (t' + σ_a X + σ_c Y) + F's blend across b.
        const b0x = t[h + 6]! + sA * t[h + gSlopeA]! + t[f + fb]!;
        const b0y = t[h + 7]! + sA * t[h + gSlopeA + 1]! + t[f + fb + 1]!;
        const b0z = t[h + 8]! + sA * t[h + gSlopeA + 2]! + t[f + fb + 2]!;
        const b1x = t[h + gSlopeC]!, b1y = t[h + gSlopeC + 1]!, b1z = t[h + gSlopeC + 2]!;
        // Column c: e_c + both blends across c.
        const cx = t[f + fc]! + t[h + gc]!, cy = t[f + fc + 1]! + t[h + gc + 1]!, cz = t[f + fc + 2]! + t[h + gc + 2]!;
        // The identity's part of each column: e_a, e_b, e_c in xyz.
        const Ax = a0x + (a === 0 ? 1 : 0), Ay = a0y + (a === 1 ? 1 : 0), Az = a0z + (a === 2 ? 1 : 0);
        const Bx = b0x + (b === 0 ? 1 : 0), By = b0y + (b === 1 ? 1 : 0), Bz = b0z + (b === 2 ? 1 : 0);
        const Cx = cx + (c === 0 ? 1 : 0), Cy = cy + (c === 1 ? 1 : 0), Cz = cz + (c === 2 ? 1 : 0);
        // det[α, β, γ] = γ · (α × β), α = A + σ_c a1, β = B + σ_c b1: a quadratic in σ_c.
        const q0 = Cx * (Ay * Bz - Az * By) + Cy * (Az * Bx - Ax * Bz) + Cz * (Ax * By - Ay * Bx);
        const q1 =
          Cx * (Ay * b1z - Az * b1y + a1y * Bz - a1z * By) +
          Cy * (Az * b1x - Ax * b1z + a1z * Bx - a1x * Bz) +
          Cz * (Ax * b1y - Ay * b1x + a1x * By - a1y * Bx);
        const q2 = Cx * (a1y * b1z - a1z * b1y) + Cy * (a1z * b1x - a1x * b1z) + Cz * (a1x * b1y - a1y * b1x);
        const base = na * sa + nb * sb;
        for (let nc = 0; nc < 4; nc++) {
          const point = base + nc * sc, sC = NODES[nc]!;
          const det = sign * (q0 + sC * (q1 + sC * q2));
          dets[point] = det;
          volume += WEIGHTS[point]! * det;
        }
      }
    }
    this.volume[0] = volume;
  }

  /** Any displacement `general` (64 × xyz, before the scalings): ∇G at the 64 points by sum factorisation, to `gradient`, and the determinants. */
  measureSampled(general: Float64Array): void {
    this.sampleGradient(general);
    const g = this.gradient, dets = this.dets;
    let volume = 0;
    for (let p = 0, r = 0; p < SAMPLES; p++, r += 9) {
      const a = 1 + g[r]!, b = g[r + 1]!, c = g[r + 2]!;
      const d = g[r + 3]!, e = 1 + g[r + 4]!, f = g[r + 5]!;
      const h = g[r + 6]!, i = g[r + 7]!, k = 1 + g[r + 8]!;
      const det = a * (e * k - f * i) - b * (d * k - f * h) + c * (d * i - e * h);
      dets[p] = det;
      volume += WEIGHTS[p]! * det;
    }
    this.volume[0] = volume;
  }

  /**
   * Fills nodeTable at `at` with one family's blends at the four nodes along `axis`, from its
   * layer maps (t, P, Q per layer at maps[offset + 9 · layer]), scaled to box units: per node
   * Σ Bᵢ Pᵢ / size_p, Σ Bᵢ Qᵢ / size_q, then Σ Bᵢ' (tᵢ, Pᵢ, Qᵢ) / size_a.
   */
  private fillNodes(maps: Float64Array, offset: number, axis: number, at: number): void {
    const p = (axis + 1) % 3, q = (axis + 2) % 3;
    const ia = this.inverseSize[axis]!, ip = this.inverseSize[p]!, iq = this.inverseSize[q]!;
    const t = nodeTable;
    for (let v = 0; v < 9; v++) {
      const m0 = maps[offset + v]!, m1 = maps[offset + 9 + v]!, m2 = maps[offset + 18 + v]!, m3 = maps[offset + 27 + v]!;
      if (v >= 3) {
        // P (v 3–5) and Q (6–8): the blend, over the size across.
        const scale = v < 6 ? ip : iq, to = at + v - 3;
        t[to] = scale * m0;
        t[to + 15] = scale * (B0 * m0 + B1 * m1 + B2 * m2 + B3 * m3);
        t[to + 30] = scale * (B3 * m0 + B2 * m1 + B1 * m2 + B0 * m3);
        t[to + 45] = scale * m3;
      }
      const to = at + 6 + v;
      t[to] = ia * 3 * (m1 - m0);
      t[to + 15] = ia * (D0 * m0 + D1 * m1 + D2 * m2 + D3 * m3);
      t[to + 30] = -ia * (D3 * m0 + D2 * m1 + D1 * m2 + D0 * m3);
      t[to + 45] = ia * 3 * (m3 - m2);
    }
  }

  /**
   * Fills `gradient` with ∇G at the 64 points, by sum factorisation: contracting x, then y, then
   * z, each with the cubic's values and slopes at the four nodes. Written out: a helper taking the
   * four values would box them.
   */
  private sampleGradient(general: Float64Array): void {
    const gradient = this.gradient;
    const sx = this.inverseSize[0]!, sy = this.inverseSize[1]!, sz = this.inverseSize[2]!;
    for (let c = 0; c < 3; c++) {
      for (let row = 0, base = c, o = 0; row < 16; row++, base += 12, o += 4) {
        const g0 = general[base]!, g1 = general[base + 3]!, g2 = general[base + 6]!, g3 = general[base + 9]!;
        alongX[o] = g0;
        alongX[o + 1] = B0 * g0 + B1 * g1 + B2 * g2 + B3 * g3;
        alongX[o + 2] = B3 * g0 + B2 * g1 + B1 * g2 + B0 * g3;
        alongX[o + 3] = g3;
        slopeX[o] = 3 * (g1 - g0);
        slopeX[o + 1] = D0 * g0 + D1 * g1 + D2 * g2 + D3 * g3;
        slopeX[o + 2] = -(D3 * g0 + D2 * g1 + D1 * g2 + D0 * g3);
        slopeX[o + 3] = 3 * (g3 - g2);
      }
      for (let k = 0; k < 4; k++) {
        for (let s = 0; s < 4; s++) {
          const r = 16 * k + s;
          const x0 = alongX[r]!, x1 = alongX[r + 4]!, x2 = alongX[r + 8]!, x3 = alongX[r + 12]!;
          plain[r] = x0;
          plain[r + 4] = B0 * x0 + B1 * x1 + B2 * x2 + B3 * x3;
          plain[r + 8] = B3 * x0 + B2 * x1 + B1 * x2 + B0 * x3;
          plain[r + 12] = x3;
          slopeOfY[r] = 3 * (x1 - x0);
          slopeOfY[r + 4] = D0 * x0 + D1 * x1 + D2 * x2 + D3 * x3;
          slopeOfY[r + 8] = -(D3 * x0 + D2 * x1 + D1 * x2 + D0 * x3);
          slopeOfY[r + 12] = 3 * (x3 - x2);
          const d0 = slopeX[r]!, d1 = slopeX[r + 4]!, d2 = slopeX[r + 8]!, d3 = slopeX[r + 12]!;
          slopeOfX[r] = d0;
          slopeOfX[r + 4] = B0 * d0 + B1 * d1 + B2 * d2 + B3 * d3;
          slopeOfX[r + 8] = B3 * d0 + B2 * d1 + B1 * d2 + B0 * d3;
          slopeOfX[r + 12] = d3;
        }
      }
      for (let st = 0; st < 16; st++) {
        const a0 = slopeOfX[st]!, a1 = slopeOfX[16 + st]!, a2 = slopeOfX[32 + st]!, a3 = slopeOfX[48 + st]!;
        const b0 = slopeOfY[st]!, b1 = slopeOfY[16 + st]!, b2 = slopeOfY[32 + st]!, b3 = slopeOfY[48 + st]!;
        const p0 = plain[st]!, p1 = plain[16 + st]!, p2 = plain[32 + st]!, p3 = plain[48 + st]!;
        let g = 9 * st + 3 * c;
        gradient[g] = sx * a0;
        gradient[g + 1] = sy * b0;
        gradient[g + 2] = sz * 3 * (p1 - p0);
        g += 144;
        gradient[g] = sx * (B0 * a0 + B1 * a1 + B2 * a2 + B3 * a3);
        gradient[g + 1] = sy * (B0 * b0 + B1 * b1 + B2 * b2 + B3 * b3);
        gradient[g + 2] = sz * (D0 * p0 + D1 * p1 + D2 * p2 + D3 * p3);
        g += 144;
        gradient[g] = sx * (B3 * a0 + B2 * a1 + B1 * a2 + B0 * a3);
        gradient[g + 1] = sy * (B3 * b0 + B2 * b1 + B1 * b2 + B0 * b3);
        gradient[g + 2] = -sz * (D3 * p0 + D2 * p1 + D1 * p2 + D0 * p3);
        g += 144;
        gradient[g] = sx * a3;
        gradient[g + 1] = sy * b3;
        gradient[g + 2] = sz * 3 * (p3 - p2);
      }
    }
  }
}

/**
 * Reads the layer maps along `axis` of the displacement `general` into `out` at `offset`: per
 * layer i, tᵢ (its corner, σ_p = σ_q = 0), Pᵢ (across the layer along p, the next axis) and Qᵢ
 * (along q, the one after). `mode` 0 writes them, -1 writes them negated (before a writer adds),
 * +1 adds them (after): the difference is the writer's own, whatever the others added.
 */
export function readLayerMaps(general: Float64Array, axis: number, out: Float64Array, offset: number, mode: number): void {
  const p = (axis + 1) % 3, q = (axis + 2) % 3;
  const sa = 3 * STRIDE[axis]!, sp = 9 * STRIDE[p]!, sq = 9 * STRIDE[q]!;
  for (let i = 0, o = offset; i < 4; i++, o += 9) {
    const w = i * sa;
    for (let c = 0; c < 3; c++) {
      const t = general[w + c]!;
      const tp = general[w + sp + c]! - t, tq = general[w + sq + c]! - t;
      if (mode === 0) {
        out[o + c] = t;
        out[o + 3 + c] = tp;
        out[o + 6 + c] = tq;
      } else if (mode < 0) {
        out[o + c] = -t;
        out[o + 3 + c] = -tp;
        out[o + 6 + c] = -tq;
      } else {
        out[o + c] = out[o + c]! + t;
        out[o + 3 + c] = out[o + 3 + c]! + tp;
        out[o + 6 + c] = out[o + 6 + c]! + tq;
      }
    }
  }
}

/**
 * The displacement the layer maps along `axis` (`maps` at `offset`) make, to `lattice`: point
 * (i, j, k) along (axis, p, q) moves by tᵢ + (j/3) Pᵢ + (k/3) Qᵢ. `mode` 0 writes it, 1 adds it.
 */
export function writeLayerMaps(maps: Float64Array, offset: number, axis: number, lattice: Float64Array, mode: number): void {
  const p = (axis + 1) % 3, q = (axis + 2) % 3;
  const sa = 3 * STRIDE[axis]!, sp = 3 * STRIDE[p]!, sq = 3 * STRIDE[q]!;
  for (let i = 0, o = offset; i < 4; i++, o += 9) {
    const tx = maps[o]!, ty = maps[o + 1]!, tz = maps[o + 2]!;
    const px = maps[o + 3]! / 3, py = maps[o + 4]! / 3, pz = maps[o + 5]! / 3;
    const qx = maps[o + 6]! / 3, qy = maps[o + 7]! / 3, qz = maps[o + 8]! / 3;
    for (let k = 0; k < 4; k++) {
      const ax = tx + k * qx, ay = ty + k * qy, az = tz + k * qz;
      for (let j = 0, w = i * sa + k * sq; j < 4; j++, w += sp) {
        if (mode === 0) {
          lattice[w] = ax + j * px;
          lattice[w + 1] = ay + j * py;
          lattice[w + 2] = az + j * pz;
        } else {
          lattice[w] = lattice[w]! + ax + j * px;
          lattice[w + 1] = lattice[w + 1]! + ay + j * py;
          lattice[w + 2] = lattice[w + 2]! + az + j * pz;
        }
      }
    }
  }
}
