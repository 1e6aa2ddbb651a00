// Turns a SceneDoc into flat, pre-resolved data for per-frame evaluation: clusters resolved,
// each clip's Animation curve built by its Effect (phase 0), each clip prepared by its Action (once
// per target object, when it first acts), tracks ordered by phase, and one reusable frame per object.
// Compiled once per document object (documents are immutable; an edit makes a new one, and keeps
// the tracks it does not touch: those reuse what they compiled to, see TrackMemo).
import { Euler, Quaternion, Vector3 } from 'three';
import { runningCluster, type ResolvedCluster } from './cluster';
import { packCurve, type PackedCurve } from './curve';
import { LATTICE_FLOATS, type LatticeBox } from './ffd';
import { LatticeAccumulator } from './lattice-accumulator';
import modelCatalog from './model-catalog.json';
import { objectBox } from './model-box';
import { bakePath, type BakedPath } from './path';
import type { Pose } from './pose';
import { actionModule, actionParamsOf, effectModule, STYLIZATIONS } from './registry';
import { PHASE_ORDER, type ActionModule, type CurveSite, type ObjectFrame } from './registry/types';
import { packTimings, type ClipTiming, type PackedTimings, type ScheduleCursor } from './schedule';
import type { Clip, CurvePoint, MotionPath, SceneDoc, Track } from './schema';

export type { Pose } from './pose';

export interface CompiledClip extends ClipTiming {
  curve: PackedCurve;
  /**
   * What the Action prepares for this clip, one per target (in the track's targets order): made
   * when the clip first acts (CompiledScene.prepared). Preparing every clip up front would hold
   * the page for seconds when a scene at the clip limit opens.
   */
  prepare: () => unknown[];
}

/** A track as the frame loop runs it; its cursor says where its clips are in the scene's tables. */
export interface CompiledTrack extends ScheduleCursor {
  action: ActionModule;
  targets: Int32Array;
  clips: CompiledClip[];
  /** The slot in CompiledScene.prepared of its first clip's first target. */
  preparedBase: number;
  /** Its targets in CompiledScene.targetList: `targetCount` from `targetStart` (the frame loop reads no `targets` array). */
  targetStart: number;
  targetCount: number;
}

export interface CompiledObject {
  box: LatticeBox;
  basePosition: Vector3;
  baseQuaternion: Quaternion;
  baseScale: Vector3;
}

/**
 * What one track compiled to, kept for the next compile: an edit makes a new document but keeps
 * the tracks it does not touch, so their clusters, curves and clips are reused while everything
 * else they read (the graphs, paths, objects and groups) is the same too.
 */
export interface TrackMemo {
  inputs: Pick<SceneDoc, 'graphs' | 'paths' | 'objects' | 'groups'>;
  cluster: ResolvedCluster;
  targets: Int32Array;
  /** The clips in time order with their curves by the track's own Effect (before other tracks' rewrites). */
  sites: { clip: Clip; points: CurvePoint[] }[];
  /** The compiled clips, each made from the curve in `compiledFrom` at the same place (after the rewrites). */
  clips: CompiledClip[];
  compiledFrom: CurvePoint[][];
}

