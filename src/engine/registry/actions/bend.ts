// paper §4.2.2 and §5.1.3 Bend Deformation, from Bend Center along Bend Direction, by Bend Factor.
//
// The paper's literal formula moves each lattice point by V_B · D_i · Bend Factor, D_i being its
// distance from the line of V_B. That is a shear, linear in the 3-D distance, so a standing duck
// leans rather than curves and its base folds into a V (tests/unit/bend.test.ts keeps the formula
// as a named case). Figure 4c/d shows curved bends, so Sway bends the way Blender's Simple Deform
// *Bend* does: the object's length axis L (the axis across Bend Direction D along which the
// lattice reaches farthest from the centre) is wrapped onto a circle that leaves the Bend Center
// pinned and tangent, curving towards D. A point at s along L and a along D turns by θ = κ·s about
// the axis L × D through the centre, with κ = Bend Factor · (π/2) / reach: at Bend Factor 1 the far
// end turns by 90°, so its chord leans 45°, as the literal formula's tip does at factor 1.
// The lattice carries the bend with cubic Bernstein weights, which reproduce only linear fields,
// so a centre between lattice planes (Center, or a freeform point) would drift with the bend; the
// writer subtracts the lattice's displacement at the centre (a translation, which the lattice
// reproduces exactly) so the Bend Center stays pinned. Past what the object's thickness allows
// (bend-limit.ts) the bend bends no further.
import { Quaternion, Vector3 } from 'three';
import { z } from 'zod/mini';
import { boxSize as boxSizeOf, LATTICE_POINTS, restCoordinate, type LatticeBox } from '../../ffd';
import { AxisBendWriter } from './axis-bend';
import { latticeWeights, longestAxisFrom, MotionBendWriter } from './motion-bend';
import { curvatureLimit } from './bend-limit';
import type { LatticeWriter } from '../../lattice-accumulator';
import { AXES, CENTERS, vec3, type Axis, type Center, type Vec3 } from '../../schema-parts';
import { axisVector, centerPoint } from '../geometry';
import { AXIS_OPTIONS, CENTER_OPTIONS, isFreeform } from '../options';
import { defineAction, HOLD_END } from '../types';

export const bendParams = z.object({
  bendCenter: z._default(z.enum(CENTERS), 'bottomCenter'),
  bendCenterPoint: z._default(vec3, [0, 0, 0]),
  bendDirection: z._default(z.enum([...AXES, 'freeform']), '+X'),
  bendDirectionVector: z._default(vec3, [1, 0, 0]),
  bendFactor: z._default(z.number().check(z.minimum(-10), z.maximum(10)), 0.5),
  /** paper §5.2 follow through: the amount also grows with the object's speed (0 at rest). */
  bySpeed: z._default(z.boolean(), false),
  /** Bend away from the motion (against the velocity) instead of along Bend Direction. */
  againstMotion: z._default(z.boolean(), false),
});

/**
 * Follow through's speed normalisation: n = speed / object size (sizes per second), and the
 * amount is n / (1 + n): 0 at rest, ½ at one object length per second, approaching 1 (the full
 * Bend Factor) however fast, so a factor means the same on a small and a large object and a fast
 * object never explodes.
 */
export const speedAmount = (speed: number, size: number) => {
  const n = speed / Math.max(size, 1e-9);
  return n / (1 + n);
};

export const BEND_FIELDS = [
  { key: 'bendCenter', label: 'Bend Center', kind: 'select', options: CENTER_OPTIONS },
  { key: 'bendCenterPoint', label: 'Center Point', kind: 'vec3', when: isFreeform('bendCenter') },
  { key: 'bendDirection', label: 'Bend Direction', kind: 'select', options: [...AXIS_OPTIONS, { value: 'freeform', label: 'Freeform' }] },
  { key: 'bendDirectionVector', label: 'Direction Vector', kind: 'vec3', when: isFreeform('bendDirection') },
  { key: 'bendFactor', label: 'Bend Factor', kind: 'slider', step: 0.01, unit: '×' },
] as const;

