// Sway past the paper (§2.3, Figure 2g): from an event marker, a squash and stretch in one action.
// A squash clip centred on the contact, a stretch into it and one out of it; the squash pauses the
// motion path over its span (squash-stretch.ts), and the pause holds the progress at its middle,
// which is the impact. The stretches are sized to the motion: the one into the impact starts no
// earlier than the top of the fall (where the object stops rising away from the surface), the one
// out of it ends no later than the next top; an object that stays on the surface gets none after.
import { Quaternion, Vector3 } from 'three';
import { trackCluster } from '../engine/cluster';
import { evaluate } from '../engine/evaluate';
import { defaultClipParams } from '../engine/registry';
import type { Clip, ClipParams, SceneDoc, Track, Vec3 } from '../engine/schema';
import { fitsInTrack, freshId, sameTarget, type Target } from './edits';

export const SQUASH_SECONDS = 0.16;
export const STRETCH_SECONDS = 0.3;
const EPSILON = 1e-9;

export interface ContactAt {
  objectId: string;
  /** When the contact starts and ends (its last frame), in seconds. */
  time: number;
  end: number;
  /** World point of the contact, and the world normal pointing from the other object into this one. */
  point: Vec3;
  normal: Vec3;
}

export type SquashResult = { doc: SceneDoc; clipIds: string[]; error: null } | { doc: SceneDoc; clipIds: string[]; error: string };

const fail = (doc: SceneDoc, error: string): SquashResult => ({ doc, clipIds: [], error });
const round3 = (value: number) => Math.round(value * 1000) / 1000 + 0;

/**
 * The squash's Scale Axis and Scale Center in the object's own frame at the contact: the axis the
 * normal runs along; about the bottom or top when that axis is Y, else about the contact point.
 */
function squashFrame(doc: SceneDoc, contact: ContactAt, time: number): Pick<ClipParams, 'scaleAxis' | 'scaleCenter' | 'scaleCenterPoint'> {
  const index = doc.objects.findIndex((o) => o.id === contact.objectId);
  const pose = evaluate(doc, time)[index]!;
  const inverse = new Quaternion().copy(pose.quaternion).invert();
  const normal = new Vector3(...contact.normal).applyQuaternion(inverse);
  const point = new Vector3(...contact.point).sub(pose.position).applyQuaternion(inverse).divide(pose.scale);
  const magnitudes = [Math.abs(normal.x), Math.abs(normal.y), Math.abs(normal.z)];
  const axis = magnitudes.indexOf(Math.max(...magnitudes));
  const scaleAxis = 'XYZ'[axis]!;
  if (axis === 1) return { scaleAxis, scaleCenter: normal.y > 0 ? 'bottomCenter' : 'topCenter', scaleCenterPoint: [0, 0, 0] };
  return { scaleAxis, scaleCenter: 'freeform', scaleCenterPoint: [round3(point.x), round3(point.y), round3(point.z)] };
}

/**
 * Going from `from` in `direction` (−1 back, +1 on) frame by frame, at most `limit` seconds: the
 * time where the object is farthest from the surface along `normal` before it turns back (the
 * top of the hop), or the limit. On the way out, an object that does not leave the surface has
 * its top where it starts.
 */
function apexTime(doc: SceneDoc, objectIndex: number, normal: Vec3, from: number, direction: -1 | 1, limit: number): number {
  const n = new Vector3(...normal);
  const height = (t: number) => evaluate(doc, Math.max(0, t))[objectIndex]!.position.dot(n);
  const step = 1 / doc.settings.fps;
  let t = from, h = height(from);
  for (let k = 1; k * step <= limit + EPSILON; k++) {
    const next = from + direction * k * step;
    if (next < 0) break;
    const hNext = height(next);
    if (hNext <= h + 1e-6) return t;
    t = next;
    h = hNext;
  }
  return from + direction * limit;
}

