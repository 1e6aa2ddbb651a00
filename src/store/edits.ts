// Clip edits: small pure functions (doc, args) → doc, tested without React. An edit that
// cannot be made (it would overlap clips, say) returns the same document object, unchanged.
import { trackCluster } from '../engine/cluster';
import { defaultClipParams, effectModule, type ActionType } from '../engine/registry';
import type { Clip, ClipParams, Easing, SceneDoc, Stylization, Track } from '../engine/schema';

export type Target = Track['target'];

/** Shortest clip, in frames, that trimming leaves. */
const MIN_CLIP_FRAMES = 1;
const EPSILON = 1e-9;

export interface ClipLocation {
  track: Track;
  trackIndex: number;
  clip: Clip;
  clipIndex: number;
}

export function findClip(doc: SceneDoc, clipId: string): ClipLocation | null {
  for (let trackIndex = 0; trackIndex < doc.tracks.length; trackIndex++) {
    const track = doc.tracks[trackIndex]!;
    const clipIndex = track.clips.findIndex((c) => c.id === clipId);
    if (clipIndex >= 0) return { track, trackIndex, clip: track.clips[clipIndex]!, clipIndex };
  }
  return null;
}

/** Whether [start, start + duration) is free on `track`, ignoring the clips in `ignore`. */
export function fitsInTrack(track: Track, start: number, duration: number, ignore: ReadonlySet<string> = new Set()): boolean {
  if (start < -EPSILON) return false;
  return track.clips.every(
    (c) => ignore.has(c.id) || start + duration <= c.start + EPSILON || start >= c.start + c.duration - EPSILON,
  );
}

/** A fresh id with `prefix` that no object, group, path, graph, track or clip of `doc` uses. */
export function freshId(doc: SceneDoc, prefix: string, taken: Set<string> = new Set()): string {
  const used = new Set([
    ...doc.objects.map((o) => o.id),
    ...doc.groups.map((g) => g.id),
    ...doc.paths.map((p) => p.id),
    ...doc.graphs.map((g) => g.id),
    ...doc.tracks.flatMap((t) => [t.id, ...t.clips.map((c) => c.id)]),
    ...taken,
  ]);
  for (let n = 1; ; n++) {
    const id = `${prefix}-${n}`;
    if (!used.has(id)) {
      taken.add(id);
      return id;
    }
  }
}

const sortClips = (clips: Clip[]) => [...clips].sort((a, b) => a.start - b.start);

function replaceTrack(doc: SceneDoc, trackIndex: number, track: Track): SceneDoc {
  const tracks = [...doc.tracks];
  tracks[trackIndex] = { ...track, clips: sortClips(track.clips) };
  return { ...doc, tracks };
}

function mapClips(doc: SceneDoc, ids: ReadonlySet<string>, change: (clip: Clip, track: Track) => Clip): SceneDoc {
  let changed = false;
  const tracks = doc.tracks.map((track) => {
    if (!track.clips.some((c) => ids.has(c.id))) return track;
    changed = true;
    return { ...track, clips: sortClips(track.clips.map((c) => (ids.has(c.id) ? change(c, track) : c))) };
  });
  return changed ? { ...doc, tracks } : doc;
}

export function sameTarget(a: Target, b: Target): boolean {
  return a.kind === b.kind && a.id === b.id;
}

/**
 * The first track of `target` with `stylization` where the range is free, or null. With a
 * `graphId` (null: the preset's own cluster), only tracks running that graph, so a clip's
 * parameters always fit the Action of the track it lands on.
 */
export function trackWithRoom(
  doc: SceneDoc, target: Target, stylization: Stylization, start: number, duration: number, prefer?: string, graphId?: string | null,
): Track | null {
  const candidates = doc.tracks.filter(
    (t) => sameTarget(t.target, target) && t.stylization === stylization && (graphId === undefined || t.graphId === graphId),
  );
  const preferred = candidates.find((t) => t.id === prefer);
  if (preferred && fitsInTrack(preferred, start, duration)) return preferred;
  return candidates.find((t) => fitsInTrack(t, start, duration)) ?? null;
}

/**
 * Puts `clip` on a track of `target` with its stylization and graph where it fits, making a new
 * track (running the same graph) if none has room.
 */
function placeClip(
  doc: SceneDoc, target: Target, stylization: Stylization, clip: Clip, preferTrackId?: string, taken?: Set<string>, graphId: string | null = null,
): SceneDoc {
  const track = trackWithRoom(doc, target, stylization, clip.start, clip.duration, preferTrackId, graphId);
  if (track) {
    const trackIndex = doc.tracks.indexOf(track);
    return replaceTrack(doc, trackIndex, { ...track, clips: [...track.clips, clip] });
  }
  const fresh: Track = { id: freshId(doc, `${target.id}-${stylization}`, taken), target, stylization, graphId, muted: false, clips: [clip] };
  return { ...doc, tracks: [...doc.tracks, fresh] };
}

