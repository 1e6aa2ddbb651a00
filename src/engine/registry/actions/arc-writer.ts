// paper §5.1.3 Arc Deformation, Figure 4b: "deforms the object along a motion path at progress.
// Anchor points along an object's Align Axis are projected to corresponding points on the path.
// The vertices of the FFD are then rotated accordingly." The lattice's four slices across the
// Align Axis are the anchors: each is placed on the path at the arc length its distance from the
// object's centre gives (beyond an end, along the end's tangent; round a closed path), and turned
// by the rotation from the object's heading to the slice's. A heading is the chord of the path
// over one slice spacing about the place (the object's: between the middle anchors), which turns
// smoothly even round a polyline's corner. The path's shape there is carried onto the object's
// own Align Axis (by the turn taking the heading to it: none when the motion path turns the
// object to the path along that axis). Its progress is the motion path's (the motion context), as
// the Arc's Animation node takes the motion path's time (Figure 6); the clip's own curve fades
// the deformation in and out.
//
// The arc is applied as a fraction f of the path's bending (bend-limit.ts: geometry stays
// invertible): each slice turned by f of its angle, placed along its rest direction turned towards
// the anchor by f of the angle between, at its rest distance moved by f of the way to the anchor.
// f is the clip's curve, held where the path is tighter than the object allows: between
// neighbouring slices a chord c turning by φ bends the object with radius c / φ, kept at least
// FOLD_MARGIN times its half-thickness across the Align Axis (the larger one), with φ within
// MAX_LAYER_TURN and the chord at most MAX_SHORTENING shorter than the spacing; and the arc fades
// out where the path doubles back under the object, or the Align Axis turns across the path.
//
// Each slice moves as one piece (a turn and a shift, under the object's scale), so the writer
// hands the accumulator the four slices' maps (lattice-guard.ts's layer maps) rather than 64
// points: laid out once per frame, at this frame's fraction, and again only at another (the
// composition guard's turn back).
import { Quaternion, Vector3 } from 'three';
import { boxSize, restCoordinate, type LatticeBox } from '../../ffd';
import type { LatticeWriter } from '../../lattice-accumulator';
import { LAYER_MAPS, writeLayerMaps } from '../../lattice-guard';
import { samplePathAt } from '../../path-sampling';
import { quaternionFromUnitVectors } from '../../unboxed';
import type { AXES } from '../../schema-parts';
import { axisVector } from '../geometry';
import type { ObjectFrame } from '../types';
import { FOLD_MARGIN, MAX_LAYER_TURN } from './bend-limit';

/**
 * The path points arc samples about the object, in slice spacings from its centre along the path:
 * the five ends of the slices' heading chords, then the four anchors (path order, not slice order).
 */
const STEPS = [-2, -1, 0, 1, 2, -1.5, -0.5, 0.5, 1.5] as const;
const ANCHOR = 5;
/** Heading chords shorter than this share of their arc (the path folds back within one spacing) turn the arc off, fully at the lower end. */
const FOLDED_CHORD = 0.5;
const STRAIGHT_CHORD = 0.7;
/** The cosine of the angle between the Align Axis and the path's heading below which the arc is off, and above which it is whole. */
const ACROSS_PATH = 0.5;
const ALONG_PATH = 0.7;
/** The turn from the object's heading over which a slice's arc fades out before half a turn. */
const HAIRPIN = Math.PI / 4;
/** How much shorter than their rest spacing two neighbouring slices may be drawn (the chord under a tight turn or a small loop). */
const MAX_SHORTENING = 0.1;

const world = new Quaternion();
const inverse = new Quaternion();
/** The turn taking the path's tangent at the object to the object's Align Axis. */
const transfer = new Quaternion();
const transferInverse = new Quaternion();
/** R⁻¹ F and F⁻¹ R (R the object's world rotation, F the transfer): a slice's turn T in the object frame is R⁻¹ F T F⁻¹ R. */
const before = new Quaternion();
const after = new Quaternion();
const turn = new Quaternion();
const chordTurn = new Quaternion();
const heading = new Vector3(), axisWorld = new Vector3();
const points = STEPS.map(() => new Vector3());
const headings = [0, 1, 2, 3].map(() => new Vector3());
const chord = new Vector3(), restDirection = new Vector3();
const turns = [0, 1, 2, 3].map(() => new Vector3());
const shift = new Vector3();
const anchor = { progress: 0.5 };
/** The floats per slice in ArcWriter's layout. */
const SLICE = 18;
/** The fraction f of the path's bending being laid, [0] (a double in a module `let` is boxed). */
const fraction = new Float64Array(1);
/** addTo's layer maps. */
const scratchMaps = new Float64Array(LAYER_MAPS);

