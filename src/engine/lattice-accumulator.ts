// Collects one object's lattice deformations during an evaluation, then writes the 64 control
// point offsets once. Deformations from different Actions add up (paper §5: "composited together
// by combining each vertex's translation vectors"). Two kinds:
// - the factored fast path: scalings about a centre. Their composition is an affine map per axis
//   (x ↦ a·x + b), so the x offset of a point depends only on its x index: 3 × 4 numbers, however
//   many Scale clips there are, and Scale clips multiply rather than add;
// - general writers (Bend, and the principle deformers), each adding its own 64 displacements, or
//   handing over the four maps that move its layers (below).
// paper §5.1.3 Scale: "each FFD vertex is translated by the position vector of Scale Center,
// multiplied by a scaling matrix, and then translated back", the vertex as the other deformers
// left it: the scalings apply last, to the writers' displacements too (p + d ↦ S (p + d) + b), so
// the Jacobian is S (I + ∇d): a scaling never folds a bend, nor changes its volume ratio.
// Each writer keeps itself invertible (registry/actions/bend-limit.ts); several writers' sum is
// checked by the composition guard (lattice-guard.ts), which turns them back where they fight. A
// writer that moves each layer across a box axis as one piece says so (layerAxis) and hands over
// its four layer maps instead of 64 points (layerMaps, or read off its displacement): the guard's
// check is then a few hundred products, and the sum of the maps is expanded once.
// Each axis of the lattice is written only when it changed: an axis that holds the separable
// offsets alone (no writer moved it), the same as the last frame's, is left as it is. A scale
// along Y alone writes a third of the lattice; an object at rest, nothing.
import { LATTICE_FLOATS, restCoordinate, type LatticeBox } from './ffd';
import { CONSTRAINTS, LAYER_MAPS, LatticeGuard, readLayerMaps, writeLayerMaps } from './lattice-guard';

/**
 * A deformation prepared for one object, added to its lattice each frame. It carries its own
 * per-frame amount (set before it is added): a number passed to a call is boxed.
 */
export interface LatticeWriter {
  /**
   * The composition guard's share of the deformation, [0]: 1, but while the guard turns the
   * writers back, the share of the deformation they make (after their own limits) to make.
   */
  readonly share: Float64Array;
  /**
   * The box axis (0–2) across whose four layers of control points the displacement is affine
   * (each layer turned, shifted and scaled as one piece), or -1. The composition guard relies on it.
   */
  readonly layerAxis: number;
  /** Optionally, with layerAxis: writes its layer maps (lattice-guard.ts, LAYER_MAPS floats) at its amount to `out` at `offset`. */
  layerMaps?(out: Float64Array, offset: number): void;
  /** Adds its displacement of each control point (xyz) to `lattice`, at its amount. */
  addTo(lattice: Float64Array): void;
  /**
   * Optionally, the fused pass: writes the separable offsets given as 12 coefficients
   * ([4 · axis + index]) with its own displacement, times `scale` (xyz), added, each point once.
   * Returns false when it cannot, and the accumulator expands and adds instead.
   * With `untouchedAxis`, the writer leaves that axis as the separable map's; `keepUntouched` then
   * says the lattice already holds those offsets, so it need not write them.
   */
  writeOver?(lattice: Float64Array, separable: Float64Array, scale: Float64Array, keepUntouched: boolean): boolean;
  /** The axis (0–2) whose offsets writeOver takes from the separable map alone, or -1. */
  readonly untouchedAxis?: number;
}

const coefficients = new Float64Array(12);
/** This frame's composed scale factors (xyz), and the general writers' displacements summed. */
const factors = new Float64Array(3);
const general = new Float64Array(LATTICE_FLOATS);
/** One writer's displacement, for the guard. */
const part = new Float64Array(LATTICE_FLOATS);
/** The layered writers' maps summed per axis (LAYER_MAPS each), for the guard, and one writer's. */
const familyMaps = new Float64Array(3 * LAYER_MAPS);
const scratchMaps = new Float64Array(LAYER_MAPS);
/** The share of the writers' deformations the composition guard lets through, [0]. */
const share = new Float64Array(1);
/** The turn back's bracket on the share ([low, high]) and the guard's constraints at its ends and at the share measured. */
const bracket = new Float64Array(2);
const lowConstraints = new Float64Array(CONSTRAINTS);
const highConstraints = new Float64Array(CONSTRAINTS);
const constraints = new Float64Array(CONSTRAINTS);
/**
 * The turn back's regula falsi steps, each one measuring the writers at a share: one leaves the
 * principles stress scene's sums within 0.005 of the guard's bounds (its constraints are nearly
 * straight in the share, the writers' own limits applied first).
 */
