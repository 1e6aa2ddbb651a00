// Collects one object's lattice deformations during an evaluation, then writes the 64 control
// point offsets once. Deformations from different Actions add up (paper §5: "composited together
// by combining each vertex's translation vectors"). Two paths:
// - the factored fast path: scalings about a centre. Their composition is an affine map per axis
//   (x ↦ a·x + b), so the x offset of a point depends only on its x index: 3 × 4 numbers, however
//   many Scale clips there are, and Scale clips multiply rather than add;
// - general writers (Bend, and the principle deformers), each adding its own 64 displacements.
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
   */
  writeOver?(lattice: Float64Array, separable: Float64Array): boolean;
}

const coefficients = new Float64Array(12);

export class LatticeAccumulator {
  /** Rest coordinates of the lattice planes, [4 · axis + index]. */
  private readonly rest = new Float64Array(12);
  /** The composed per-axis affine map of the scalings: x ↦ scale[a] · x + shift[a]. */
  private readonly scale = new Float64Array([1, 1, 1]);
  private readonly shift = new Float64Array(3);
  private scaled = false;
  private readonly writers: (LatticeWriter | null)[];
  private writerCount = 0;
  /** Whether the lattice written last time was non-zero, so a rest lattice is cleared only once. */
  private deformed = true;

  constructor(box: LatticeBox, writerCapacity: number) {
    for (let a = 0; a < 3; a++) for (let q = 0; q < 4; q++) this.rest[4 * a + q] = restCoordinate(box, q * (a === 0 ? 1 : a === 1 ? 4 : 16), a);
    this.writers = new Array<LatticeWriter | null>(writerCapacity).fill(null);
  }

  /** Composes a scaling by `factors` (xyz) about `center` after those added before it. */
  scaleAbout(center: Float64Array, factors: Float64Array): void {
    const { scale, shift } = this;
    for (let a = 0; a < 3; a++) {
      // p ↦ c + s (a p + b − c)
      const s = factors[a]!, c = center[a]!;
      scale[a] = s * scale[a]!;
      shift[a] = s * (shift[a]! - c) + c;
    }
    this.scaled = true;
  }

  addWriter(writer: LatticeWriter): void {
    if (this.writerCount === this.writers.length) throw new Error('LatticeAccumulator: more writers than the compiled capacity');
    this.writers[this.writerCount++] = writer;
  }

  /** Writes the offsets of the 64 control points (xyz each) into `lattice`, and starts over. */
  write(lattice: Float64Array): void {
    if (!this.scaled && this.writerCount === 0) {
      if (this.deformed) lattice.fill(0);
      this.deformed = false;
      return;
    }
    this.deformed = true;
    const c = coefficients;
    const { scale, shift, rest } = this;
    for (let a = 0, r = 0; a < 3; a++, r += 4) {
      const s = scale[a]! - 1, b = shift[a]!;
      c[r] = s * rest[r]! + b;
      c[r + 1] = s * rest[r + 1]! + b;
      c[r + 2] = s * rest[r + 2]! + b;
      c[r + 3] = s * rest[r + 3]! + b;
      // Reset by hand: TypedArray.fill is a runtime call, dear at this rate.
      scale[a] = 1;
      shift[a] = 0;
    }
    this.scaled = false;
    let first = 0;
    // The commonest case, one bend (with or without scaling), writes each control point once.
    if (this.writerCount > 0 && this.writers[0]!.writeOver?.(lattice, c)) first = 1;
    else expand(c, lattice);
    for (let n = first; n < this.writerCount; n++) this.writers[n]!.addTo(lattice);
    this.writerCount = 0;
  }
}

/** Writes the separable offsets, [4 · axis + index], to all 64 control points. */
function expand(c: Float64Array, lattice: Float64Array): void {
  // The x offsets in locals, the i loop written out (as in axis-bend.ts's emit).
  const x0 = c[0]!, x1 = c[1]!, x2 = c[2]!, x3 = c[3]!;
  let w = 0;
  for (let k = 0; k < 4; k++) {
    const z = c[8 + k]!;
    for (let j = 0; j < 4; j++, w += 12) {
      const y = c[4 + j]!;
      lattice[w] = x0; lattice[w + 1] = y; lattice[w + 2] = z;
      lattice[w + 3] = x1; lattice[w + 4] = y; lattice[w + 5] = z;
      lattice[w + 6] = x2; lattice[w + 7] = y; lattice[w + 8] = z;
      lattice[w + 9] = x3; lattice[w + 10] = y; lattice[w + 11] = z;
    }
  }
}