/** Raises the unit turn `q` (shortest, w ≥ 0) to the power fraction[0]: the same axis, f times the angle. */
function scaleTurn(q: Quaternion): void {
  const s = Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (s < 1e-12) {
    q.identity();
    return;
  }
  const half = fraction[0]! * Math.atan2(s, q.w);
  const k = Math.sin(half) / s;
  q.x *= k;
  q.y *= k;
  q.z *= k;
  q.w = Math.cos(half);
}

export class ArcWriter implements LatticeWriter {
  /** This frame's amount, [0]: a typed array, whose stores never box a double (a field's may). */
  readonly amount = new Float64Array(1);
  /** The composition guard's share of the arc, [0]: 1 but while it turns the arc back (LatticeWriter.share). */
  readonly share = Float64Array.of(1);
  /** The Align Axis: each slice across it moves as one piece (LatticeWriter.layerAxis). */
  readonly layerAxis: number;
  /**
   * This frame's layout, from `bend`, to lay the slices at any fraction: the object's scale, R⁻¹ F
   * and F⁻¹ R (R its world rotation, F the transfer: a slice's turn T is R⁻¹ F T F⁻¹ R in the
   * object frame), the limit on the fraction, the fraction laid last and whether it goes
   * backwards; per slice (path order, SLICE floats) the turn from the object's heading to the
   * slice's (a quaternion, then its unit axis and half its angle), the slice's rest direction and
   * the unit chord to its anchor and the angle between them, the chord's length, the rest
   * distance and the sine of that angle.
   */
  private readonly scale = new Float64Array(3);
  private readonly rotations = new Float64Array(8);
  private readonly limit = new Float64Array(1);
  private readonly laid = new Float64Array(1);
  private backwards = false;
  private readonly slices = new Float64Array(4 * SLICE);
  /** The slices' maps at the fraction laid last (LAYER_MAPS floats, by lattice slice). */
  private readonly maps = new Float64Array(LAYER_MAPS);
  private readonly axis: Vector3;
  private readonly center: Vector3;
  /** Each slice's distance from the centre along the Align Axis (model units, signed by the axis). */
  private readonly along = new Float64Array(4);
  /** The slice at each place along the path (path order: the one farthest behind first). */
  private readonly order = new Uint8Array(4);
  /** Half the box across the Align Axis (model units; 0 along it). */
  private readonly half = new Float64Array(3);
  /**
   * Per lattice slice, the rest position of its corner (the first control point of the slice) and
   * that point's offset across the axis from the centre line (xyz each, 6 per slice); and the
   * box's size along the two axes across (p, then q: lattice-guard.ts's order).
   */
  private readonly corners = new Float64Array(24);
  private readonly extentP: number;
  private readonly extentQ: number;

