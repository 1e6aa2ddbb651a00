// Editing several clips at once, as the inspector does when more than one is selected (After
// Effects, Blender): an edit applies to every selected clip of the active clip's kind — the same
// stylization running the same Action, so one parameter schema fits them all — as one document
// change, hence one undo step. Nothing here knows a stylization: parameters are set by key.
import { trackCluster } from '../engine/cluster';
import type { Clip, Easing, SceneDoc, Track } from '../engine/schema';
import { findClip, fitsInTrack, type ClipLocation } from './edits';

const EPSILON = 1e-9;

/**
 * The clips an inspector edit applies to: the active clip (the first id) and every other selected
 * clip of its kind, active first. Empty when the active clip is gone.
 */
export function clipsOfActiveKind(doc: SceneDoc, selectedIds: readonly string[]): ClipLocation[] {
  const located = selectedIds.map((id) => findClip(doc, id)).filter((l): l is ClipLocation => l !== null);
  const active = located[0];
  if (!active || active.clip.id !== selectedIds[0]) return [];
  const action = trackCluster(doc, active.track).action;
  return located.filter((l) => l.track.stylization === active.track.stylization && trackCluster(doc, l.track).action === action);
}

function mapSome(doc: SceneDoc, ids: ReadonlySet<string>, change: (clip: Clip, track: Track) => Clip): SceneDoc {
  let changed = false;
  const tracks = doc.tracks.map((track) => {
    if (!track.clips.some((c) => ids.has(c.id))) return track;
    let trackChanged = false;
    const clips = track.clips.map((c) => {
      if (!ids.has(c.id)) return c;
      const next = change(c, track);
      if (next !== c) trackChanged = true;
      return next;
    });
    if (!trackChanged) return track;
    changed = true;
    return { ...track, clips: [...clips].sort((a, b) => a.start - b.start) };
  });
  return changed ? { ...doc, tracks } : doc;
}

const same = (a: unknown, b: unknown) => a === b || JSON.stringify(a) === JSON.stringify(b);

/**
 * Sets parameter `key` of every clip in `clipIds` to `value`, or to `value(old)` — how a vector
 * field sets one component and keeps each clip's others.
 */
export function setClipsParam(doc: SceneDoc, clipIds: readonly string[], key: string, value: unknown | ((old: unknown) => unknown)): SceneDoc {
  return mapSome(doc, new Set(clipIds), (clip) => {
    const next = typeof value === 'function' ? (value as (old: unknown) => unknown)(clip.params[key]) : value;
    return same(clip.params[key], next) ? clip : { ...clip, params: { ...clip.params, [key]: next } };
  });
}

export function patchClipsEasing(doc: SceneDoc, clipIds: readonly string[], patch: Partial<Easing>): SceneDoc {
  return mapSome(doc, new Set(clipIds), (clip) => {
    const easing = { ...clip.easing, ...patch };
    return same(easing, clip.easing) ? clip : { ...clip, easing };
  });
}

export function setClipsDirection(doc: SceneDoc, clipIds: readonly string[], direction: Clip['direction']): SceneDoc {
  return mapSome(doc, new Set(clipIds), (clip) => (clip.direction === direction ? clip : { ...clip, direction }));
}

/**
 * Sets the start and/or the duration of every clip in `clipIds`: all or none, refused (the same
 * document) when any would overlap a clip of its track, the others edited included.
 */
export function setClipsTiming(doc: SceneDoc, clipIds: readonly string[], timing: { start?: number; duration?: number }): SceneDoc {
  if (timing.start !== undefined && !(timing.start >= 0)) return doc;
  if (timing.duration !== undefined && !(timing.duration > 0)) return doc;
  const ids = new Set(clipIds);
  const next = mapSome(doc, ids, (clip) => {
    const start = timing.start ?? clip.start;
    const duration = timing.duration ?? clip.duration;
    return start === clip.start && duration === clip.duration ? clip : { ...clip, start, duration };
  });
  if (next === doc) return doc;
  for (const track of next.tracks) {
    for (let i = 1; i < track.clips.length; i++) {
      const a = track.clips[i - 1]!, b = track.clips[i]!;
      if (b.start < a.start + a.duration - EPSILON) return doc;
    }
    if (track.clips.some((c) => ids.has(c.id) && !fitsInTrack(track, c.start, c.duration, new Set([c.id])))) return doc;
  }
  return next;
}

/** Whether `values` differ (deep), so the inspector shows "—" for them. */
export function isMixed(values: readonly unknown[]): boolean {
  return values.some((v) => !same(v, values[0]));
}
