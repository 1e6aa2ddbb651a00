// paper §4.2.2 and §5.1.3 Motion Path: moves the object along a 3D spline by mapping progress to a
// point on it, plus Path Offset; Is Rotate To Path turns the Align Axis onto the path's tangent.
// On a group ("individually or as groups", §4.2) the group moves as a whole: its centre follows
// the path, each member keeps its place around the centre, turned with the group.
// The object's own Align Axis (after its base rotation) follows the path's rotation-minimising
// frame, keeping the roll the object had at rest. It also records the motion context (position, velocity, tangent, progress) for later phases.
import { Matrix4, Quaternion, Vector3 } from 'three';
import { z } from 'zod/mini';
import { referenceNormal, type BakedPath } from '../../path';
import { samplePathAndFrameAt, samplePathAt } from '../../path-sampling';
import { AXES, id, vec3 } from '../../schema-parts';
import { axisVector } from '../geometry';
import { AXIS_OPTIONS } from '../options';
import { defineAction, HOLD_END } from '../types';

const params = z.object({
  pathId: id,
  pathOffset: z._default(vec3, [0, 0, 0]),
  rotateToPath: z._default(z.boolean(), false),
  alignAxis: z._default(z.enum(AXES), '+X'),
});

interface PreparedMotionPath {
  path: BakedPath | null;
  offset: Vector3;
  rotateToPath: boolean;
  /**
   * The inverse of the object's rest frame: its Align Axis in the world (after its base rotation)
   * as +X, the normal nearest up as +Y. path frame · this takes the rest axis onto the tangent.
   */
  restInverse: Quaternion;
  /** Where a group's member sits from the group's centre; null for a track on one object. */
  groupOffset: Vector3 | null;
}

const IDENTITY = new Quaternion();
const memberOffset = new Vector3();
/** Above any clip's end (a scene lasts at most an hour): a playing clip's precedence starts here. */
const PLAYING = 1e7;

function restFrameInverse(alignAxis: Vector3, base: Quaternion): Quaternion {
  const axis = alignAxis.clone().applyQuaternion(base).normalize();
  const normal = referenceNormal(axis, new Vector3());
  const binormal = new Vector3().crossVectors(axis, normal);
  return new Quaternion().setFromRotationMatrix(new Matrix4().makeBasis(axis, normal, binormal)).invert();
}

export const motionPathAction = defineAction({
  type: 'motionPath',
  label: 'Motion Path',
  phase: 'position',
  hold: HOLD_END,
  usesProgressRate: true,
  params,
  fields: [
    { key: 'pathId', label: 'Path', kind: 'path' },
    { key: 'pathOffset', label: 'Path Offset', kind: 'vec3' },
    { key: 'rotateToPath', label: 'Is Rotate To Path', kind: 'checkbox' },
    { key: 'alignAxis', label: 'Align Axis', kind: 'select', options: AXIS_OPTIONS, when: (p) => p.rotateToPath === true },
  ],
  prepare(p, target): PreparedMotionPath {
    return {
      path: target.path(p.pathId),
      offset: new Vector3(...p.pathOffset),
      rotateToPath: p.rotateToPath,
      // A group turns as one body: its rest frame is the world's, whatever each member's own rotation.
      restInverse: restFrameInverse(axisVector(p.alignAxis, new Vector3()), target.groupOffset ? IDENTITY : target.rotation),
      groupOffset: target.groupOffset,
    };
  },
  apply(prepared, sample, frame) {
    const progress = sample.progress;
    const { path } = prepared;
    const motion = frame.motion;
    // Among several motion path tracks of one object: a clip that is playing beats one holding its
    // end; of two playing, the one that started last; of two holding, the one that ended last; on
    // a tie, the later track.
    const precedence = sample.localRate !== 0 ? PLAYING + sample.start : sample.end;
    if (!path || precedence < motion.placedBy) return;
    motion.placedBy = precedence;
    motion.path = path;
    motion.progress = progress;
    motion.curve = sample.curve;
    motion.local = sample.local;
    if (prepared.rotateToPath) {
      samplePathAndFrameAt(path, sample, motion.position, motion.tangent, frame.align);
      frame.align.multiply(prepared.restInverse);
    } else {
      samplePathAt(path, sample, motion.position, motion.tangent);
      frame.align.copy(IDENTITY);
    }
    // d position / dt = path length · d progress / dt, along the tangent (the baked path is
    // parametrised by arc length).
    // Field by field: three's multiplyScalar takes a double, boxed when V8 does not inline it.
    const speed = path.length * sample.progressRate;
    const { velocity, tangent } = motion;
    velocity.x = tangent.x * speed;
    velocity.y = tangent.y * speed;
    velocity.z = tangent.z * speed;
    motion.position.add(prepared.offset);
    if (prepared.groupOffset) motion.position.add(memberOffset.copy(prepared.groupOffset).applyQuaternion(frame.align));
    const pose = frame.pose;
    pose.position.copy(motion.position);
    pose.trail.direction.copy(motion.tangent).negate();
  },
});