  constructor(box: LatticeBox, alignAxis: (typeof AXES)[number]) {
    const axis = (this.axis = axisVector(alignAxis, new Vector3()));
    const a = (this.layerAxis = 'XYZ'.indexOf(alignAxis[1]!));
    const sign = alignAxis[0] === '-' ? -1 : 1;
    this.center = new Vector3((box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2);
    const stride = a === 0 ? 1 : a === 1 ? 4 : 16;
    const v = new Vector3();
    for (let q = 0; q < 4; q++) {
      this.along[q] = (restCoordinate(box, q * stride, a) - this.center.getComponent(a)) * sign;
      this.order[q] = sign > 0 ? q : 3 - q;
      v.set(restCoordinate(box, q * stride, 0), restCoordinate(box, q * stride, 1), restCoordinate(box, q * stride, 2));
      v.toArray(this.corners, 6 * q);
      v.sub(this.center);
      v.addScaledVector(axis, -v.dot(axis));
      v.toArray(this.corners, 6 * q + 3);
    }
    for (let b = 0; b < 3; b++) this.half[b] = b === a ? 0 : boxSize(box, b) / 2;
    this.extentP = boxSize(box, (a + 1) % 3);
    this.extentQ = boxSize(box, (a + 2) % 3);
  }

  /**
   * Lays out this frame's arc from the object's motion context, and lays it at this frame's
   * amount; false when there is nothing to add (no path, or no arc left after the limit).
   */
  bend(frame: ObjectFrame): boolean {
    const { path } = frame.motion;
    if (!path || path.length < 1e-9) return false;
    const scale = frame.baseScale;
    world.copy(frame.align).multiply(frame.baseQuaternion).multiply(frame.spin);
    inverse.copy(world).invert();
    const a = this.layerAxis;
    const spacing = Math.abs(this.along[1]! - this.along[0]!) * (a === 0 ? scale.x : a === 1 ? scale.y : scale.z);
    for (let i = 0; i < STEPS.length; i++) {
      const out = points[i]!;
      let u = frame.motion.progress + (STEPS[i]! * spacing) / path.length;
      if (path.closed) u -= Math.floor(u);
      anchor.progress = u < 0 ? 0 : u > 1 ? 1 : u;
      if (anchor.progress === u) {
        samplePathAt(path, anchor, out);
        continue;
      }
      // Beyond an end, along the end's tangent.
      samplePathAt(path, anchor, out, chord);
      const beyond = (u - anchor.progress) * path.length;
      out.x += chord.x * beyond;
      out.y += chord.y * beyond;
      out.z += chord.z * beyond;
    }
    // The object's own place: the point at no steps from it (STEPS[2]).
    const here = points[2]!;
    // The fraction of the path's bending the object can take. First the headings, the object's
    // own (the chord between the middle anchors) among them: a chord folded back within one
    // spacing leaves no heading to turn to.
    let limit = Infinity;
    for (let k = 0; k < 5; k++) {
      const h = k < 4 ? headings[k]!.copy(points[k + 1]!).sub(points[k]!) : heading.copy(points[ANCHOR + 2]!).sub(points[ANCHOR + 1]!);
      const length = Math.sqrt(h.x * h.x + h.y * h.y + h.z * h.z);
      const open = (length / spacing - FOLDED_CHORD) / (STRAIGHT_CHORD - FOLDED_CHORD);
      if (open <= 0) return false;
      if (open < limit) limit = open;
      h.x /= length;
      h.y /= length;
      h.z /= length;
    }
    // The Align Axis's end that leads along the path (an object going backwards leads with its
    // other end), and how far that axis is from the path: the arc fades out as it turns across it.
    axisWorld.copy(this.axis).applyQuaternion(world);
    const facing = axisWorld.x * heading.x + axisWorld.y * heading.y + axisWorld.z * heading.z;
    const backwards = facing < 0;
    if (backwards) axisWorld.negate();
    const along = ((backwards ? -facing : facing) - ACROSS_PATH) / (ALONG_PATH - ACROSS_PATH);
    if (along <= 0) return false;
    if (along < limit) limit = along;
    quaternionFromUnitVectors(transfer, heading, axisWorld);
    transferInverse.copy(transfer).invert();
    // The turn of each slice from the object's heading, as a rotation vector (axis × angle), and
    // in the layout its unit axis and half its angle.
    for (let k = 0, b = 0; k < 4; k++, b += SLICE) {
      const h = headings[k]!, v = turns[k]!;
      v.copy(heading).cross(h);
      const sin = Math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
      const angle = Math.atan2(sin, heading.x * h.x + heading.y * h.y + heading.z * h.z);
      if (sin > 1e-12) {
        this.slices[b + 4] = v.x / sin;
        this.slices[b + 5] = v.y / sin;
        this.slices[b + 6] = v.z / sin;
        v.x *= angle / sin;
        v.y *= angle / sin;
        v.z *= angle / sin;
      } else {
        this.slices[b + 4] = 1;
        this.slices[b + 5] = 0;
        this.slices[b + 6] = 0;
      }
      this.slices[b + 7] = angle / 2;
      // A path that doubles back under the object (a slice turned half round from its heading)
      // leaves no one way to turn it: the arc fades out on the last quarter turn before.
      const hairpin = (Math.PI - angle) / HAIRPIN;
      if (hairpin <= 0) return false;
      if (hairpin < limit) limit = hairpin;
    }
    // Then each pair of neighbouring slices: the turn between them, the radius it bends the object
    // with across its thicker side, and how much shorter than their arc their chord is. The turn
    // is the difference of their rotation vectors, which is never less than the angle between
    // their headings, and more where the path twists.
    const thickness = Math.max(this.half[0]! * scale.x, this.half[1]! * scale.y, this.half[2]! * scale.z);
    for (let k = 0; k < 3; k++) {
      chord.copy(points[ANCHOR + k + 1]!).sub(points[ANCHOR + k]!);
      const c = Math.sqrt(chord.x * chord.x + chord.y * chord.y + chord.z * chord.z);
      if (c < spacing) {
        const shorter = MAX_SHORTENING / (1 - c / spacing);
        if (shorter < limit) limit = shorter;
      }
      chord.copy(turns[k + 1]!).sub(turns[k]!);
      const phi = Math.sqrt(chord.x * chord.x + chord.y * chord.y + chord.z * chord.z);
      if (phi < 1e-9) continue;
      if (MAX_LAYER_TURN / phi < limit) limit = MAX_LAYER_TURN / phi;
      const bent = c / (FOLD_MARGIN * thickness * phi);
      if (bent < limit) limit = bent;
    }
    if (!(limit > 0)) return false;
    this.limit[0] = limit;
    this.backwards = backwards;
    scale.toArray(this.scale, 0);
    // What laying the slices at a fraction needs: R⁻¹ F and F⁻¹ R for their turns, and per slice
    // its turn (from the rotation vector above) and its chord.
    before.copy(inverse).multiply(transfer).toArray(this.rotations, 0);
    after.copy(transferInverse).multiply(world).toArray(this.rotations, 4);
    for (let k = 0, b = 0; k < 4; k++, b += SLICE) {
      quaternionFromUnitVectors(turn, heading, headings[k]!).toArray(this.slices, b);
      const step = STEPS[ANCHOR + k]!;
      restDirection.copy(heading);
      if (step < 0) restDirection.negate();
      restDirection.toArray(this.slices, b + 8);
      chord.copy(points[ANCHOR + k]!).sub(here);
      const reach = Math.sqrt(chord.x * chord.x + chord.y * chord.y + chord.z * chord.z);
      if (reach > 1e-12) {
        chord.x /= reach;
        chord.y /= reach;
        chord.z /= reach;
      } else chord.copy(restDirection);
      chord.toArray(this.slices, b + 11);
      shift.copy(restDirection).cross(chord);
      const sin = Math.sqrt(shift.x * shift.x + shift.y * shift.y + shift.z * shift.z);
      this.slices[b + 14] = Math.atan2(sin, restDirection.x * chord.x + restDirection.y * chord.y + restDirection.z * chord.z);
      this.slices[b + 15] = reach;
      this.slices[b + 16] = Math.abs(step) * spacing;
      this.slices[b + 17] = sin;
    }
    this.layFraction();
    this.lay(this.maps, 0);
    return true;
  }

  /** Sets fraction[0] to this frame's amount held within the limit, and notes it as laid. */
  private layFraction(): void {
    let f = this.amount[0]!;
    const limit = this.limit[0]!;
    if (f > limit) f = limit;
    else if (f < -limit) f = -limit;
    f *= this.share[0]!;
    fraction[0] = f;
    this.laid[0] = f;
  }

  /** Writes the slices' maps at this frame's amount (held within the limit) to `out` at `offset`. */
  layerMaps(out: Float64Array, offset: number): void {
    let f = this.amount[0]!;
    const limit = this.limit[0]!;
    if (f > limit) f = limit;
    else if (f < -limit) f = -limit;
    f *= this.share[0]!;
    if (f === this.laid[0]!) {
      for (let n = 0; n < LAYER_MAPS; n++) out[offset + n] = this.maps[n]!;
      return;
    }
    // Another fraction (the guard's turn back): laid again, the frame's own kept.
    fraction[0] = f;
    this.lay(out, offset);
  }

  addTo(lattice: Float64Array): void {
    this.layerMaps(scratchMaps, 0);
    writeLayerMaps(scratchMaps, 0, this.layerAxis, lattice, 1);
  }

  /**
   * Lays the slices at the fraction f = fraction[0] of the path's bending: each slice turned by f
   * of its turn, and placed along its rest direction turned towards its chord by f of the angle
   * between, at its rest distance moved by f of the way to the chord's length. In the object
   * frame a slice's point w goes to K w + shift, K = S⁻¹ R⁻¹ F·turnᶠ·F⁻¹ R S and shift =
   * S⁻¹ R⁻¹ F·chordᶠ + centre: its map (lattice-guard.ts) is K's columns across, less the identity,
   * and its corner's displacement.
   */
  private lay(out: Float64Array, offset: number): void {
    const f = fraction[0]!;
    const sx = this.scale[0]!, sy = this.scale[1]!, sz = this.scale[2]!;
    const a = this.layerAxis, p = (a + 1) % 3, q = (a + 2) % 3;
    const ep = this.extentP, eq = this.extentQ;
    const cx = this.center.x, cy = this.center.y, cz = this.center.z;
    before.fromArray(this.rotations, 0);
    after.fromArray(this.rotations, 4);
    for (let k = 0, b = 0; k < 4; k++, b += SLICE) {
      const slice = this.backwards ? 3 - this.order[k]! : this.order[k]!;
      const o = offset + 9 * slice;
      if (f === 0) {
        for (let n = 0; n < 9; n++) out[o + n] = 0;
        continue;
      }
      const sl = this.slices;
      const reach = sl[b + 15]!, rest = sl[b + 16]!;
      if (f === 1) {
        turn.fromArray(sl, b);
        chord.fromArray(sl, b + 11);
      } else {
        // turnᶠ: the same axis, f times the angle.
        const half = f * sl[b + 7]!, sin = Math.sin(half);
        turn.x = sl[b + 4]! * sin;
        turn.y = sl[b + 5]! * sin;
        turn.z = sl[b + 6]! * sin;
        turn.w = Math.cos(half);
        // The rest direction turned towards the chord by f of the angle between (slerp).
        const angle = sl[b + 14]!, sinAngle = sl[b + 17]!;
        restDirection.fromArray(sl, b + 8);
        if (sinAngle > 1e-6) {
          const u = Math.sin((1 - f) * angle) / sinAngle, v = Math.sin(f * angle) / sinAngle;
          chord.x = u * restDirection.x + v * sl[b + 11]!;
          chord.y = u * restDirection.y + v * sl[b + 12]!;
          chord.z = u * restDirection.z + v * sl[b + 13]!;
        } else if (angle < 1) chord.copy(restDirection);
        else {
          // Half a turn: about any axis across.
          chord.fromArray(sl, b + 11);
          quaternionFromUnitVectors(chordTurn, restDirection, chord);
          scaleTurn(chordTurn);
          chord.copy(restDirection).applyQuaternion(chordTurn);
        }
      }
      turn.premultiply(before).multiply(after);
      const length = rest + f * (reach - rest);
      shift.x = chord.x * length;
      shift.y = chord.y * length;
      shift.z = chord.z * length;
      shift.applyQuaternion(before);
      const tx = shift.x / sx + cx, ty = shift.y / sy + cy, tz = shift.z / sz + cz;
      // K = S⁻¹ M S, M the turn's rotation matrix (row r, column c: m_rc · s_c / s_r).
      const x = turn.x, y = turn.y, z = turn.z, w = turn.w;
      const k00 = 1 - 2 * (y * y + z * z), k01 = (2 * (x * y - w * z) * sy) / sx, k02 = (2 * (x * z + w * y) * sz) / sx;
      const k10 = (2 * (x * y + w * z) * sx) / sy, k11 = 1 - 2 * (x * x + z * z), k12 = (2 * (y * z - w * x) * sz) / sy;
      const k20 = (2 * (x * z - w * y) * sx) / sz, k21 = (2 * (y * z + w * x) * sy) / sz, k22 = 1 - 2 * (x * x + y * y);
      // The corner: K (its offset across) + shift − its rest position.
      const c = 6 * slice;
      const rx = this.corners[c]!, ry = this.corners[c + 1]!, rz = this.corners[c + 2]!;
      const wx = this.corners[c + 3]!, wy = this.corners[c + 4]!, wz = this.corners[c + 5]!;
      out[o] = k00 * wx + k01 * wy + k02 * wz + tx - rx;
      out[o + 1] = k10 * wx + k11 * wy + k12 * wz + ty - ry;
      out[o + 2] = k20 * wx + k21 * wy + k22 * wz + tz - rz;
      // Across: K's columns p and q less the identity's, over the box.
      out[o + 3] = ep * ((p === 0 ? k00 - 1 : p === 1 ? k01 : k02));
      out[o + 4] = ep * ((p === 0 ? k10 : p === 1 ? k11 - 1 : k12));
      out[o + 5] = ep * ((p === 0 ? k20 : p === 1 ? k21 : k22 - 1));
      out[o + 6] = eq * ((q === 0 ? k00 - 1 : q === 1 ? k01 : k02));
      out[o + 7] = eq * ((q === 0 ? k10 : q === 1 ? k11 - 1 : k12));
      out[o + 8] = eq * ((q === 0 ? k20 : q === 1 ? k21 : k22 - 1));
    }
  }
}
