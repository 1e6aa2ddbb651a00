// paper §5.1.3 Rotate: linear interpolation from Start Rotation to End Rotation by progress,
// applied in the object's own frame on top of its base rotation (and any path alignment).
import { Euler, Quaternion } from 'three';
import { z } from 'zod/mini';
import { rangedVec3, type Vec3 } from '../../schema-parts';
import { defineAction, HOLD_END } from '../types';

const DEG = Math.PI / 180;
const euler = new Euler();
const turn = new Quaternion();

const params = z.object({
  startRotation: z._default(rangedVec3(-3600, 3600), [0, 0, 0]),
  endRotation: z._default(rangedVec3(-3600, 3600), [0, 360, 0]),
});

interface PreparedRotate {
  /** Start Rotation then End Rotation (degrees, xyz), in the prepared object's own array. */
  angles: Float64Array;
  /** The one axis turned about (a turntable, a roll), or -1 when several are. */
  singleAxis: -1 | 0 | 1 | 2;
}

// The turn's components, handed to three through `fromArray`: its `set` takes doubles as arguments,
// which are boxed (an allocation per call) whenever V8 does not inline it.
const turnComponents = new Float64Array(4);
const eulerAngles: [number, number, number, 'XYZ'] = [0.5, 0.5, 0.5, 'XYZ'];

/** Composes the rotation at `at.progress` onto `spin`. Allocation-free. */
export function composeRotation(r: PreparedRotate, at: { readonly progress: number }, spin: Quaternion): void {
  const angles = r.angles;
  const progress = at.progress;
  if (r.singleAxis !== -1) {
    // One half-angle sine and cosine instead of an Euler conversion's six.
    const a = r.singleAxis;
    const half = (angles[a]! + (angles[3 + a]! - angles[a]!) * progress) * DEG * 0.5;
    const sin = Math.sin(half);
    turnComponents[0] = a === 0 ? sin : 0;
    turnComponents[1] = a === 1 ? sin : 0;
    turnComponents[2] = a === 2 ? sin : 0;
    turnComponents[3] = Math.cos(half);
    spin.multiply(turn.fromArray(turnComponents));
    return;
  }
  eulerAngles[0] = (angles[0]! + (angles[3]! - angles[0]!) * progress) * DEG;
  eulerAngles[1] = (angles[1]! + (angles[4]! - angles[1]!) * progress) * DEG;
  eulerAngles[2] = (angles[2]! + (angles[5]! - angles[2]!) * progress) * DEG;
  spin.multiply(turn.setFromEuler(euler.fromArray(eulerAngles)));
}

export function prepareRotate(p: { startRotation: Vec3; endRotation: Vec3 }): PreparedRotate {
  const still = (a: 0 | 1 | 2) => p.startRotation[a] === 0 && p.endRotation[a] === 0;
  const singleAxis = still(1) && still(2) ? 0 : still(0) && still(2) ? 1 : still(0) && still(1) ? 2 : -1;
  return { angles: Float64Array.of(...p.startRotation, ...p.endRotation), singleAxis };
}

export const rotateAction = defineAction({
  type: 'rotate',
  label: 'Rotate',
  phase: 'orientation',
  hold: HOLD_END,
  params,
  fields: [
    { key: 'startRotation', label: 'Start Rotation', kind: 'vec3', unit: '°' },
    { key: 'endRotation', label: 'End Rotation', kind: 'vec3', unit: '°' },
  ],
  prepare: prepareRotate,
  apply(prepared, sample, frame) {
    composeRotation(prepared, sample, frame.spin);
  },
});