const TURN_BACK_STEPS = 1;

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
  private readonly guard: LatticeGuard;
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
    this.guard = new LatticeGuard(box);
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
      factors[a] = state[SCALE + a]!;
      const s = state[SCALE + a]! - 1, b = state[SHIFT + a]!;
      c[r] = s * state[REST + r]! + b;
      c[r + 1] = s * state[REST + r + 1]! + b;
      c[r + 2] = s * state[REST + r + 2]! + b;
      c[r + 3] = s * state[REST + r + 3]! + b;
      // Reset by hand: TypedArray.fill is a runtime call, dear at this rate.
      state[SCALE + a] = 1;
      state[SHIFT + a] = 0;
    }
    const count = this.writerCount;
    this.writerCount = 0;
    // Several writers: their displacements summed, checked by the guard, then scaled, in one pass.
    if (count > 1) {
      this.sumGuarded(count);
      this.writeScaled(lattice, c);
      return;
    }
    let first = 0;
    // The commonest case, one bend (with or without scaling), writes each control point once.
    const lead = count > 0 ? this.writers[0]! : null;
    if (lead?.writeOver) {
      const untouched = lead.untouchedAxis ?? -1;
      if (lead.writeOver(lattice, c, factors, untouched >= 0 && this.holds(untouched, c))) {
        first = 1;
        this.separableAxes = untouched >= 0 ? this.remember(untouched, c) : 0;
      }
    }
    // One writer without the fused pass: its displacement (from its layer maps where it has
    // them), then the separable offsets and the scalings with it, in one pass.
    const layered = lead !== null && !lead.writeOver && lead.layerMaps !== undefined;
    if (first === 0 && lead && (layered || factors[0] !== 1 || factors[1] !== 1 || factors[2] !== 1)) {
      if (layered && lead.layerMaps) {
        lead.layerMaps(scratchMaps, 0);
        writeLayerMaps(scratchMaps, 0, lead.layerAxis, general, 0);
      } else {
        for (let w = 0; w < LATTICE_FLOATS; w++) general[w] = 0;
        lead.addTo(general);
      }
      this.writeScaled(lattice, c);
      return;
    }
    if (first === 0) {
      let axes = 0;
      for (let a = 0; a < 3; a++) {
        if (!this.holds(a, c)) expandAxis(c, lattice, a);
        axes |= this.remember(a, c);
      }
      this.separableAxes = axes;
    }
    if (first < count) this.separableAxes = 0;
    for (let n = first; n < count; n++) this.writers[n]!.addTo(lattice);
  }

  /**
   * Sums the first `count` writers' displacements into `general`, checked by the composition
   * guard: turned back together where they fight, each to the same share of its deformation.
   */
  private sumGuarded(count: number): void {
    const writers = this.writers, guard = this.guard;
    const families = this.gather(count);
    guard.reset();
    this.measureSum(count, families);
    if (!guard.sound()) {
      // Not sound by the guard's own bounds: widened to what each writer alone makes, then, if
      // the sum is still outside them, turned back. (Measuring each writer alone overwrites the
      // sum's measure, which is kept rather than made again.)
      guard.save();
      for (let n = 0; n < count; n++) {
        const writer = writers[n]!, axis = writer.layerAxis;
        if (axis >= 0) {
          this.mapsOf(writer, scratchMaps, 0);
          guard.measureLayered(scratchMaps, 0, axis);
        } else {
          for (let w = 0; w < LATTICE_FLOATS; w++) part[w] = 0;
          writer.addTo(part);
          guard.measureSampled(part);
        }
        guard.widen();
      }
      guard.restore();
      if (!guard.sound()) {
        this.turnBack(count);
        return;
      }
    }
    this.compose(count, families);
  }

  /**
   * Each layered writer's maps, summed per axis into familyMaps. Returns the families: bit a for
   * writers layered along axis a, bit 3 for one without layers.
   */
  private gather(count: number): number {
    const writers = this.writers;
    let families = 0;
    for (let n = 0; n < count; n++) {
      const writer = writers[n]!, axis = writer.layerAxis;
      if (axis < 0) {
        families |= 8;
        continue;
      }
      const to = axis * LAYER_MAPS;
      if ((families & (1 << axis)) === 0) {
        this.mapsOf(writer, familyMaps, to);
        families |= 1 << axis;
        continue;
      }
      this.mapsOf(writer, scratchMaps, 0);
      for (let f = 0; f < LAYER_MAPS; f++) familyMaps[to + f] = familyMaps[to + f]! + scratchMaps[f]!;
    }
    return families;
  }

  /** A layered writer's maps, to `out` at `offset`: its own, or read off its displacement. */
  private mapsOf(writer: LatticeWriter, out: Float64Array, offset: number): void {
    if (writer.layerMaps) {
      writer.layerMaps(out, offset);
      return;
    }
    for (let w = 0; w < LATTICE_FLOATS; w++) part[w] = 0;
    writer.addTo(part);
    readLayerMaps(part, writer.layerAxis, out, offset, 0);
  }

  /** The gathered writers' sum into `general`: the families' maps expanded, and the writers without layers added. */
  private compose(count: number, families: number): void {
    let written = false;
    for (let a = 0; a < 3; a++) {
      if ((families & (1 << a)) === 0) continue;
      writeLayerMaps(familyMaps, a * LAYER_MAPS, a, general, written ? 1 : 0);
      written = true;
    }
    if (!written) for (let w = 0; w < LATTICE_FLOATS; w++) general[w] = 0;
    if ((families & 8) === 0) return;
    for (let n = 0; n < count; n++) if (this.writers[n]!.layerAxis < 0) this.writers[n]!.addTo(general);
  }

  /** Measures the gathered sum: from the families' maps where there are one or two, else sampled. */
  private measureSum(count: number, families: number): void {
    const guard = this.guard;
    if (families === 1 || families === 2 || families === 4) {
      const axis = families >> 1;
      guard.measureLayered(familyMaps, axis * LAYER_MAPS, axis);
    } else if (families === 3 || families === 5 || families === 6) {
      const a = families === 6 ? 1 : 0, b = families === 3 ? 1 : 2;
      guard.measurePair(familyMaps, a * LAYER_MAPS, a, b * LAYER_MAPS, b);
    } else {
      this.compose(count, families);
      guard.measureSampled(general);
    }
  }

  /**
   * The composition guard's turn back: the share of every writer's deformation (after its own
   * limits: a bend held at its limit turns back from there) at which their sum is just sound,
   * composed into `general`. Each of the guard's constraints (a point's determinant, the volume)
   * runs from the rest lattice's at share 0 to the whole sum's at 1, some below 0 there; the
   * share is the least of the broken ones' secant roots through the bracket's ends, the bracket
   * narrowed by TURN_BACK_STEPS measures at that share (regula falsi, one constraint at a time).
   * Where a measure lands on a root both brackets give it, so the share moves continuously with
   * time. Turned back as bends, not as displacements: a large turn's displacement scaled down
   * shrinks the object on the way (and may fold a sum worse), a smaller turn does not.
   */
  private turnBack(count: number): void {
    const writers = this.writers, guard = this.guard;
    // The whole sum's constraints, which the guard measured last, then the rest lattice's.
    guard.constraints(highConstraints);
    guard.restConstraints(lowConstraints);
    bracket[0] = 0;
    bracket[1] = 1;
    for (let step = 0; step < TURN_BACK_STEPS; step++) {
      secantShare();
      this.measureAt(count);
      guard.constraints(constraints);
      let sound = true;
      for (let i = 0; i < CONSTRAINTS; i++) if (constraints[i]! < 0) sound = false;
      const ends = sound ? lowConstraints : highConstraints;
      for (let i = 0; i < CONSTRAINTS; i++) ends[i] = constraints[i]!;
      bracket[sound ? 0 : 1] = share[0]!;
    }
    secantShare();
    for (let n = 0; n < count; n++) writers[n]!.share[0] = share[0]!;
    this.compose(count, this.gather(count));
    for (let n = 0; n < count; n++) writers[n]!.share[0] = 1;
  }

  /** Gathers and measures the writers at share[0] (then back at 1). */
  private measureAt(count: number): void {
    const writers = this.writers;
    for (let n = 0; n < count; n++) writers[n]!.share[0] = share[0]!;
    this.measureSum(count, this.gather(count));
    for (let n = 0; n < count; n++) writers[n]!.share[0] = 1;
  }

  /** Writes the separable offsets plus the displacement in `general`, times the scale factors. */
  private writeScaled(lattice: Float64Array, c: Float64Array): void {
    const sx = factors[0]!, sy = factors[1]!, sz = factors[2]!;
    for (let k = 0, w = 0; k < 4; k++) {
      const z = c[8 + k]!;
      for (let j = 0; j < 4; j++) {
        const y = c[4 + j]!;
        for (let i = 0; i < 4; i++, w += 3) {
          lattice[w] = c[i]! + sx * general[w]!;
          lattice[w + 1] = y + sy * general[w + 1]!;
          lattice[w + 2] = z + sz * general[w + 2]!;
        }
      }
    }
    this.separableAxes = 0;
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

/** The least secant root, over the constraints broken at the bracket's high end, to share[0]. */
function secantShare(): void {
  const low = bracket[0]!, high = bracket[1]!;
  let best = high;
  for (let i = 0; i < CONSTRAINTS; i++) {
    const h = highConstraints[i]!;
    if (h >= 0) continue;
    const l = lowConstraints[i]!;
    const at = low + ((high - low) * l) / (l - h);
    if (at < best) best = at;
  }
  share[0] = best;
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
