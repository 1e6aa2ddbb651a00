// The bend along a box axis (Bend Direction one of ±X, ±Y, ±Z), the common case of bend.ts: the
// same circle as BendWriter, in closed form. The length axis L is then a box axis too, its lattice
// layers equally spaced (s_i = s₀ + i·Δ), so the half-angles θ_i/2 follow by angle addition from
// two sines and two cosines (one of each when the centre lies on a layer, s₀ = 0), and the pin —
// the Bernstein weights being a product per axis — reduces to sums over the four layers. Each
// control point is then written once, from its L and D layers, with no intermediate table.
// Its curvature is held within bend-limit.ts's rule. tests/unit/bend-axis.test.ts checks it
// against BendWriter.
import type { Vector3 } from 'three';
import { bernstein, boxSize, LATTICE_FLOATS, restCoordinate, type LatticeBox } from '../../ffd';
import { expandAxis, type LatticeWriter } from '../../lattice-accumulator';
import { LAYER_MAPS } from '../../lattice-guard';
import { curvatureLimit } from './bend-limit';

/** Per-frame scratch: sin θ_i (0–3) and 1 − cos θ_i (4–7) of the four L layers. */
const turns = new Float64Array(8);
const ZERO_SEPARABLE = new Float64Array(12);
const UNIT_SCALE = Float64Array.of(1, 1, 1);
const scratch = new Float64Array(LATTICE_FLOATS);
/** The Bend Center's displacement along L and D this frame. */
const pins = new Float64Array(2);
const STRIDES = [1, 4, 16] as const;

export class AxisBendWriter implements LatticeWriter {
  /** This frame's amount, [0] (0 = rest, 1 = full): a typed array, whose stores never box a double. */
  readonly amount = new Float64Array(1);
  /** The composition guard's share of the bend, [0]: 1 but while it turns the bend back (LatticeWriter.share). */
  readonly share = Float64Array.of(1);
  /** This frame's curvature, [0]: curvature × amount, held within the limits (and times the share). */
  private readonly bent = new Float64Array(1);
  /** The largest curvature towards +D and towards −D (bend-limit.ts): a typed array, read as raw doubles. */
  private readonly limits = new Float64Array(2);
  /** Lattice-index strides (1, 4, 16) of L, D and the third axis O, and the xyz component of each. */
  private readonly strideL: number;
  private readonly strideD: number;
  private readonly strideO: number;
  private readonly componentL: number;
  private readonly componentD: number;
  private readonly componentO: number;
  /** The third axis O: the bend leaves it as the separable map's. */
  readonly untouchedAxis: number;
  /** L: each layer across it turns as one piece (LatticeWriter.layerAxis). */
  readonly layerAxis: number;
  /** Sign of D along its box axis. */
  private readonly signD: number;
  /** s of layer 0 along L, and the spacing of the layers. */
  private readonly s0: number;
  private readonly ds: number;
  /** a (along D) of the four D layers. */
  private readonly across: Float64Array;
  /** The Bend Center's Bernstein weights along L, and Σ wD·a, Σ wD, Σ wO. */
  private readonly pinL: Float64Array;
  private readonly pinAcross: number;
  private readonly pinD: number;
  private readonly pinO: number;