export function addSquashAtContact(doc: SceneDoc, contact: ContactAt): SquashResult {
  const object = doc.objects.find((o) => o.id === contact.objectId);
  if (!object) return fail(doc, 'That object is no longer in the scene.');
  const { fps } = doc.settings;
  const frames = (seconds: number) => Math.max(1, Math.round(seconds * fps)) / fps;
  const squash = frames(SQUASH_SECONDS), stretch = frames(STRETCH_SECONDS);
  // A brief contact (a bounce) is centred on; a long one (a landing that rolls on) is squashed as it starts.
  const centre = contact.end - contact.time <= squash ? (contact.time + contact.end) / 2 : contact.time;
  // Within the scene: a landing at its very end is squashed as it lands, with nothing after.
  const sceneEnd = doc.settings.duration;
  const squashStart = Math.max(0, Math.min(centre - squash / 2, sceneEnd - squash));
  const squashEnd = squashStart + squash;
  const target: Target = { kind: 'object', id: object.id };
  const tracks = doc.tracks.filter((t) => sameTarget(t.target, target) && t.stylization === 'squashStretch' && trackCluster(doc, t).action === 'scale');
  const at = `${centre.toFixed(2)} s`;
  if (tracks.some((t) => !fitsInTrack(t, squashStart, squash))) return fail(doc, `${object.name} already has a Squash & Stretch clip at ${at}.`);

  const taken = new Set<string>();
  const existing = tracks[0];
  const track: Track = existing ?? { id: freshId(doc, `${object.id}-squashStretch`, taken), target, stylization: 'squashStretch', graphId: null, muted: false, clips: [] };
  // The stretches fill what room the track has on either side, up to their length and the tops.
  const index = doc.objects.indexOf(object);
  const before = Math.max(0, squashStart - stretch, apexTime(doc, index, contact.normal, squashStart, -1, stretch), ...track.clips.filter((c) => c.start + c.duration <= squashStart + EPSILON).map((c) => c.start + c.duration));
  const after = Math.min(squashEnd + stretch, sceneEnd, apexTime(doc, index, contact.normal, squashEnd, 1, stretch), ...track.clips.filter((c) => c.start >= squashEnd - EPSILON).map((c) => c.start));
  const frame = 1 / fps - EPSILON;

  const shape = squashFrame(doc, contact, centre);
  const defaults = defaultClipParams('squashStretch', 'scale');
  const clip = (start: number, duration: number, params: ClipParams, direction: Clip['direction'] = 'forward'): Clip => ({
    id: freshId(doc, `${object.id}-squash`, taken),
    start,
    duration,
    direction,
    easing: { mode: 'slowInSlowOut', startSpeed: 1, endSpeed: 1 },
    params: { ...defaults, ...shape, ...params },
  });
  const added: Clip[] = [];
  if (squashStart - before >= frame) added.push(clip(before, squashStart - before, { squashOrStretch: 'stretch' }));
  added.push(clip(squashStart, squash, { squashOrStretch: 'squash' }));
  // paper Figure 2g: the stretch out of the impact is a stretch clip played in Reverse.
  if (after - squashEnd >= frame) added.push(clip(squashEnd, after - squashEnd, { squashOrStretch: 'stretch' }, 'reverse'));

  const updated: Track = { ...track, clips: [...track.clips, ...added].sort((a, b) => a.start - b.start) };
  const tracksOut = existing ? doc.tracks.map((t) => (t === existing ? updated : t)) : [...doc.tracks, updated];
  return { doc: { ...doc, tracks: tracksOut }, clipIds: added.map((c) => c.id), error: null };
}

export interface EveryContactResult {
  doc: SceneDoc;
  clipIds: string[];
  /** Contacts that got a squash, and those that already had one (or had no room). */
  added: number;
  skipped: number;
}

/** A squash with its stretches at each of an object's contacts, in time order: one document. */
export function addSquashAtEveryContact(doc: SceneDoc, contacts: readonly ContactAt[]): EveryContactResult {
  let next = doc;
  const clipIds: string[] = [];
  let added = 0, skipped = 0;
  for (const contact of [...contacts].sort((a, b) => a.time - b.time)) {
    const result = addSquashAtContact(next, contact);
    if (result.error !== null) skipped++;
    else {
      added++;
      next = result.doc;
      clipIds.push(...result.clipIds);
    }
  }
  return { doc: next, clipIds, added, skipped };
}
