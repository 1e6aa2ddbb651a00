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
import { samplePath } from '../../path';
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

export class ArcWriter implements LatticeWriter {
  amount = 0;
  /** This frame's displacement of each control point, xyz. */
  readonly displacement = new Float64Array(LATTICE_FLOATS);
  private readonly axis: Vector3;
  private readonly axisIndex: number;
  private readonly sign: number;
  private readonly center: Vector3;

  constructor(private readonly box: LatticeBox, alignAxis: (typeof AXES)[number]) {
    this.axis = axisVector(alignAxis, new Vector3());
    this.axisIndex = 'XYZ'.indexOf(alignAxis[1]!);
    this.sign = alignAxis[0] === '-' ? -1 : 1;
    this.center = new Vector3((box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2);
  }

  /** Computes this frame's displacements from the object's motion context; false without a path. */
  bend(frame: ObjectFrame): boolean {
    const { path, progress } = frame.motion;
    if (!path || path.length < 1e-9) return false;
    const scale = frame.baseScale;
    world.copy(frame.align).multiply(frame.baseQuaternion).multiply(frame.spin);
    inverse.copy(world).invert();
    samplePath(path, progress, here, hereTangent);
    const a = this.axisIndex;
    const axisScale = scale.getComponent(a);
    for (let slice = 0; slice < 4; slice++) {
      // The anchor: this slice's distance from the centre along the Align Axis, in world units.
      const along = (restCoordinate(this.box, slice * (a === 0 ? 1 : a === 1 ? 4 : 16), a) - this.center.getComponent(a)) * this.sign;
      const u = progress + (along * axisScale) / path.length;
      const clamped = u < 0 ? 0 : u > 1 ? 1 : u;
      samplePath(path, clamped, there, thereTangent);
      there.addScaledVector(thereTangent, (u - clamped) * path.length);
      turn.setFromUnitVectors(hereTangent, thereTangent);
      for (let p = 0; p < LATTICE_POINTS; p++) {
        const index = a === 0 ? p % 4 : a === 1 ? Math.floor(p / 4) % 4 : Math.floor(p / 16);
        if (index !== slice) continue;
        // The point's offset across the axis, in world space, turned to the anchor's tangent.
        const rx = restCoordinate(this.box, p, 0), ry = restCoordinate(this.box, p, 1), rz = restCoordinate(this.box, p, 2);
        offset.set(rx - this.center.x, ry - this.center.y, rz - this.center.z);
        offset.addScaledVector(this.axis, -offset.dot(this.axis));
        offset.multiply(scale).applyQuaternion(world).applyQuaternion(turn);
        // Back into the object's frame, relative to its centre: S⁻¹ R⁻¹ (anchor − here + offset).
        offset.add(there).sub(here).applyQuaternion(inverse).divide(scale).add(this.center);
        this.displacement[3 * p] = offset.x - rx;
        this.displacement[3 * p + 1] = offset.y - ry;
        this.displacement[3 * p + 2] = offset.z - rz;
      }
    }
    return true;
  }

  addTo(lattice: Float32Array): void {
    const k = this.amount;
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
    writer.amount = sample.progress;
    frame.lattice.addWriter(writer);
  },
});