  constructor(
    box: LatticeBox,
    center: Vector3,
    lengthAxis: number,
    directionAxis: number,
    signD: number,
    /** Curvature at amount 1, per model unit. */
    readonly curvature: number,
  ) {
    const other = 3 - lengthAxis - directionAxis;
    this.strideL = STRIDES[lengthAxis as 0 | 1 | 2];
    this.strideD = STRIDES[directionAxis as 0 | 1 | 2];
    this.strideO = STRIDES[other as 0 | 1 | 2];
    this.componentL = lengthAxis;
    this.componentD = directionAxis;
    this.componentO = other;
    this.untouchedAxis = other;
    this.layerAxis = lengthAxis;
    this.signD = signD;
    const layer = (axis: number, i: number) => restCoordinate(box, i * STRIDES[axis as 0 | 1 | 2], axis) - center.getComponent(axis);
    this.s0 = layer(lengthAxis, 0);
    this.ds = boxSize(box, lengthAxis) / 3;
    this.across = Float64Array.from([0, 1, 2, 3], (i) => signD * layer(directionAxis, i));
    const nearest = Math.min(...this.across), farthest = Math.max(...this.across);
    const mean = (nearest + farthest) / 2;
    this.limits[0] = curvatureLimit(farthest, mean, this.ds);
    this.limits[1] = curvatureLimit(-nearest, -mean, this.ds);
    const weights = (axis: number) => {
      const b = new Float64Array(4);
      const s = (center.getComponent(axis) - box.min[axis]!) / boxSize(box, axis);
      bernstein(Math.min(1, Math.max(0, s)), b, new Float64Array(4));
      return b;
    };
    this.pinL = weights(lengthAxis);
    const wD = weights(directionAxis), wO = weights(other);
    this.pinAcross = wD.reduce((sum, w, i) => sum + w * this.across[i]!, 0);
    this.pinD = wD.reduce((sum, w) => sum + w, 0);
    this.pinO = wO.reduce((sum, w) => sum + w, 0);
  }

  /** Fills `turns` with sin θ_i and 1 − cos θ_i of the four L layers; false when there is no bend. */
  private turn(): boolean {
    let k = this.curvature * this.amount[0]!;
    const towards = this.limits[0]!, away = this.limits[1]!;
    if (k > towards) k = towards;
    else if (k < -away) k = -away;
    k *= this.share[0]!;
    if (Math.abs(k) < 1e-12) return false;
    this.bent[0] = k;
    // Half-angles h_i = h₀ + i·δ; sin θ = 2 sin h cos h and 1 − cos θ = 2 sin² h (no cancellation).
    const h0 = 0.5 * k * this.s0, delta = 0.5 * k * this.ds;
    const sd = Math.sin(delta), cd = Math.cos(delta);
    let sh = 0, ch = 1;
    if (h0 !== 0) {
      sh = Math.sin(h0);
      ch = Math.cos(h0);
    }
    for (let i = 0; i < 4; i++) {
      turns[i] = 2 * sh * ch;
      turns[4 + i] = 2 * sh * sh;
      const next = sh * cd + ch * sd;
      ch = ch * cd - sh * sd;
      sh = next;
    }
    return true;
  }

  /** The Bend Center's displacement along L and D, to pins: Σ_p w_p d_p with w_p = wL·wD·wO, summed over the D and O layers. */
  private pin(): void {
    const r = 1 / this.bent[0]!;
    const pinL = this.pinL, s0 = this.s0, ds = this.ds;
    const armPin = r * this.pinD - this.pinAcross;
    let pinS = 0, pinA = 0;
    for (let i = 0; i < 4; i++) {
      pinS += pinL[i]! * (armPin * turns[i]! - this.pinD * (s0 + i * ds));
      pinA += pinL[i]! * armPin * turns[4 + i]!;
    }
    pins[0] = pinS * this.pinO;
    pins[1] = pinA * this.pinO;
  }

  /**
   * Writes the bend's layer maps (lattice-guard.ts) to `out` at `offset`: each L layer turns as
   * one piece, its displacement affine in a (along D) and the same along O.
   */
  layerMaps(out: Float64Array, offset: number): void {
    for (let n = 0; n < LAYER_MAPS; n++) out[offset + n] = 0;
    if (!this.turn()) return;
    this.pin();
    const r = 1 / this.bent[0]!, pinS = pins[0]!, pinA = pins[1]!;
    const cL = this.componentL, cD = this.componentD, signD = this.signD;
    const a0 = this.across[0]!, span = this.across[3]! - a0;
    // D is the layer's first axis across (P) or its second (Q).
    const acrossD = (cL + 1) % 3 === cD ? 3 : 6;
    for (let i = 0, m = offset; i < 4; i++, m += 9) {
      const sin = turns[i]!, versine = turns[4 + i]!;
      out[m + cL] = r * sin - (this.s0 + i * this.ds) - pinS - a0 * sin;
      out[m + cD] = signD * (r * versine - pinA - a0 * versine);
      out[m + acrossD + cL] = -span * sin;
      out[m + acrossD + cD] = -signD * span * versine;
    }
  }