export interface AddClipArgs {
  target: Target;
  stylization: Stylization;
  start: number;
  duration?: number;
  /** A track the clip should go on when it has room (the track it was dropped on). */
  trackId?: string;
  /** A node graph to run the clip through (a custom stylization of the library, §5.3); it lands on a track running it. */
  graphId?: string;
}

/**
 * Adds a preset clip where it was dropped: on the given track or another track of that
 * stylization with room, else on a new track. A Motion Path clip gets a path of its own
 * starting where its object stands.
 */
export function addClip(doc: SceneDoc, args: AddClipArgs): { doc: SceneDoc; clipId: string } {
  const start = Math.max(0, args.start);
  const duration = args.duration ?? 1;
  let next = doc;
  // Dropped on a track: that track's cluster decides the Action, and so the parameters.
  const dropTrack = doc.tracks.find(
    (t) => t.id === args.trackId && sameTarget(t.target, args.target) && t.stylization === args.stylization && (args.graphId === undefined || t.graphId === args.graphId),
  );
  const graphId = args.graphId ?? dropTrack?.graphId ?? null;
  const action = dropTrack || graphId !== null ? trackCluster(doc, { graphId, stylization: args.stylization }).action : (effectModule(args.stylization).action as ActionType);
  const defaults = defaultClipParams(args.stylization, action);
  let params: ClipParams = defaults;
  if (action === 'motionPath') {
    const [first] = targetObjectIds(doc, args.target);
    const origin = doc.objects.find((o) => o.id === first)?.position ?? [0, 0, 0];
    const pathId = freshId(doc, 'path');
    const name = doc.objects.find((o) => o.id === first)?.name ?? doc.groups.find((g) => g.id === args.target.id)?.name ?? 'Path';
    next = {
      ...next,
      paths: [...next.paths, { id: pathId, name: `${name} path`, points: [origin, [origin[0] + 1.5, origin[1] + 1, origin[2]], [origin[0] + 3, origin[1], origin[2]]], smoothness: 0.5, closed: false }],
    };
    params = { ...defaults, pathId };
  }
  const clipId = freshId(next, args.stylization);
  const clip: Clip = { id: clipId, start, duration, direction: 'forward', easing: { mode: 'slowInSlowOut', startSpeed: 1, endSpeed: 1 }, params };
  return { doc: placeClip(next, args.target, args.stylization, clip, args.trackId, undefined, graphId), clipId };
}

export function targetObjectIds(doc: SceneDoc, target: Target): string[] {
  return target.kind === 'object' ? [target.id] : (doc.groups.find((g) => g.id === target.id)?.members ?? []);
}

/**
 * Moves clips by `delta` seconds, all or none: refused (same doc) if any would start before 0
 * or overlap a clip that is not moving. With one clip, `toTrackId` moves it to another track of
 * the same stylization running the same graph.
 */
export function moveClips(doc: SceneDoc, clipIds: readonly string[], delta: number, toTrackId?: string): SceneDoc {
  const ids = new Set(clipIds);
  const located = clipIds.map((id) => findClip(doc, id)).filter((l): l is ClipLocation => l !== null);
  if (located.length === 0) return doc;
  const destination = toTrackId ? doc.tracks.find((t) => t.id === toTrackId) : undefined;
  if (destination && located.length === 1 && destination.id !== located[0]!.track.id) {
    const { track, clip } = located[0]!;
    if (destination.stylization !== track.stylization || destination.graphId !== track.graphId) return doc;
    const start = clip.start + delta;
    if (!fitsInTrack(destination, start, clip.duration)) return doc;
    const tracks = doc.tracks.map((t) => {
      if (t.id === track.id) return { ...t, clips: t.clips.filter((c) => c.id !== clip.id) };
      if (t.id === destination.id) return { ...t, clips: sortClips([...t.clips, { ...clip, start }]) };
      return t;
    });
    return { ...doc, tracks };
  }
  for (const { track, clip } of located) {
    if (!fitsInTrack(track, clip.start + delta, clip.duration, ids)) return doc;
  }
  // Moving clips of one track past each other could overlap them: check the moved set too.
  const moved = mapClips(doc, ids, (clip) => ({ ...clip, start: clip.start + delta }));
  return moved.tracks.every(noOverlaps) ? moved : doc;
}

function noOverlaps(track: Track): boolean {
  for (let i = 1; i < track.clips.length; i++) {
    const a = track.clips[i - 1]!, b = track.clips[i]!;
    if (b.start < a.start + a.duration - EPSILON) return false;
  }
  return true;
}