export interface CompiledScene {
  /** Each track's compile, for the next document's (compileScene's `previous`). */
  memos: WeakMap<Track, TrackMemo>;
  /** Each clip's Animation curve after phase 0 (Effects' rules and rewrites), by clip id. */
  curves: Map<string, readonly CurvePoint[]>;
  objects: CompiledObject[];
  /** In evaluation order: by phase (position, orientation, lattice, shader), then document order. */
  tracks: CompiledTrack[];
  /**
   * Every track's clips, in the order of `tracks`, laid out for the per-frame loop, which then
   * reads no clip object: their timings, their curves one after another and each clip's
   * [begin, end) in `curveData`, each clip's curve itself (for the Actions), and what the Action
   * prepared for each clip and target (undefined until the clip first acts).
   */
  timings: PackedTimings;
  curveData: Float64Array;
  curveBounds: Int32Array;
  clipCurves: PackedCurve[];
  prepared: unknown[];
  /** Every track's targets (object indices), in the order of `tracks`. */
  targetList: Int32Array;
  frames: ObjectFrame[];
  poses: Pose[];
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
/** The baked samples of a path object, cached (the viewport draws the same samples). */
export function bakedPathOf(path: MotionPath): BakedPath {
  let baked = bakedPaths.get(path);
  if (!baked) bakedPaths.set(path, (baked = bakePath(path)));
  return baked;
}

/** Whether a track's memo was made against the same graphs, paths, objects and groups as `doc` has. */
const sameInputs = (memo: TrackMemo, doc: SceneDoc) =>
  memo.inputs.graphs === doc.graphs && memo.inputs.paths === doc.paths && memo.inputs.objects === doc.objects && memo.inputs.groups === doc.groups;

/**
 * Compiles `doc`; with `previous` (the memos of the document it was edited from), the tracks it
 * kept reuse what they compiled to there.
 */
export function compileScene(doc: SceneDoc, previous?: WeakMap<Track, TrackMemo>): CompiledScene {
  const memos = new WeakMap<Track, TrackMemo>();
  const objectIndex = new Map(doc.objects.map((o, i) => [o.id, i]));
  const groups = new Map(doc.groups.map((g) => [g.id, g.members]));
  const paths = new Map(doc.paths.map((p) => [p.id, p]));
  const path = (id: string) => {
    const source = paths.get(id);
    return source ? bakedPathOf(source) : null;
  };
  const pathOf = (id: unknown) => (typeof id === 'string' ? path(id) : null);

  const objects = doc.objects.map((o) => ({
    box: objectBox(o),
    basePosition: new Vector3(...o.position),
    baseQuaternion: new Quaternion().setFromEuler(new Euler(o.rotation[0] * DEG, o.rotation[1] * DEG, o.rotation[2] * DEG, 'XYZ')),
    baseScale: new Vector3(...o.scale),
  }));

  // Phase 0: each clip's curve by its Effect's rule (a Custom Effect node uses the curve as drawn,
  // §5.3), then the Effects that rewrite other tracks' curves (squash pauses, §5.2).
  const live: { track: Track; cluster: ResolvedCluster; targets: Int32Array; sites: CurveSite[]; memo: TrackMemo }[] = [];
  const inputs = { graphs: doc.graphs, paths: doc.paths, objects: doc.objects, groups: doc.groups };
  for (const track of doc.tracks) {
    if (track.muted || track.clips.length === 0) continue;
    const kept = previous?.get(track);
    if (kept && sameInputs(kept, doc)) {
      memos.set(track, kept);
      const { cluster, targets } = kept;
      live.push({ track, cluster, targets, sites: kept.sites.map(({ clip, points }) => ({ track, action: cluster.action, clip, points })), memo: kept });
      continue;
    }
    const memberIds = track.target.kind === 'object' ? [track.target.id] : (groups.get(track.target.id) ?? []);
    const targets = Int32Array.from(memberIds.map((id) => objectIndex.get(id) ?? -1).filter((i) => i >= 0));
    if (targets.length === 0) continue;
    // An incomplete cluster runs nothing (its clips are drawn inactive, requirements.ts).
    const cluster = runningCluster(doc, track);
    if (!cluster) continue;
    const effect = effectModule(track.stylization);
    const siblings = [...track.clips].sort((a, b) => a.start - b.start);
    const sites = siblings.map((clip, index): CurveSite => ({
      track,
      action: cluster.action,
      clip,
      points: sortedPoints(cluster.custom ? cluster.curve : effect.curve({ points: cluster.curve, clip, siblings, index, pathOf })),
    }));
    const memo: TrackMemo = { inputs, cluster, targets, sites: sites.map(({ clip, points }) => ({ clip, points })), clips: [], compiledFrom: [] };
    memos.set(track, memo);
    live.push({ track, cluster, targets, sites, memo });
  }
  const allSites = live.flatMap((l) => l.sites);
  for (const stylization of STYLIZATIONS) {
    const effect = effectModule(stylization);
    if (!effect.rewriteCurves) continue;
    const mine = allSites.filter((site) => site.track.stylization === stylization);
    if (mine.length) effect.rewriteCurves(mine, allSites);
  }

  const tracks: CompiledTrack[] = live.map(({ track, cluster, targets, sites, memo }) => {
    const action = actionModule(cluster.action);
    let groupOffsets: Vector3[] | null | undefined;
    const clips = sites.map(({ clip, points }, n): CompiledClip => {
      // A kept clip whose curve the rewrites left as it was is the same compiled clip.
      if (memo.compiledFrom[n] === points) return memo.clips[n]!;
      groupOffsets ??= track.target.kind === 'group' ? offsetsFromCentre(Array.from(targets, (o) => objects[o]!.basePosition)) : null;
      const offsets = groupOffsets;
      memo.compiledFrom[n] = points;
      return (memo.clips[n] = {
        start: clip.start,
        duration: clip.duration,
        reverse: clip.direction === 'reverse',
        curve: packCurve(points),
        prepare: () => {
          const params = actionParamsOf(track.stylization, cluster.action, clip.params);
          return Array.from(targets, (o, t) => action.prepare(params, { box: objects[o]!.box, rotation: objects[o]!.baseQuaternion, groupOffset: offsets?.[t] ?? null, path }));
        },
      });
    });
    return { action, targets, clips, first: 0, count: clips.length, index: 0, preparedBase: 0, targetStart: 0, targetCount: targets.length };
  });
  // A stable sort: within a phase, document order (Rotate clips compose in track order).
  tracks.sort((a, b) => PHASE_ORDER[a.action.phase] - PHASE_ORDER[b.action.phase]);
  const packed = packClips(tracks);

  const poses: Pose[] = doc.objects.map((o, i) => ({
    objectId: o.id,
    position: new Vector3(),
    quaternion: new Quaternion(),
    // No Action scales the object itself (Scale clips deform its lattice): its own scale throughout.
    scale: objects[i]!.baseScale.clone(),
    lattice: new Float64Array(LATTICE_FLOATS),
    trail: { direction: new Vector3(), length: 0.5, appearance: null }, // length a fraction, so a double field; evaluate sets it
  }));
  const latticeTracks = new Int32Array(doc.objects.length);
  for (const track of tracks) if (track.action.phase === 'lattice') for (const o of track.targets) latticeTracks[o]!++;
  const frames = objects.map((object, o): ObjectFrame => ({
    pose: poses[o]!,
    box: object.box,
    baseQuaternion: object.baseQuaternion,
    baseScale: object.baseScale,
    // Numbers start as fractions so V8 stores the fields as doubles (evaluate resets them each frame).
    motion: { position: new Vector3(), velocity: new Vector3(), tangent: new Vector3(), path: null, progress: 0.5, placedBy: -Infinity, curve: null, local: 0.5 },
    align: new Quaternion(),
    spin: new Quaternion(),
    lattice: new LatticeAccumulator(object.box, latticeTracks[o]!),
  }));
  const curves = new Map(allSites.map((site) => [site.clip.id, site.points]));
  return { memos, curves, objects, tracks, ...packed, frames, poses };
}

/** The scene's clips laid out in evaluation order (CompiledScene.timings …); sets each track's first clip and slot. */
function packClips(tracks: CompiledTrack[]): Pick<CompiledScene, 'timings' | 'curveData' | 'curveBounds' | 'clipCurves' | 'prepared' | 'targetList'> {
  const clips = tracks.flatMap((track) => track.clips);
  const curveData = new Float64Array(clips.reduce((n, clip) => n + clip.curve.length, 0));
  const curveBounds = new Int32Array(clips.length * 2);
  const targetList = new Int32Array(tracks.reduce((n, track) => n + track.targets.length, 0));
  let first = 0, begin = 0, slots = 0, targets = 0;
  for (const track of tracks) {
    track.first = first;
    track.preparedBase = slots;
    track.targetStart = targets;
    targetList.set(track.targets, targets);
    targets += track.targets.length;
    slots += track.clips.length * track.targets.length;
    for (const clip of track.clips) {
      curveData.set(clip.curve, begin);
      curveBounds[2 * first] = begin;
      curveBounds[2 * first + 1] = begin += clip.curve.length;
      first++;
    }
  }
  return { timings: packTimings(clips), curveData, curveBounds, clipCurves: clips.map((clip) => clip.curve), prepared: new Array<unknown>(slots).fill(undefined), targetList };
}

/** Each position less the mean of them all: where each member of a group sits from its centre. */
function offsetsFromCentre(positions: readonly Vector3[]): Vector3[] {
  const centre = positions.reduce((sum, p) => sum.add(p), new Vector3()).divideScalar(Math.max(positions.length, 1));
  return positions.map((p) => p.clone().sub(centre));
}

const sortedPoints = (points: readonly CurvePoint[]) => [...points].sort((a, b) => a.time - b.time);