// Per-frame scratch: the turn of each distinct length coordinate, and the displacement (along L
// and along D) of each distinct (s, a) pair. A 4×4×4 lattice has at most 64 of either; an axis
// bend has 4 lengths and 16 pairs, so a frame costs 8 sines and 16 small sums before the write.
const sines = new Float64Array(LATTICE_POINTS);
const halfVersines = new Float64Array(LATTICE_POINTS);
const pairAlongLength = new Float64Array(LATTICE_POINTS);
const pairAlongDirection = new Float64Array(LATTICE_POINTS);
/** Each pair's displacement as a vector, xyz. */
const pairVectors = new Float64Array(LATTICE_POINTS * 3);

/** A prepared bend of one object's lattice: adds its displacement at `amount` (0 = rest, 1 = full). */
export class BendWriter implements LatticeWriter {
  /** This frame's amount, [0] (0 = rest, 1 = full): a typed array, whose stores never box a double (a field's may). */
  readonly amount = new Float64Array(1);
  /** Distinct length coordinates s. */
  private readonly lengths: Float64Array;
  /** Distinct (s, a) pairs: the index of s in `lengths`, a, and the pair's share of the centre's weight. */
  private readonly pairLength: Uint8Array;
  private readonly pairAcross: Float64Array;
  private readonly pairPinWeight: Float64Array;
  /** Each control point's pair, as the offset of its vector in `pairVectors`. */
  private readonly pointOffset: Uint8Array;
  /** The composition guard's share of the bend, [0]: 1 but while it turns the bend back (LatticeWriter.share). */
  readonly share = Float64Array.of(1);
  /** The largest curvature towards D and away from it (bend-limit.ts): a typed array, read as raw doubles. */
  private readonly limits = new Float64Array(2);
  /** The box axis L lies along, if it does: each layer across it turns as one piece (LatticeWriter.layerAxis); else -1. */
  readonly layerAxis: number;

  constructor(
    readonly length: Vector3,
    readonly direction: Vector3,
    /** Curvature at amount 1, per model unit. */
    readonly curvature: number,
    points: { s: number; a: number }[],
    /** The lattice weights of the Bend Center: its displacement is subtracted to pin it. */
    pinWeights: Float64Array,
  ) {
    const same = (x: number, y: number) => Math.abs(x - y) < 1e-12;
    const lengths: number[] = [];
    const pairs: { u: number; a: number; weight: number }[] = [];
    this.pointOffset = new Uint8Array(LATTICE_POINTS);
    points.forEach(({ s, a }, p) => {
      let u = lengths.findIndex((d) => same(d, s));
      if (u < 0) u = lengths.push(s) - 1;
      let k = pairs.findIndex((pair) => pair.u === u && same(pair.a, a));
      if (k < 0) k = pairs.push({ u, a, weight: 0 }) - 1;
      pairs[k]!.weight += pinWeights[p]!;
      this.pointOffset[p] = 3 * k;
    });
    this.lengths = Float64Array.from(lengths);
    this.pairLength = Uint8Array.from(pairs, (pair) => pair.u);
    this.pairAcross = Float64Array.from(pairs, (pair) => pair.a);
    this.pairPinWeight = Float64Array.from(pairs, (pair) => pair.weight);
    const across = points.map((p) => p.a), along = points.map((p) => p.s);
    const mean = across.reduce((sum, a) => sum + a, 0) / across.length;
    const spacing = (Math.max(...along) - Math.min(...along)) / 3;
    this.limits[0] = curvatureLimit(Math.max(...across), mean, spacing);
    this.limits[1] = curvatureLimit(-Math.min(...across), -mean, spacing);
    this.layerAxis = [length.x, length.y, length.z].findIndex((v) => Math.abs(v) === 1);
  }

