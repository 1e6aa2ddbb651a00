// evaluate(doc, t): every object's pose at time t. Pure and deterministic: the same document and
// time give the same poses (velocities come from the curves' derivatives at t, never from an
// earlier frame). The returned poses are reused buffers, valid until the next call for the same
// document; the per-frame loop allocates nothing.
//
// Phases (registry/types.ts): position (motion paths) and orientation (rotate) write each
// object's motion context; then the lattice writers, which may read it.
import { bakedPathOf, compileScene, type CompiledClip, type CompiledScene, type Pose } from './compile';
import { sampleCurveIn } from './curve';
import type { TrackSample } from './registry/types';
import { sampleSchedule, TIMING_STRIDE } from './schedule';
import { trackCluster } from './cluster';
import { effectModule } from './registry';
import type { Clip, CurvePoint, SceneDoc, Track } from './schema';

const compiled = new WeakMap<SceneDoc, CompiledScene>();
/** The scene asked for last (after an undo, the older one): the next document is most often an edit of it, and reuses its tracks. */
let lastCompiled: CompiledScene | null = null;
const sample: TrackSample = { progress: 0.5, progressRate: 0.5, clip: 0, local: 0.5, localRate: 0.5, start: 0.5, end: 0.5, curve: new Float64Array(8) };

export function compiledSceneOf(doc: SceneDoc): CompiledScene {
  let scene = compiled.get(doc);
  if (!scene) compiled.set(doc, (scene = compileScene(doc, lastCompiled?.memos)));
  return (lastCompiled = scene);
}

/**
 * A clip's Animation curve as it runs: its Effect's rule, and rewrites by other tracks' Effects
 * (the pauses squash clips add to a motion path). For the inspector's Animation Curve plot.
 */
export function clipCurve(doc: SceneDoc, track: Track, clip: Clip): readonly CurvePoint[] {
  const compiled = compiledSceneOf(doc).curves.get(clip.id);
  if (compiled) return compiled;
  // A muted track is not compiled: its own rule alone.
  const cluster = trackCluster(doc, track);
  if (cluster.custom) return cluster.curve;
  const siblings = [...track.clips].sort((a, b) => a.start - b.start);
  const pathOf = (id: unknown) => {
    const path = doc.paths.find((p) => p.id === id);
    return path ? bakedPathOf(path) : null;
  };
  return effectModule(track.stylization).curve({ points: cluster.curve, clip, siblings, index: siblings.indexOf(clip), pathOf });
}

/** Prepares a clip the first time it acts, into its slots (one per target). */
function prepareClip(prepared: unknown[], slot: number, clip: CompiledClip): void {
  clip.prepare().forEach((value, n) => (prepared[slot + n] = value));
}

export function evaluate(doc: SceneDoc, t: number): readonly Pose[] {
  const scene = compiledSceneOf(doc);
  const { objects, frames, tracks, poses, timings, curveData, curveBounds, clipCurves, prepared, targetList } = scene;
  for (let o = 0; o < frames.length; o++) {
    const frame = frames[o]!;
    const object = objects[o]!;
    const motion = frame.motion;
    frame.pose.position.copy(object.basePosition);
    frame.pose.trail.direction.set(0, 0, 0);
    frame.pose.trail.length = 0;
    frame.pose.trail.appearance = null;
    motion.position.copy(object.basePosition);
    motion.velocity.set(0, 0, 0);
    motion.tangent.set(0, 0, 0);
    motion.path = null;
    motion.progress = 0;
    motion.placedBy = -Infinity;
    motion.curve = null;
    motion.local = 0;
    frame.align.identity();
    frame.spin.identity();
  }
  for (let k = 0; k < tracks.length; k++) {
    const track = tracks[k]!;
    if (!sampleSchedule(timings, t, track, sample, track.action.hold)) continue;
    const at = track.first + sample.clip;
    sample.start = timings[at * TIMING_STRIDE]!;
    sample.end = sample.start + timings[at * TIMING_STRIDE + 1]!;
    sample.curve = clipCurves[at]!;
    sampleCurveIn(curveData, curveBounds[2 * at]!, curveBounds[2 * at + 1]!, sample, track.action.usesProgressRate === true && sample.localRate !== 0);
    sample.progressRate *= sample.localRate;
    const count = track.targetCount, first = track.targetStart;
    const slot = track.preparedBase + sample.clip * count;
    if (prepared[slot] === undefined) prepareClip(prepared, slot, track.clips[sample.clip]!);
    for (let n = 0; n < count; n++) {
      track.action.apply(prepared[slot + n], sample, frames[targetList[first + n]!]!);
    }
  }
  for (let o = 0; o < frames.length; o++) {
    const frame = frames[o]!;
    frame.lattice.write(frame.pose.lattice);
    // world rotation = path alignment · base rotation · rotate clips (in the object's own frame)
    frame.pose.quaternion.copy(frame.align).multiply(objects[o]!.baseQuaternion).multiply(frame.spin);
  }
  return poses;
}
