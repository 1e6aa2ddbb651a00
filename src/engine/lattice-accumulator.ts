// Sums the lattice displacements of all deforming clips on one object (paper §5: deformations
// are "composited together by combining each vertex's translation vectors"). Every lattice action
// is linear in its progress and is prepared once per document in a factored form, so a frame does
// a few multiply-adds per clip and writes the 64 control points once per object:
// - separable ramps (Scale): the x offset depends only on the x index, etc.: 3 × 4 numbers;
// - directional ramps (Bend): one direction times a per-point amount: 64 numbers.
import { LATTICE_POINTS } from './ffd';

export interface SeparableRamp {
  /** Offsets at progress 0, indexed [4 · axis + index along that axis]. */
  base: Float32Array;
  /** Change of the offsets from progress 0 to 1. */
  delta: Float32Array;
}

export interface DirectionalRamp {
  x: number;
  y: number;
  z: number;
  /** Displacement along the direction at progress 1, per control point. */
  amounts: Float32Array;
}

const coefficients = new Float64Array(12);

/** Collects one object's lattice ramps during an evaluation, then writes their sum once. */
export class LatticeAccumulator {
  private readonly separable: (SeparableRamp | null)[];
  private readonly separableProgress: Float64Array;
  private readonly directional: (DirectionalRamp | null)[];
  private readonly directionalProgress: Float64Array;
  private separableCount = 0;
  private directionalCount = 0;
  /** Whether the lattice written last time was non-zero, so a rest lattice is cleared only once. */
  private deformed = true;

  constructor(separableCapacity: number, directionalCapacity: number) {
    this.separable = new Array<SeparableRamp | null>(separableCapacity).fill(null);
    this.separableProgress = new Float64Array(separableCapacity);
    this.directional = new Array<DirectionalRamp | null>(directionalCapacity).fill(null);
    this.directionalProgress = new Float64Array(directionalCapacity);
  }

  addSeparable(ramp: SeparableRamp, progress: number): void {
    this.separable[this.separableCount] = ramp;
    this.separableProgress[this.separableCount++] = progress;
  }

  addDirectional(ramp: DirectionalRamp, progress: number): void {
    this.directional[this.directionalCount] = ramp;
    this.directionalProgress[this.directionalCount++] = progress;
  }

  /** Writes the summed offsets of the 64 control points (xyz each) into `lattice`, and starts over. */
  write(lattice: Float32Array): void {
    if (this.separableCount === 0 && this.directionalCount === 0) {
      if (this.deformed) lattice.fill(0);
      this.deformed = false;
      return;
    }
    this.deformed = true;
    const c = coefficients;
    if (this.separableCount === 0) c.fill(0);
    for (let r = 0; r < this.separableCount; r++) {
      const { base, delta } = this.separable[r]!;
      const progress = this.separableProgress[r]!;
      if (r === 0) for (let i = 0; i < 12; i++) c[i] = base[i]! + progress * delta[i]!;
      else for (let i = 0; i < 12; i++) c[i] = c[i]! + base[i]! + progress * delta[i]!;
    }
    // The first directional ramp is folded into the one pass that expands the separable part,
    // the commonest case (one bend), so each control point is written once.
    const first = this.directionalCount > 0 ? this.directional[0]! : null;
    const firstAmounts = first ? first.amounts : null;
    const fp = first ? this.directionalProgress[0]! : 0;
    const fx = first ? first.x * fp : 0, fy = first ? first.y * fp : 0, fz = first ? first.z * fp : 0;
    let w = 0;
    for (let k = 0, p = 0; k < 4; k++) {
      const z = c[8 + k]!;
      for (let j = 0; j < 4; j++) {
        const y = c[4 + j]!;
        for (let i = 0; i < 4; i++, p++) {
          const amount = firstAmounts ? firstAmounts[p]! : 0;
          lattice[w++] = c[i]! + fx * amount;
          lattice[w++] = y + fy * amount;
          lattice[w++] = z + fz * amount;
        }
      }
    }
    for (let d = 1; d < this.directionalCount; d++) {
      const { x, y, z, amounts } = this.directional[d]!;
      const progress = this.directionalProgress[d]!;
      for (let p = 0, q = 0; p < LATTICE_POINTS; p++, q += 3) {
        const amount = amounts[p]! * progress;
        lattice[q] = lattice[q]! + x * amount;
        lattice[q + 1] = lattice[q + 1]! + y * amount;
        lattice[q + 2] = lattice[q + 2]! + z * amount;
      }
    }
    this.separableCount = 0;
    this.directionalCount = 0;
  }
}
