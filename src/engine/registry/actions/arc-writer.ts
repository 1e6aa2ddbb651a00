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
import { samplePathOffsets } from '../../path-sampling';
import { quaternionFromUnitVectors, rotateInPlace } from '../../unboxed';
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
/** The turn taking the path's heading at the object to the object's Align Axis. */
const transfer = new Quaternion();
/**
 * R⁻¹ F (R the object's world rotation, F the transfer): a slice's turn T in the object frame is
 * R⁻¹ F T F⁻¹ R, T's angle about R⁻¹ F's image of T's axis, and its place R⁻¹ F's image of its place.
 */
const toObject = new Quaternion();
const chordTurn = new Quaternion();
const heading = new Vector3(), axisWorld = new Vector3();
const chord = new Vector3(), restDirection = new Vector3();
/** STEPS in scene units this frame, and the nine path points there (xyz each). */
const offsets = new Float64Array(STEPS.length);
const points = new Float64Array(3 * STEPS.length);
/** Unit headings: the slices' four (0–3, from their chords), then the object's (4). */
const headings = new Float64Array(15);
/** Each slice's turn from the object's heading as a rotation vector (axis × angle, world). */
const turns = new Float64Array(12);
/** The floats per slice in ArcWriter's layout. */
const SLICE = 20;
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
   * This frame's layout, from `bend`, to lay the slices at any fraction, in the object frame: the
   * object's scale, R⁻¹ F (toObject, for the half-turn case), the limit on the fraction, the
   * fraction laid last and whether it goes backwards; per slice (path order, SLICE floats) the
   * unit axis of its turn from the object's heading (0–2, object frame) and half that turn's angle
   * (3); its rest direction and the unit chord to its anchor in the world (4–6, 7–9, for the
   * half-turn case), the angle between them and its sine (10, 11), the chord's length (12) and
   * the rest distance (13); and that rest direction and chord in the object frame (14–16, 17–19).
   */
  private readonly scale = new Float64Array(3);
  private readonly rotation = new Float64Array(4);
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
    const a = this.layerAxis;
    const spacing = Math.abs(this.along[1]! - this.along[0]!) * (a === 0 ? scale.x : a === 1 ? scale.y : scale.z);
    for (let i = 0; i < STEPS.length; i++) offsets[i] = STEPS[i]! * spacing;
    samplePathOffsets(path, frame.motion, offsets, points);
    const P = points, H = headings, sl = this.slices;
    // The fraction of the path's bending the object can take. First the headings, the object's
    // own (the chord between the middle anchors) among them: a chord folded back within one
    // spacing leaves no heading to turn to.
    let limit = Infinity;
    for (let k = 0; k < 5; k++) {
      const from = 3 * (k < 4 ? k : ANCHOR + 1), to = from + 3;
      const hx = P[to]! - P[from]!, hy = P[to + 1]! - P[from + 1]!, hz = P[to + 2]! - P[from + 2]!;
      const length = Math.sqrt(hx * hx + hy * hy + hz * hz);
      const open = (length / spacing - FOLDED_CHORD) / (STRAIGHT_CHORD - FOLDED_CHORD);
      if (open <= 0) return false;
      if (open < limit) limit = open;
      H[3 * k] = hx / length;
      H[3 * k + 1] = hy / length;
      H[3 * k + 2] = hz / length;
    }
    const Hx = H[12]!, Hy = H[13]!, Hz = H[14]!;
    heading.fromArray(H, 12);
    // The Align Axis's end that leads along the path (an object going backwards leads with its
    // other end), and how far that axis is from the path: the arc fades out as it turns across it.
    axisWorld.copy(this.axis).applyQuaternion(world);
    const facing = axisWorld.x * Hx + axisWorld.y * Hy + axisWorld.z * Hz;
    const backwards = facing < 0;
    if (backwards) axisWorld.negate();
    const along = ((backwards ? -facing : facing) - ACROSS_PATH) / (ALONG_PATH - ACROSS_PATH);
    if (along <= 0) return false;
    if (along < limit) limit = along;
    // The turn of each slice from the object's heading: in the layout its unit axis (world, for
    // now) and half its angle, and as a rotation vector (axis × angle) for the pairs below.
    for (let k = 0, b = 0; k < 4; k++, b += SLICE) {
      const hx = H[3 * k]!, hy = H[3 * k + 1]!, hz = H[3 * k + 2]!;
      const vx = Hy * hz - Hz * hy, vy = Hz * hx - Hx * hz, vz = Hx * hy - Hy * hx;
      const sin = Math.sqrt(vx * vx + vy * vy + vz * vz);
      const angle = Math.atan2(sin, Hx * hx + Hy * hy + Hz * hz);
      const turned = sin > 1e-12;
      sl[b] = turned ? vx / sin : 1;
      sl[b + 1] = turned ? vy / sin : 0;
      sl[b + 2] = turned ? vz / sin : 0;
      sl[b + 3] = angle / 2;
      turns[3 * k] = turned ? vx * (angle / sin) : vx;
      turns[3 * k + 1] = turned ? vy * (angle / sin) : vy;
      turns[3 * k + 2] = turned ? vz * (angle / sin) : vz;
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
      const e = 3 * (ANCHOR + k);
      const dx = P[e + 3]! - P[e]!, dy = P[e + 4]! - P[e + 1]!, dz = P[e + 5]! - P[e + 2]!;
      const c = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (c < spacing) {
        const shorter = MAX_SHORTENING / (1 - c / spacing);
        if (shorter < limit) limit = shorter;
      }
      const t = 3 * k;
      const tx = turns[t + 3]! - turns[t]!, ty = turns[t + 4]! - turns[t + 1]!, tz = turns[t + 5]! - turns[t + 2]!;
      const phi = Math.sqrt(tx * tx + ty * ty + tz * tz);
      if (phi < 1e-9) continue;
      if (MAX_LAYER_TURN / phi < limit) limit = MAX_LAYER_TURN / phi;
      const bent = c / (FOLD_MARGIN * thickness * phi);
      if (bent < limit) limit = bent;
    }
    if (!(limit > 0)) return false;
    this.limit[0] = limit;
    this.backwards = backwards;
    scale.toArray(this.scale, 0);
    // What laying the slices at a fraction needs, in the object frame: each slice's turn axis, its
    // rest direction and its chord, turned by R⁻¹ F.
    quaternionFromUnitVectors(transfer, heading, axisWorld);
    toObject.copy(world).invert().multiply(transfer).toArray(this.rotation, 0);
    const here = 3 * 2; // the object's own place: the point at no steps from it (STEPS[2])
    for (let k = 0, b = 0; k < 4; k++, b += SLICE) {
      rotateInPlace(toObject, sl, b);
      const step = STEPS[ANCHOR + k]!;
      const sign = step < 0 ? -1 : 1;
      const rx = sign * Hx, ry = sign * Hy, rz = sign * Hz;
      const e = 3 * (ANCHOR + k);
      let dx = P[e]! - P[here]!, dy = P[e + 1]! - P[here + 1]!, dz = P[e + 2]! - P[here + 2]!;
      const reach = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (reach > 1e-12) {
        dx /= reach;
        dy /= reach;
        dz /= reach;
      } else {
        dx = rx;
        dy = ry;
        dz = rz;
      }
      sl[b + 4] = sl[b + 14] = rx;
      sl[b + 5] = sl[b + 15] = ry;
      sl[b + 6] = sl[b + 16] = rz;
      sl[b + 7] = sl[b + 17] = dx;
      sl[b + 8] = sl[b + 18] = dy;
      sl[b + 9] = sl[b + 19] = dz;
      const sx = ry * dz - rz * dy, sy = rz * dx - rx * dz, sz = rx * dy - ry * dx;
      const sin = Math.sqrt(sx * sx + sy * sy + sz * sz);
      sl[b + 10] = Math.atan2(sin, rx * dx + ry * dy + rz * dz);
      sl[b + 11] = sin;
      sl[b + 12] = reach;
      sl[b + 13] = Math.abs(step) * spacing;
      rotateInPlace(toObject, sl, b + 14);
      rotateInPlace(toObject, sl, b + 17);
    }
    this.holdFraction();
    this.laid[0] = fraction[0]!;
    this.lay(this.maps, 0);
    return true;
  }

  /** Sets fraction[0] to this frame's amount, held within the limit, at the guard's share. */
  private holdFraction(): void {
    let f = this.amount[0]!;
    const limit = this.limit[0]!;
    if (f > limit) f = limit;
    else if (f < -limit) f = -limit;
    fraction[0] = f * this.share[0]!;
  }

  /** Writes the slices' maps at this frame's amount (held within the limit) to `out` at `offset`. */
  layerMaps(out: Float64Array, offset: number): void {
    this.holdFraction();
    if (fraction[0] === this.laid[0]!) {
      for (let n = 0; n < LAYER_MAPS; n++) out[offset + n] = this.maps[n]!;
      return;
    }
    // Another fraction (the guard's turn back): laid again, the frame's own kept.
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
   * S⁻¹ R⁻¹ F·chordᶠ + centre; the layout holds the turn's axis and the directions already turned
   * by R⁻¹ F. Its map (lattice-guard.ts) is K's columns across, less the identity, and its
   * corner's displacement.
   */
  private lay(out: Float64Array, offset: number): void {
    const f = fraction[0]!;
    const sx = this.scale[0]!, sy = this.scale[1]!, sz = this.scale[2]!;
    const a = this.layerAxis, p = (a + 1) % 3, q = (a + 2) % 3;
    const ep = this.extentP, eq = this.extentQ;
    const cx = this.center.x, cy = this.center.y, cz = this.center.z;
    const sl = this.slices;
    for (let k = 0, b = 0; k < 4; k++, b += SLICE) {
      const slice = this.backwards ? 3 - this.order[k]! : this.order[k]!;
      const o = offset + 9 * slice;
      if (f === 0) {
        for (let n = 0; n < 9; n++) out[o + n] = 0;
        continue;
      }
      // turnᶠ: the same axis, f times the angle.
      const half = f * sl[b + 3]!, sin = Math.sin(half);
      const x = sl[b]! * sin, y = sl[b + 1]! * sin, z = sl[b + 2]! * sin, w = Math.cos(half);
      // The rest direction turned towards the chord by f of the angle between (slerp).
      const angle = sl[b + 10]!, sinAngle = sl[b + 11]!;
      let ux: number, uy: number, uz: number;
      if (f === 1) {
        ux = sl[b + 17]!;
        uy = sl[b + 18]!;
        uz = sl[b + 19]!;
      } else if (sinAngle > 1e-6) {
        const u = Math.sin((1 - f) * angle) / sinAngle, v = Math.sin(f * angle) / sinAngle;
        ux = u * sl[b + 14]! + v * sl[b + 17]!;
        uy = u * sl[b + 15]! + v * sl[b + 18]!;
        uz = u * sl[b + 16]! + v * sl[b + 19]!;
      } else if (angle < 1) {
        ux = sl[b + 14]!;
        uy = sl[b + 15]!;
        uz = sl[b + 16]!;
      } else {
        // Half a turn: about any axis across, chosen in the world, then turned to the object frame.
        restDirection.fromArray(sl, b + 4);
        chord.fromArray(sl, b + 7);
        quaternionFromUnitVectors(chordTurn, restDirection, chord);
        scaleTurn(chordTurn);
        chord.copy(restDirection).applyQuaternion(chordTurn).applyQuaternion(toObject.fromArray(this.rotation));
        ux = chord.x;
        uy = chord.y;
        uz = chord.z;
      }
      const length = sl[b + 13]! + f * (sl[b + 12]! - sl[b + 13]!);
      const tx = (ux * length) / sx + cx, ty = (uy * length) / sy + cy, tz = (uz * length) / sz + cz;
      // K = S⁻¹ M S, M the turn's rotation matrix (row r, column c: m_rc · s_c / s_r).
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
