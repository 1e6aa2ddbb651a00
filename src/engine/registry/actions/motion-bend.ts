// paper §4.2.3 and §5.2 follow through: "some parts of an object lag behind other parts near the
// source of motion due to inertia". A Bend Deformation whose direction is opposite to the object's
// current velocity (in object space, across its length axis), so the far end trails the motion.
// The same curved bend as bend.ts (a circle pinned at the Bend Center), with a direction that
// changes every frame, and so limits (bend-limit.ts) measured across that direction each frame.
// Each layer across the length axis turns as one piece, so the bend is four layer maps
// (lattice-guard.ts), the Bend Center's pin sums over four layers.
import { Vector3 } from 'three';
import { bernstein, boxSize, LATTICE_POINTS, restCoordinate, type LatticeBox } from '../../ffd';
import type { LatticeWriter } from '../../lattice-accumulator';
import { LAYER_MAPS, writeLayerMaps } from '../../lattice-guard';
import { FOLD_MARGIN, MAX_LAYER_TURN, VOLUME_SHIFT } from './bend-limit';

/** addTo's layer maps. */
const scratchMaps = new Float64Array(LAYER_MAPS);
/** Per-frame scratch: sin θ (0–3) and 1 − cos θ (4–7) of the four layers. */
const turns = new Float64Array(8);

export class MotionBendWriter implements LatticeWriter {
  /** This frame's amount, [0]: a typed array, whose stores never box a double (a field's may). */
  readonly amount = new Float64Array(1);
  /** The composition guard's share of the bend, [0]: 1 but while it turns the bend back (LatticeWriter.share). */
  readonly share = Float64Array.of(1);
  /** Unit direction to bend towards this frame (across `length`); set by `aimAgainst`. */
  readonly direction = new Vector3();
  /** [0]: the size of the motion across `length` that `aimAgainst` was given (0 when none). */
  readonly across = new Float64Array(1);
  /** The box axis of `length`: each layer across it turns as one piece (LatticeWriter.layerAxis). */
  readonly layerAxis: number;
  /**
   * Per layer along the length (lattice order): its length coordinate s, the Bend Center's weight
   * on it, and Σ w·(point − centre) over it (the pin, summed by layer); its corner relative to the
   * centre (xyz); in all 8 per layer.
   */
  private readonly layers = new Float64Array(32);
  /** The box's size along the two axes across the length (lattice-guard.ts's p and q). */
  private readonly extentP: number;
  private readonly extentQ: number;
  /** The box relative to the centre: its near and far corner (xyz each), and its layers' spacing along the length. */
  private readonly near = new Float64Array(3);
  private readonly far = new Float64Array(3);
  private readonly spacing: number;

  constructor(
    readonly length: Vector3,
    /** Curvature at amount 1. */
    readonly curvature: number,
    center: Vector3,
    box: LatticeBox,
    pinWeights: Float64Array,
  ) {
    const a = (this.layerAxis = [length.x, length.y, length.z].findIndex((v) => Math.abs(v) === 1));
    if (a < 0) throw new Error('MotionBendWriter: the length must be a box axis');
    const stride = a === 0 ? 1 : a === 1 ? 4 : 16;
    const v = new Vector3();
    for (let p = 0; p < LATTICE_POINTS; p++) {
      const i = Math.floor(p / stride) % 4, o = 8 * i;
      v.set(restCoordinate(box, p, 0), restCoordinate(box, p, 1), restCoordinate(box, p, 2)).sub(center);
      if (p === i * stride) {
        this.layers[o] = v.dot(length);
        v.toArray(this.layers, o + 5);
      }
      this.layers[o + 1] = this.layers[o + 1]! + pinWeights[p]!;
      this.layers[o + 2] = this.layers[o + 2]! + pinWeights[p]! * v.x;
      this.layers[o + 3] = this.layers[o + 3]! + pinWeights[p]! * v.y;
      this.layers[o + 4] = this.layers[o + 4]! + pinWeights[p]! * v.z;
    }
    this.extentP = boxSize(box, (a + 1) % 3);
    this.extentQ = boxSize(box, (a + 2) % 3);
    for (let b = 0; b < 3; b++) {
      this.near[b] = box.min[b]! - center.getComponent(b);
      this.far[b] = box.max[b]! - center.getComponent(b);
    }
    this.spacing = Math.max(boxSize(box, a) / 3, 1e-9);
  }

  /**
   * Bends away from `motion` (any length; only its part across the length axis counts). False when
   * there is none. Takes a vector, not numbers: a number passed to a call may be boxed.
   */
  aimAgainst(motion: Vector3): boolean {
    const L = this.length;
    const x = -motion.x, y = -motion.y, z = -motion.z;
    const along = x * L.x + y * L.y + z * L.z;
    // Field by field: three's set, length and divideScalar pass doubles, which V8 may box.
    const dx = x - along * L.x, dy = y - along * L.y, dz = z - along * L.z;
    const size = Math.sqrt(dx * dx + dy * dy + dz * dz);
    this.across[0] = size;
    // Rounding's drift of a motion along the length (an object the motion path turns to the path,
    // going along it) is no motion across it: nothing to bend.
    if (size < 1e-9 || size * size < 1e-12 * (x * x + y * y + z * z)) return false;
    const D = this.direction;
    D.x = dx / size;
    D.y = dy / size;
    D.z = dz / size;
    return true;
  }