  /** Fills the pair scratch with this frame's pinned displacements; false when there is no bend. */
  private turn(): boolean {
    let k = this.curvature * this.amount[0]!;
    const towards = this.limits[0]!, away = this.limits[1]!;
    if (k > towards) k = towards;
    else if (k < -away) k = -away;
    k *= this.share[0]!;
    if (Math.abs(k) < 1e-12) return false;
    const radius = 1 / k;
    for (let u = 0; u < this.lengths.length; u++) {
      const theta = k * this.lengths[u]!;
      sines[u] = Math.sin(theta);
      const half = Math.sin(theta / 2);
      halfVersines[u] = 2 * half * half; // 1 − cos θ, without cancellation at small angles
    }
    let pinS = 0, pinA = 0;
    const pairs = this.pairAcross.length;
    for (let q = 0; q < pairs; q++) {
      const u = this.pairLength[q]!;
      const arm = radius - this.pairAcross[q]!;
      // On the circle of radius 1/κ about the bend axis: s' = (r − a) sin θ, a' = r − (r − a) cos θ.
      const ds = (pairAlongLength[q] = arm * sines[u]! - this.lengths[u]!);
      const da = (pairAlongDirection[q] = arm * halfVersines[u]!);
      pinS += this.pairPinWeight[q]! * ds;
      pinA += this.pairPinWeight[q]! * da;
    }
    const lx = this.length.x, ly = this.length.y, lz = this.length.z;
    const dx = this.direction.x, dy = this.direction.y, dz = this.direction.z;
    for (let q = 0, v = 0; q < pairs; q++, v += 3) {
      const ds = pairAlongLength[q]! - pinS;
      const da = pairAlongDirection[q]! - pinA;
      pairVectors[v] = ds * lx + da * dx;
      pairVectors[v + 1] = ds * ly + da * dy;
      pairVectors[v + 2] = ds * lz + da * dz;
    }
    return true;
  }

  addTo(lattice: Float64Array): void {
    if (!this.turn()) return;
    const offsets = this.pointOffset;
    for (let p = 0, w = 0; p < LATTICE_POINTS; p++, w += 3) {
      const v = offsets[p]!;
      lattice[w] = lattice[w]! + pairVectors[v]!;
      lattice[w + 1] = lattice[w + 1]! + pairVectors[v + 1]!;
      lattice[w + 2] = lattice[w + 2]! + pairVectors[v + 2]!;
    }
  }

  /**
   * The fused pass for the common case, one bend: writes the separable offsets (12 coefficients,
   * [4 · axis + index]) with the bend, scaled by `scale` (xyz), added, each control point once and
   * without reading back.
   */
  writeOver(lattice: Float64Array, separable: Float64Array, scale: Float64Array): boolean {
    if (!this.turn()) return false;
    const offsets = this.pointOffset;
    const sx = scale[0]!, sy = scale[1]!, sz = scale[2]!;
    for (let k = 0, p = 0, w = 0; k < 4; k++) {
      const z = separable[8 + k]!;
      for (let j = 0; j < 4; j++) {
        const y = separable[4 + j]!;
        for (let i = 0; i < 4; i++, p++, w += 3) {
          const v = offsets[p]!;
          lattice[w] = separable[i]! + sx * pairVectors[v]!;
          lattice[w + 1] = y + sy * pairVectors[v + 1]!;
          lattice[w + 2] = z + sz * pairVectors[v + 2]!;
        }
      }
    }
    return true;
  }
}

export interface BendGeometry {
  center: Center;
  centerPoint: Vec3;
  direction: Axis | 'freeform';
  directionVector: Vec3;
  factor: number;
}

/** Builds the bend of `box` (null when it cannot bend: no direction, or a flat lattice). */
export function prepareBendWriter(box: LatticeBox, g: BendGeometry): BendWriter | AxisBendWriter | null {
  const c = centerPoint(box, g.center, g.centerPoint, new Vector3());
  const d = g.direction === 'freeform' ? new Vector3(...g.directionVector) : axisVector(g.direction, new Vector3());
  if (d.lengthSq() === 0) return null;
  d.normalize();
  const rest = Array.from({ length: LATTICE_POINTS }, (_, p) => new Vector3(restCoordinate(box, p, 0), restCoordinate(box, p, 1), restCoordinate(box, p, 2)).sub(c));
  // The length axis: of the box axes made perpendicular to D, the one reaching farthest from the
  // centre (Y first on ties: the paper's centres are the top and the bottom).
  let length: Vector3 | null = null;
  let reach = 0;
  for (const axis of [new Vector3(0, 1, 0), new Vector3(1, 0, 0), new Vector3(0, 0, 1)]) {
    const across = axis.clone().addScaledVector(d, -axis.dot(d));
    if (across.lengthSq() < 1e-6) continue;
    across.normalize();
    const farthest = Math.max(...rest.map((v) => Math.abs(v.dot(across))));
    if (farthest > reach + 1e-9) [length, reach] = [across, farthest];
  }
  if (!length || reach < 1e-9) return null;
  const curvature = (g.factor * Math.PI) / 2 / reach;
  const lengthAxis = boxAxisOf(length), directionAxis = boxAxisOf(d);
  if (lengthAxis >= 0 && directionAxis >= 0) return new AxisBendWriter(box, c, lengthAxis, directionAxis, Math.sign(d.getComponent(directionAxis)), curvature);
  const points = rest.map((v) => ({ s: v.dot(length), a: v.dot(d) }));
  return new BendWriter(length, d, curvature, points, latticeWeights(box, c));
}

