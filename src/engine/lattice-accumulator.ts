// Collects one object's lattice deformations during an evaluation, then writes the 64 control
// point offsets once. Deformations from different Actions add up (paper §5: "composited together
// by combining each vertex's translation vectors"). Two paths:
// - the factored fast path: scalings about a centre. Their composition is an affine map per axis
//   (x ↦ a·x + b), so the x offset of a point depends only on its x index: 3 × 4 numbers, however
//   many Scale clips there are, and Scale clips multiply rather than add;
// - general writers (Bend, and the principle deformers), each adding its own 64 displacements.
// Each axis of the lattice is written only when it changed: an axis that holds the separable
// offsets alone (no writer moved it), the same as the last frame's, is left as it is. A scale
// along Y alone writes a third of the lattice; an object at rest, nothing.
import { restCoordinate, type LatticeBox } from './ffd';

/**
 * A deformation prepared for one object, added to its lattice each frame. It carries its own
 * per-frame amount (set before it is added): a number passed to a call is boxed.
 */
export interface LatticeWriter {
  addTo(lattice: Float64Array): void;
  /**
   * Optionally, the fused pass: writes the separable offsets given as 12 coefficients
   * ([4 · axis + index]) with its own displacement added, each point once. Returns false when it
   * cannot, and the accumulator expands and adds instead.
   * With `untouchedAxis`, the writer leaves that axis as the separable map's; `keepUntouched` then
   * says the lattice already holds those offsets, so it need not write them.
   */
  writeOver?(lattice: Float64Array, separable: Float64Array, keepUntouched: boolean): boolean;
  /** The axis (0–2) whose offsets writeOver takes from the separable map alone, or -1. */
  readonly untouchedAxis?: number;
}

const coefficients = new Float64Array(12);

// The accumulator's numbers, in one array (one allocation, read in one stretch):
/** Rest coordinates of the lattice planes, [4 · axis + index]. */
const REST = 0;
/** The separable offsets the lattice holds (see separableAxes), [4 · axis + index]. */
const WRITTEN = 12;
/** The composed per-axis affine map of the scalings: x ↦ scale[a] · x + shift[a]. */
const SCALE = 24;
const SHIFT = 27;

export class LatticeAccumulator {
  private readonly state = new Float64Array(30);
  private readonly writers: (LatticeWriter | null)[];
  private writerCount = 0;
  /**
   * What the lattice holds, per axis: bit a set when axis a holds the separable offsets alone,
   * the ones at WRITTEN + 4a (the last written), so the same offsets need not be written again.
   */
  private separableAxes = 0;

  constructor(box: LatticeBox, writerCapacity: number) {
    for (let a = 0; a < 3; a++) for (let q = 0; q < 4; q++) this.state[REST + 4 * a + q] = restCoordinate(box, q * (a === 0 ? 1 : a === 1 ? 4 : 16), a);
    this.state.fill(1, SCALE, SCALE + 3);
    this.writers = new Array<LatticeWriter | null>(writerCapacity).fill(null);
  }

  /** Composes a scaling by `factors` (xyz) about `center` after those added before it. */
  scaleAbout(center: Float64Array, factors: Float64Array): void {
    // p ↦ c + s (a p + b − c), per axis (written out, as in scale.ts)
    const state = this.state;
    const sx = factors[0]!, sy = factors[1]!, sz = factors[2]!;
    const cx = center[0]!, cy = center[1]!, cz = center[2]!;
    state[SCALE] = sx * state[SCALE]!;
    state[SCALE + 1] = sy * state[SCALE + 1]!;
    state[SCALE + 2] = sz * state[SCALE + 2]!;
    state[SHIFT] = sx * (state[SHIFT]! - cx) + cx;
    state[SHIFT + 1] = sy * (state[SHIFT + 1]! - cy) + cy;
    state[SHIFT + 2] = sz * (state[SHIFT + 2]! - cz) + cz;
  }

  addWriter(writer: LatticeWriter): void {
    if (this.writerCount === this.writers.length) throw new Error('LatticeAccumulator: more writers than the compiled capacity');
    this.writers[this.writerCount++] = writer;
  }

  /**
   * Writes the offsets of the 64 control points (xyz each) into `lattice`, and starts over. The
   * lattice must be the same one each time, left as this wrote it: what did not change is not
   * written again.
   */
  write(lattice: Float64Array): void {
    const c = coefficients;
    const state = this.state;
    for (let a = 0, r = 0; a < 3; a++, r += 4) {
      const s = state[SCALE + a]! - 1, b = state[SHIFT + a]!;
      c[r] = s * state[REST + r]! + b;
      c[r + 1] = s * state[REST + r + 1]! + b;
      c[r + 2] = s * state[REST + r + 2]! + b;
      c[r + 3] = s * state[REST + r + 3]! + b;
      // Reset by hand: TypedArray.fill is a runtime call, dear at this rate.
      state[SCALE + a] = 1;
      state[SHIFT + a] = 0;
    }
    let first = 0;
    // The commonest case, one bend (with or without scaling), writes each control point once.
    const lead = this.writerCount > 0 ? this.writers[0]! : null;
    if (lead?.writeOver) {
      const untouched = lead.untouchedAxis ?? -1;
      if (lead.writeOver(lattice, c, untouched >= 0 && this.holds(untouched, c))) {
        first = 1;
        this.separableAxes = untouched >= 0 ? this.remember(untouched, c) : 0;
      }
    }
    if (first === 0) {
      let axes = 0;
      for (let a = 0; a < 3; a++) {
        if (!this.holds(a, c)) expandAxis(c, lattice, a);
        axes |= this.remember(a, c);
      }
      this.separableAxes = axes;
    }
    if (first < this.writerCount) this.separableAxes = 0;
    for (let n = first; n < this.writerCount; n++) this.writers[n]!.addTo(lattice);
    this.writerCount = 0;
  }

  /** Whether axis a of the lattice already holds the separable offsets c[4a …]. */
  private holds(a: number, c: Float64Array): boolean {
    const w = this.state, r = 4 * a, k = WRITTEN + r;
    return (this.separableAxes & (1 << a)) !== 0 && w[k] === c[r] && w[k + 1] === c[r + 1] && w[k + 2] === c[r + 2] && w[k + 3] === c[r + 3];
  }

  /** Notes that axis a now holds c[4a …]; returns its bit. */
  private remember(a: number, c: Float64Array): number {
    const w = this.state, r = 4 * a, k = WRITTEN + r;
    w[k] = c[r]!;
    w[k + 1] = c[r + 1]!;
    w[k + 2] = c[r + 2]!;
    w[k + 3] = c[r + 3]!;
    return 1 << a;
  }
}

/**
 * Writes axis a's separable offsets (c[4a + the point's index along a]) to that component of all
 * 64 control points; the other two components are left alone.
 */
export function expandAxis(c: Float64Array, lattice: Float64Array, a: number): void {
  const r = 4 * a;
  // The four points of a row (i = 0 … 3) written out by hand, as in axis-bend.ts's emit.
  const x0 = c[0]!, x1 = c[1]!, x2 = c[2]!, x3 = c[3]!;
  for (let k = 0, w = a; k < 4; k++) {
    for (let j = 0; j < 4; j++, w += 12) {
      if (a === 0) {
        lattice[w] = x0; lattice[w + 3] = x1; lattice[w + 6] = x2; lattice[w + 9] = x3;
      } else {
        const v = c[r + (a === 1 ? j : k)]!;
        lattice[w] = v; lattice[w + 3] = v; lattice[w + 6] = v; lattice[w + 9] = v;
      }
    }
  }
}
