// Turns a SceneDoc into flat, pre-resolved data for per-frame evaluation: clusters resolved,
// curves packed, paths baked, targets as indices, and one reusable Pose per object.
// Compiled once per document object (documents are immutable; an edit makes a new one).
import { Euler, Quaternion, Vector3 } from 'three';
import { trackCluster } from './cluster';
import { easedCurvePoints, packCurve, type PackedCurve } from './curve';
import { LATTICE_FLOATS, type LatticeBox } from './ffd';
import modelCatalog from './model-catalog.json';
import { objectBox } from './model-box';
import { bakePath, type BakedPath } from './path';
import { prepareBend, prepareScale } from './actions';
import { LatticeAccumulator, type DirectionalRamp, type SeparableRamp } from './lattice-accumulator';
import type { ScheduleCursor, ClipTiming } from './schedule';
import type { ActionType, BendParams, Clip, MotionPath, MotionPathParams, ScaleParams, SceneDoc } from './schema';

export interface Pose {
  objectId: string;
  position: Vector3;
  quaternion: Quaternion;
  scale: Vector3;
  /** 64 control-point offsets from the rest lattice, xyz each (model space). */
  lattice: Float32Array;
  /** Motion trail state for staging: direction opposite to the motion, and length (0 = none). */
  trail: { direction: Vector3; length: number };
}

export interface CompiledClip extends ClipTiming {
  curve: PackedCurve;
  params: Clip['params'];
  /** Baked path of a motion path clip. */
  path: BakedPath | null;
  /** Lattice displacement ramps of a scale or bend clip, one per target (in track.targets order). */
  separable: SeparableRamp[] | null;
  directional: DirectionalRamp[] | null;
}

export interface CompiledTrack {
  action: ActionType;
  targets: Int32Array;
  clips: CompiledClip[];
  cursor: ScheduleCursor;
}

export interface CompiledObject {
  box: LatticeBox;
  basePosition: Vector3;
  baseQuaternion: Quaternion;
  baseScale: Vector3;
}

/** Per-object accumulators of one evaluation, kept so a frame allocates nothing. */
export interface PoseScratch {
  /** paper §4.2.2 Is Rotate To Path: the rotation aligning the object's axis to the path. */
  align: Quaternion[];
  /** Rotate clips, composed in track order, applied in the object's own frame. */
  spin: Quaternion[];
  lattice: LatticeAccumulator[];
}

export interface CompiledScene {
  objects: CompiledObject[];
  tracks: CompiledTrack[];
  poses: Pose[];
  scratch: PoseScratch;
}

export function modelBox(model: string): LatticeBox {
  const entry = (modelCatalog as Record<string, { min: number[]; max: number[] } | undefined>)[model];
  if (!entry) throw new Error(`unknown model "${model}"`);
  return { min: entry.min as unknown as LatticeBox['min'], max: entry.max as unknown as LatticeBox['max'] };
}

const DEG = Math.PI / 180;

// Documents are immutable and an edit keeps the objects it does not touch, so a path object
// that survives an edit (a drag, say) keeps its baked samples.
const bakedPaths = new WeakMap<MotionPath, BakedPath>();
function bakedPathOf(path: MotionPath): BakedPath {
  let baked = bakedPaths.get(path);
  if (!baked) bakedPaths.set(path, (baked = bakePath(path)));
  return baked;
}

export function compileScene(doc: SceneDoc): CompiledScene {
  const objectIndex = new Map(doc.objects.map((o, i) => [o.id, i]));
  const groups = new Map(doc.groups.map((g) => [g.id, g.members]));
  const paths = new Map(doc.paths.map((p) => [p.id, p]));
  const pathFor = (id: string) => {
    const source = paths.get(id);
    return source ? bakedPathOf(source) : null;
  };

  const objects = doc.objects.map((o) => ({
    box: objectBox(o),
    basePosition: new Vector3(...o.position),
    baseQuaternion: new Quaternion().setFromEuler(new Euler(o.rotation[0] * DEG, o.rotation[1] * DEG, o.rotation[2] * DEG, 'XYZ')),
    baseScale: new Vector3(...o.scale),
  }));

  const tracks: CompiledTrack[] = [];
  for (const track of doc.tracks) {
    if (track.muted || track.clips.length === 0) continue;
    const memberIds = track.target.kind === 'object' ? [track.target.id] : (groups.get(track.target.id) ?? []);
    const targets = Int32Array.from(memberIds.map((id) => objectIndex.get(id) ?? -1).filter((i) => i >= 0));
    if (targets.length === 0) continue;
    const cluster = trackCluster(doc, track);
    const clips = [...track.clips]
      .sort((a, b) => a.start - b.start)
      .map((clip): CompiledClip => ({
        start: clip.start,
        duration: clip.duration,
        reverse: clip.direction === 'reverse',
        curve: packCurve(cluster.custom ? cluster.curve : easedCurvePoints(cluster.curve, clip.easing)),
        params: clip.params,
        path: cluster.action === 'motionPath' ? pathFor((clip.params as MotionPathParams).pathId) : null,
        separable: cluster.action === 'scale' ? Array.from(targets, (o) => prepareScale(objects[o]!.box, clip.params as ScaleParams)) : null,
        directional: cluster.action === 'bend' ? Array.from(targets, (o) => prepareBend(objects[o]!.box, clip.params as BendParams)) : null,
      }));
    tracks.push({ action: cluster.action, targets, clips, cursor: { index: 0 } });
  }

  const poses = doc.objects.map((o) => ({
    objectId: o.id,
    position: new Vector3(),
    quaternion: new Quaternion(),
    scale: new Vector3(1, 1, 1),
    lattice: new Float32Array(LATTICE_FLOATS),
    trail: { direction: new Vector3(), length: 0 },
  }));
  const scaleTracks = new Int32Array(doc.objects.length);
  const bendTracks = new Int32Array(doc.objects.length);
  for (const track of tracks) {
    const counts = track.action === 'scale' ? scaleTracks : track.action === 'bend' ? bendTracks : null;
    if (counts) for (const o of track.targets) counts[o]!++;
  }
  const scratch = {
    align: doc.objects.map(() => new Quaternion()),
    spin: doc.objects.map(() => new Quaternion()),
    lattice: doc.objects.map((_, o) => new LatticeAccumulator(scaleTracks[o]!, bendTracks[o]!)),
  };
  return { objects, tracks, poses, scratch };
}