  /** Adds the bend: written into a scratch lattice, then summed (a bend after another writer). */
  addTo(lattice: Float64Array): void {
    if (!this.turn()) return;
    this.emit(scratch, ZERO_SEPARABLE, UNIT_SCALE);
    expandAxis(ZERO_SEPARABLE, scratch, this.componentO);
    for (let w = 0; w < LATTICE_FLOATS; w++) lattice[w] = lattice[w]! + scratch[w]!;
  }

  writeOver(lattice: Float64Array, separable: Float64Array, scale: Float64Array, keepUntouched: boolean): boolean {
    if (!this.turn()) return false;
    this.emit(lattice, separable, scale);
    if (!keepUntouched) expandAxis(separable, lattice, this.componentO);
    return true;
  }

  /**
   * Writes the L and D components of every control point, the separable offsets plus the bend
   * scaled by `scale` along L and D (the O components are the separable map's, see expandAxis):
   * on the circle of radius r = 1/κ, a point at (s, a) goes to s' = (r − a) sin θ,
   * a' = r − (r − a) cos θ, less the Bend Center's own displacement.
   */
  private emit(lattice: Float64Array, separable: Float64Array, scale: Float64Array): void {
    const r = 1 / this.bent[0]!;
    const s0 = this.s0, ds = this.ds;
    this.pin();
    const pinS = pins[0]!, pinA = pins[1]!;
    const cL = this.componentL, cD = this.componentD;
    const sL = 3 * this.strideL, sD = 3 * this.strideD, sO = 3 * this.strideO;
    const across = this.across;
    const kL = scale[cL]!, kD = this.signD * scale[cD]!;
    const offL = 4 * cL, offD = 4 * cD;
    // The four D layers written out by hand: with a, and the separable offset along D, in locals,
    // the loop is half as long as a loop over them (bench: emitting 100 lattices, 0.032 → 0.018 ms).
    const a0 = across[0]!, a1 = across[1]!, a2 = across[2]!, a3 = across[3]!;
    const d0 = separable[offD]!, d1 = separable[offD + 1]!, d2 = separable[offD + 2]!, d3 = separable[offD + 3]!;
    for (let i = 0; i < 4; i++) {
      const sin = turns[i]!, versine = turns[4 + i]!;
      // Along L: sep + kL ((r − a) sin θ − s − pinS); along D: sep + kD ((r − a)(1 − cos θ) − pinA).
      const sepL = separable[offL + i]!;
      const baseL = r * sin - (s0 + i * ds) - pinS;
      const baseA = r * versine - pinA;
      const l0 = sepL + kL * (baseL - a0 * sin), l1 = sepL + kL * (baseL - a1 * sin);
      const l2 = sepL + kL * (baseL - a2 * sin), l3 = sepL + kL * (baseL - a3 * sin);
      const e0 = d0 + kD * (baseA - a0 * versine), e1 = d1 + kD * (baseA - a1 * versine);
      const e2 = d2 + kD * (baseA - a2 * versine), e3 = d3 + kD * (baseA - a3 * versine);
      for (let o = 0; o < 4; o++) {
        let v = i * sL + o * sO;
        lattice[v + cL] = l0; lattice[v + cD] = e0; v += sD;
        lattice[v + cL] = l1; lattice[v + cD] = e1; v += sD;
        lattice[v + cL] = l2; lattice[v + cD] = e2; v += sD;
        lattice[v + cL] = l3; lattice[v + cD] = e3;
      }
    }
  }
}
