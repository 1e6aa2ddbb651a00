// paper §5.1.3 Arc Deformation, Figure 4b: "deforms the object along a motion path at progress.
// Anchor points along an object's Align Axis are projected to corresponding points on the path.
// The vertices of the FFD are then rotated accordingly." The lattice's four slices across the
// Align Axis are the anchors: each is placed on the path at the arc length its distance from the
// object's centre gives (beyond an end, along the end's tangent), and turned by the rotation from
// the path's tangent at the object to the tangent at the anchor. Its progress is the motion
// path's (the motion context), as the Arc's Animation node takes the motion path's time (Figure
// 6); the clip's own curve fades the deformation in and out.
import { Quaternion, Vector3 } from 'three';
import { z } from 'zod';
import { LATTICE_FLOATS, LATTICE_POINTS, restCoordinate, type LatticeBox } from '../../ffd';
import type { LatticeWriter } from '../../lattice-accumulator';
import { samplePathAt } from '../../path';
import { quaternionFromUnitVectors } from '../../unboxed';
import { AXES } from '../../schema-parts';
import { axisVector } from '../geometry';
import { AXIS_OPTIONS } from '../options';
import { defineAction, type ObjectFrame } from '../types';

const params = z.object({ alignAxis: z.enum(AXES).default('+X') });

const world = new Quaternion();
const inverse = new Quaternion();
const turn = new Quaternion();
const here = new Vector3(), hereTangent = new Vector3();
const there = new Vector3(), thereTangent = new Vector3();
const offset = new Vector3();
const shift = new Vector3();
const anchor = { progress: 0.5 };

export class ArcWriter implements LatticeWriter {
  /** This frame's amount, [0]: a typed array, whose stores never box a double (a field's may). */
  readonly amount = new Float64Array(1);
  /** This frame's displacement of each control point, xyz. */
  readonly displacement = new Float64Array(LATTICE_FLOATS);
  private readonly axisIndex: number;
  private readonly sign: number;
  private readonly center: Vector3;
  /** Each slice's distance from the centre along the Align Axis (model units, signed by the axis). */
  private readonly along = new Float64Array(4);
  /** Each control point's slice, rest position, and offset across the axis from the centre line. */
  private readonly slice = new Uint8Array(LATTICE_POINTS);
  private readonly rest = new Float64Array(LATTICE_FLOATS);
  private readonly across = new Float64Array(LATTICE_FLOATS);

  constructor(box: LatticeBox, alignAxis: (typeof AXES)[number]) {
    const axis = axisVector(alignAxis, new Vector3());
    const a = (this.axisIndex = 'XYZ'.indexOf(alignAxis[1]!));
    this.sign = alignAxis[0] === '-' ? -1 : 1;
    this.center = new Vector3((box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2);
    for (let q = 0; q < 4; q++) this.along[q] = (restCoordinate(box, q * (a === 0 ? 1 : a === 1 ? 4 : 16), a) - this.center.getComponent(a)) * this.sign;
    const v = new Vector3();
    for (let p = 0; p < LATTICE_POINTS; p++) {
      this.slice[p] = a === 0 ? p % 4 : a === 1 ? Math.floor(p / 4) % 4 : Math.floor(p / 16);
      v.set(restCoordinate(box, p, 0), restCoordinate(box, p, 1), restCoordinate(box, p, 2));
      v.toArray(this.rest, 3 * p);
      v.sub(this.center);
      v.addScaledVector(axis, -v.dot(axis));
      v.toArray(this.across, 3 * p);
    }
  }

  /** Computes this frame's displacements from the object's motion context; false without a path. */
  bend(frame: ObjectFrame): boolean {
    const { path } = frame.motion;
    if (!path || path.length < 1e-9) return false;
    const scale = frame.baseScale;
    world.copy(frame.align).multiply(frame.baseQuaternion).multiply(frame.spin);
    inverse.copy(world).invert();
    samplePathAt(path, frame.motion, here, hereTangent);
    const axisScale = this.axisIndex === 0 ? scale.x : this.axisIndex === 1 ? scale.y : scale.z;
    for (let q = 0; q < 4; q++) {
      // The anchor: this slice's distance from the centre along the Align Axis, in world units.
      const u = frame.motion.progress + (this.along[q]! * axisScale) / path.length;
      anchor.progress = u < 0 ? 0 : u > 1 ? 1 : u;
      samplePathAt(path, anchor, there, thereTangent);
      const beyond = (u - anchor.progress) * path.length;
      there.x += thereTangent.x * beyond;
      there.y += thereTangent.y * beyond;
      there.z += thereTangent.z * beyond;
      // Object frame: S⁻¹ R⁻¹ (anchor − here + T R S w), T the turn from here's tangent to the anchor's.
      quaternionFromUnitVectors(turn, hereTangent, thereTangent).premultiply(inverse).multiply(world);
      shift.copy(there).sub(here).applyQuaternion(inverse).divide(scale).add(this.center);
      for (let p = 0, w = 0; p < LATTICE_POINTS; p++, w += 3) {
        if (this.slice[p] !== q) continue;
        offset.x = this.across[w]! * scale.x;
        offset.y = this.across[w + 1]! * scale.y;
        offset.z = this.across[w + 2]! * scale.z;
        offset.applyQuaternion(turn).divide(scale).add(shift);
        this.displacement[w] = offset.x - this.rest[w]!;
        this.displacement[w + 1] = offset.y - this.rest[w + 1]!;
        this.displacement[w + 2] = offset.z - this.rest[w + 2]!;
      }
    }
    return true;
  }

  addTo(lattice: Float64Array): void {
    const k = this.amount[0]!;
    for (let i = 0; i < LATTICE_FLOATS; i++) lattice[i] = lattice[i]! + k * this.displacement[i]!;
  }
}

export const arcAction = defineAction({
  type: 'arc',
  label: 'Arc Deformation',
  phase: 'lattice',
  // Outside its clips the object keeps its own shape.
  hold: { after: 'rest' },
  params,
  fields: [{ key: 'alignAxis', label: 'Align Axis', kind: 'select', options: AXIS_OPTIONS }],
  help: 'Needs a motion path clip of the same object over it. Set the motion path’s Is Rotate To Path with the same Align Axis so the object faces along the path.',
  prepare: (p, target) => new ArcWriter(target.box, p.alignAxis),
  apply(writer, sample, frame) {
    if (sample.progress === 0 || !writer.bend(frame)) return;
    writer.amount[0] = sample.progress;
    frame.lattice.addWriter(writer);
  },
});
