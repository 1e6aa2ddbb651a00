// evaluate(doc, t): every object's pose at time t. Pure and deterministic: the same document and
// time give the same poses. The returned poses are reused buffers, valid until the next call for
// the same document; the per-frame loop allocates nothing.
import { applyMotionPath, applyRotate } from './actions';
import { compileScene, type CompiledScene, type Pose } from './compile';
import { evaluateCurve } from './curve';
import { sampleSchedule, type ScheduleSample } from './schedule';
import type { MotionPathParams, RotateParams, SceneDoc } from './schema';

const compiled = new WeakMap<SceneDoc, CompiledScene>();
const sample: ScheduleSample = { clip: 0, local: 0 };

export function compiledSceneOf(doc: SceneDoc): CompiledScene {
  let scene = compiled.get(doc);
  if (!scene) compiled.set(doc, (scene = compileScene(doc)));
  return scene;
}

export function evaluate(doc: SceneDoc, t: number): readonly Pose[] {
  const scene = compiledSceneOf(doc);
  const { objects, poses, tracks, scratch } = scene;
  for (let o = 0; o < poses.length; o++) {
    const pose = poses[o]!;
    const object = objects[o]!;
    pose.position.copy(object.basePosition);
    pose.scale.copy(object.baseScale);
    pose.trail.direction.set(0, 0, 0);
    pose.trail.length = 0;
    scratch.align[o]!.identity();
    scratch.spin[o]!.identity();
  }
  for (let k = 0; k < tracks.length; k++) {
    const track = tracks[k]!;
    if (!sampleSchedule(track.clips, t, track.cursor, sample)) continue;
    const clip = track.clips[sample.clip]!;
    const progress = evaluateCurve(clip.curve, sample.local);
    for (let n = 0; n < track.targets.length; n++) {
      const o = track.targets[n]!;
      const pose = poses[o]!;
      switch (track.action) {
        case 'motionPath':
          if (clip.path) applyMotionPath(clip.path, clip.params as MotionPathParams, progress, pose, scratch.align[o]!);
          break;
        case 'rotate':
          applyRotate(clip.params as RotateParams, progress, scratch.spin[o]!);
          break;
        case 'scale':
          scratch.lattice[o]!.addSeparable(clip.separable![n]!, progress);
          break;
        case 'bend':
          scratch.lattice[o]!.addDirectional(clip.directional![n]!, progress);
          break;
      }
    }
  }
  for (let o = 0; o < poses.length; o++) {
    // world rotation = path alignment · base rotation · rotate clips (in the object's own frame)
    scratch.lattice[o]!.write(poses[o]!.lattice);
    poses[o]!.quaternion.copy(scratch.align[o]!).multiply(objects[o]!.baseQuaternion).multiply(scratch.spin[o]!);
  }
  return poses;
}