  /**
   * Writes the bend's layer maps at this frame's amount: on the circle of radius r = 1/κ, a point
   * at (s, a) (along L, along D) goes to s' = (r − a) sin θ, a' = r − (r − a) cos θ, θ = κs, less
   * the Bend Center's own displacement; a, and so the displacement, is affine across each layer.
   */
  layerMaps(out: Float64Array, offset: number): void {
    let k = this.curvature * this.amount[0]!;
    const D = this.direction, L = this.length;
    // The box's reach along D on either side of the centre, and its middle: bend-limit.ts's
    // curvatureLimit written out (numbers passed to a call may be boxed).
    const near = this.near, far = this.far;
    const n0 = D.x * near[0]!, f0 = D.x * far[0]!, n1 = D.y * near[1]!, f1 = D.y * far[1]!, n2 = D.z * near[2]!, f2 = D.z * far[2]!;
    const towards = (n0 > f0 ? n0 : f0) + (n1 > f1 ? n1 : f1) + (n2 > f2 ? n2 : f2);
    const away = -((n0 < f0 ? n0 : f0) + (n1 < f1 ? n1 : f1) + (n2 < f2 ? n2 : f2));
    const mean = 0.5 * (n0 + f0 + n1 + f1 + n2 + f2);
    let limit = MAX_LAYER_TURN / this.spacing;
    const shift = mean === 0 ? limit : VOLUME_SHIFT / Math.abs(mean);
    if (shift < limit) limit = shift;
    let limitTowards = limit, limitAway = limit;
    if (towards > 0 && 1 / (FOLD_MARGIN * towards) < limit) limitTowards = 1 / (FOLD_MARGIN * towards);
    if (away > 0 && 1 / (FOLD_MARGIN * away) < limit) limitAway = 1 / (FOLD_MARGIN * away);
    if (k > limitTowards) k = limitTowards;
    else if (k < -limitAway) k = -limitAway;
    k *= this.share[0]!;
    if (Math.abs(k) < 1e-12) {
      for (let n = 0; n < LAYER_MAPS; n++) out[offset + n] = 0;
      return;
    }
    const radius = 1 / k;
    const layers = this.layers;
    // The pin: Σ w (r − a) sin θ − s and Σ w (r − a)(1 − cos θ), summed by layer (a = D · w's point).
    let pinS = 0, pinA = 0;
    for (let i = 0, o = 0; i < 4; i++, o += 8) {
      const theta = k * layers[o]!;
      const sin = Math.sin(theta), half = Math.sin(theta / 2), versine = 2 * half * half;
      turns[i] = sin;
      turns[4 + i] = versine;
      const weight = layers[o + 1]!, reach = D.x * layers[o + 2]! + D.y * layers[o + 3]! + D.z * layers[o + 4]!;
      pinS += weight * (radius * sin - layers[o]!) - sin * reach;
      pinA += versine * (weight * radius - reach);
    }
    const p = (this.layerAxis + 1) % 3, q = (this.layerAxis + 2) % 3;
    const acrossP = -this.extentP * (p === 0 ? D.x : p === 1 ? D.y : D.z);
    const acrossQ = -this.extentQ * (q === 0 ? D.x : q === 1 ? D.y : D.z);
    for (let i = 0, o = 0, m = offset; i < 4; i++, o += 8, m += 9) {
      const s = layers[o]!, sin = turns[i]!, versine = turns[4 + i]!;
      const arm = radius - (D.x * layers[o + 5]! + D.y * layers[o + 6]! + D.z * layers[o + 7]!);
      const ds = arm * sin - s - pinS, da = arm * versine - pinA;
      out[m] = ds * L.x + da * D.x;
      out[m + 1] = ds * L.y + da * D.y;
      out[m + 2] = ds * L.z + da * D.z;
      // Across the layer a changes by the box's size times D's component: the turn's arm with it.
      const ux = sin * L.x + versine * D.x, uy = sin * L.y + versine * D.y, uz = sin * L.z + versine * D.z;
      out[m + 3] = acrossP * ux;
      out[m + 4] = acrossP * uy;
      out[m + 5] = acrossP * uz;
      out[m + 6] = acrossQ * ux;
      out[m + 7] = acrossQ * uy;
      out[m + 8] = acrossQ * uz;
    }
  }

  addTo(lattice: Float64Array): void {
    this.layerMaps(scratchMaps, 0);
    writeLayerMaps(scratchMaps, 0, this.layerAxis, lattice, 1);
  }
}

/** The 64 lattice weights of a point (clamped into the box), so Σ wₚ dₚ is its displacement. */
export function latticeWeights(box: LatticeBox, point: Vector3): Float64Array {
  const per = [0, 1, 2].map((a) => {
    const b = new Float64Array(4);
    const s = (point.getComponent(a) - box.min[a]!) / boxSize(box, a);
    bernstein(Math.min(1, Math.max(0, s)), b, new Float64Array(4));
    return b;
  });
  const weights = new Float64Array(LATTICE_POINTS);
  for (let p = 0; p < LATTICE_POINTS; p++) weights[p] = per[0]![p % 4]! * per[1]![Math.floor(p / 4) % 4]! * per[2]![Math.floor(p / 16)]!;
  return weights;
}

/** The box axis reaching farthest from `center` (Y first on ties: the paper's centres are top and bottom). */
export function longestAxisFrom(box: LatticeBox, center: Vector3): { axis: Vector3; reach: number } {
  let best = { axis: new Vector3(0, 1, 0), reach: -1 };
  for (const [a, axis] of [[1, new Vector3(0, 1, 0)], [0, new Vector3(1, 0, 0)], [2, new Vector3(0, 0, 1)]] as const) {
    const reach = Math.max(Math.abs(box.max[a]! - center.getComponent(a)), Math.abs(box.min[a]! - center.getComponent(a)));
    if (reach > best.reach + 1e-9) best = { axis, reach };
  }
  return best;
}