/** Trims one edge of a clip to `time`, keeping at least one frame and not crossing a neighbour. */
export function trimClip(doc: SceneDoc, clipId: string, edge: 'start' | 'end', time: number): SceneDoc {
  const found = findClip(doc, clipId);
  if (!found) return doc;
  const { track, clip, trackIndex } = found;
  const minimum = MIN_CLIP_FRAMES / doc.settings.fps;
  const others = track.clips.filter((c) => c.id !== clip.id);
  const end = clip.start + clip.duration;
  let start = clip.start;
  let duration = clip.duration;
  if (edge === 'start') {
    const floor = Math.max(0, ...others.filter((c) => c.start + c.duration <= clip.start + EPSILON).map((c) => c.start + c.duration));
    start = Math.min(Math.max(time, floor), end - minimum);
    duration = end - start;
  } else {
    const ceiling = Math.min(Infinity, ...others.filter((c) => c.start >= end - EPSILON).map((c) => c.start));
    duration = Math.min(Math.max(time, clip.start + minimum), ceiling) - clip.start;
  }
  if (Math.abs(start - clip.start) < EPSILON && Math.abs(duration - clip.duration) < EPSILON) return doc;
  return replaceTrack(doc, trackIndex, { ...track, clips: track.clips.map((c) => (c.id === clipId ? { ...c, start, duration } : c)) });
}

/** Sets a clip's start and duration from typed entry; refused when it would overlap. */
export function setClipTiming(doc: SceneDoc, clipId: string, start: number, duration: number): SceneDoc {
  const found = findClip(doc, clipId);
  if (!found || !(start >= 0) || !(duration > 0)) return doc;
  if (!fitsInTrack(found.track, start, duration, new Set([clipId]))) return doc;
  return mapClips(doc, new Set([clipId]), (c) => ({ ...c, start, duration }));
}

export function deleteClips(doc: SceneDoc, clipIds: readonly string[]): SceneDoc {
  const ids = new Set(clipIds);
  if (!doc.tracks.some((t) => t.clips.some((c) => ids.has(c.id)))) return doc;
  return { ...doc, tracks: doc.tracks.map((t) => ({ ...t, clips: t.clips.filter((c) => !ids.has(c.id)) })) };
}

export function toggleDirection(doc: SceneDoc, clipIds: readonly string[]): SceneDoc {
  return mapClips(doc, new Set(clipIds), (c) => ({ ...c, direction: c.direction === 'forward' ? 'reverse' : 'forward' }));
}

/** What copy puts on the clipboard: each clip with where it came from. */
export interface ClipboardEntry {
  trackId: string;
  target: Target;
  stylization: Stylization;
  /** The graph its track ran (null: the preset's), so a pasted clip lands where its parameters fit. */
  graphId: string | null;
  clip: Clip;
}

export function copyClips(doc: SceneDoc, clipIds: readonly string[]): ClipboardEntry[] {
  return clipIds
    .map((id) => findClip(doc, id))
    .filter((l): l is ClipLocation => l !== null)
    .map(({ track, clip }) => ({ trackId: track.id, target: track.target, stylization: track.stylization, graphId: track.graphId, clip: structuredClone(clip) }));
}

/**
 * Pastes clips so the earliest starts at `at`, keeping their spacing, each on its own track when
 * that has room, else on another track of its object and stylization, else on a new one.
 * Returns the new clips' ids.
 */
export function pasteClips(doc: SceneDoc, entries: readonly ClipboardEntry[], at: number): { doc: SceneDoc; clipIds: string[] } {
  if (entries.length === 0) return { doc, clipIds: [] };
  const earliest = Math.min(...entries.map((e) => e.clip.start));
  const taken = new Set<string>();
  const clipIds: string[] = [];
  let next = doc;
  for (const entry of entries) {
    const targetExists = targetObjectIds(next, entry.target).length > 0 && (entry.target.kind === 'group' || next.objects.some((o) => o.id === entry.target.id));
    if (!targetExists) continue;
    const id = freshId(next, entry.stylization, taken);
    clipIds.push(id);
    const clip: Clip = { ...structuredClone(entry.clip), id, start: Math.max(0, at + entry.clip.start - earliest) };
    next = placeClip(next, entry.target, entry.stylization, clip, entry.trackId, taken, entry.graphId);
  }
  return { doc: next, clipIds };
}

/** Duplicates clips right after the selection's end, keeping their spacing. */
export function duplicateClips(doc: SceneDoc, clipIds: readonly string[]): { doc: SceneDoc; clipIds: string[] } {
  const entries = copyClips(doc, clipIds);
  if (entries.length === 0) return { doc, clipIds: [] };
  const end = Math.max(...entries.map((e) => e.clip.start + e.clip.duration));
  return pasteClips(doc, entries, end);
}

export function setClipParams(doc: SceneDoc, clipId: string, params: ClipParams): SceneDoc {
  return mapClips(doc, new Set([clipId]), (c) => ({ ...c, params }));
}

export function setClipEasing(doc: SceneDoc, clipId: string, easing: Easing): SceneDoc {
  return mapClips(doc, new Set([clipId]), (c) => ({ ...c, easing }));
}

export function setClipDirection(doc: SceneDoc, clipId: string, direction: Clip['direction']): SceneDoc {
  return mapClips(doc, new Set([clipId]), (c) => (c.direction === direction ? c : { ...c, direction }));
}