/** The box axis (0, 1, 2) a unit vector lies along, or -1. */
function boxAxisOf(v: Vector3): number {
  for (let a = 0; a < 3; a++) if (Math.abs(v.getComponent(a)) === 1) return a;
  return -1;
}

interface PreparedBend {
  /** A bend along Bend Direction (bendAlong) or against the motion (bendAgainst); null when it cannot bend. */
  bendAlong: BendWriter | AxisBendWriter | null;
  bendAgainst: MotionBendWriter | null;
  bySpeed: boolean;
  /** The object's size along its longest box axis, in model units. */
  size: number;
}

const spin = new Quaternion();
const velocity = new Vector3();

export const bendAction = defineAction({
  type: 'bend',
  label: 'Bend Deformation',
  phase: 'lattice',
  hold: HOLD_END,
  params: bendParams,
  fields: BEND_FIELDS,
  help: 'Bend Factor 1 asks for the far end of the object turned by 90°; negative factors bend the other way. A bend never bends tighter than the object’s thickness allows, nor by more than 75° from end to end: past that, a larger factor bends it no further.',
  prepare(p, target): PreparedBend {
    const box = target.box;
    const size = Math.max(boxSizeOf(box, 0), boxSizeOf(box, 1), boxSizeOf(box, 2));
    if (p.againstMotion) {
      const c = centerPoint(box, p.bendCenter, p.bendCenterPoint, new Vector3());
      const { axis, reach } = longestAxisFrom(box, c);
      const writer = reach > 1e-9 ? new MotionBendWriter(axis, (p.bendFactor * Math.PI) / 2 / reach, c, box, latticeWeights(box, c)) : null;
      return { bendAlong: null, bendAgainst: writer, bySpeed: p.bySpeed, size };
    }
    const writer = prepareBendWriter(box, {
      center: p.bendCenter,
      centerPoint: p.bendCenterPoint,
      direction: p.bendDirection,
      directionVector: p.bendDirectionVector,
      factor: p.bendFactor,
    });
    return { bendAlong: writer, bendAgainst: null, bySpeed: p.bySpeed, size };
  },
  apply(prepared, sample, frame) {
    // paper §5.1.3: the bend grows with progress, from rest to the full Bend Factor.
    let amount = sample.progress;
    const against = prepared.bendAgainst;
    if (against) {
      // Against the velocity, in the object's own frame: world = align · base · spin.
      spin.copy(frame.align).multiply(frame.baseQuaternion).multiply(frame.spin).invert();
      velocity.copy(frame.motion.velocity).applyQuaternion(spin).divide(frame.baseScale);
      if (!against.aimAgainst(velocity)) return;
      // Only the motion across the length axis bends it: its size sets the amount as its direction
      // sets the bend's, so both fade to nothing together (no flip at a near-zero drift, nothing
      // moving straight along the length axis). Without By Speed, a drift below a few hundredths of
      // the object's size per second fades it too.
      const n = against.across[0]! / Math.max(prepared.size, 1e-9);
      amount *= prepared.bySpeed ? n / (1 + n) : n / (n + 0.02);
      if (amount === 0) return;
      against.amount[0] = amount;
      frame.lattice.addWriter(against);
      return;
    }
    if (prepared.bySpeed) {
      const v = frame.motion.velocity;
      // speedAmount, written out: a number returned from a call the engine does not inline is boxed.
      const n = Math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z) / Math.max(prepared.size * Math.max(frame.baseScale.x, frame.baseScale.y, frame.baseScale.z), 1e-9);
      amount *= n / (1 + n);
    }
    if (amount === 0) return;
    const along = prepared.bendAlong;
    if (!along) return;
    along.amount[0] = amount;
    frame.lattice.addWriter(along);
  },
});
