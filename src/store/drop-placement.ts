// Where a preset dropped from the Library lands (issue 21): a start and a length from its context,
// so that a newcomer rarely retypes them. In order:
// - Alt: exactly where it is dropped, the default length, no snapping;
// - a Squash & Stretch near one of the object's contacts: a squash centred on it;
// - Arc, Staging, Follow Through on an object moved by a motion path clip: that clip's span (the
//   one under the drop, else the nearest), as they only act over a motion (paper §4.2.3);
// - a Motion Path on an object that has none: from the drop to the scene's end;
// - otherwise the default length, its start or end snapped to 0, the scene's end, clip edges, the
//   playhead and the contacts, as a moved clip snaps.
import { SQUASH_SECONDS } from './contact-edits';
import { snapCandidates, snapSpan, snapTime } from './snap';
import { targetObjectIds, type Target } from './edits';
import type { SceneDoc, Stylization } from '../engine/schema';

/** Length of a clip dropped where nothing suggests another. */
export const NEW_CLIP_SECONDS = 1;
/** The Effects that act only over a motion path clip of their object. */
const ALONG_MOTION: readonly Stylization[] = ['arc', 'staging', 'followThrough'];

export interface DropContext {
  target: Target;
  stylization: Stylization;
  /** The time under the pointer, in seconds. */
  time: number;
  /** Snap distance, in seconds (a few pixels at the timeline's zoom). */
  threshold: number;
  playhead: number;
  /** The target's contacts: when each starts and ends. */
  contacts: readonly { start: number; end: number }[];
  /** Alt held: place freely. */
  free: boolean;
}

export interface Placement {
  start: number;
  duration: number;
  /** What decided it, for the ghost's caption. */
  reason: 'free' | 'contact' | 'motion' | 'to end' | 'snapped';
}

/** How near a contact (in snap distances) a dropped squash centres on it. */
const CONTACT_REACH = 3;

export function dropPlacement(doc: SceneDoc, context: DropContext): Placement {
  const { fps, duration: sceneEnd } = doc.settings;
  const frame = 1 / fps;
  const time = Math.max(0, context.time);
  if (context.free) return { start: time, duration: NEW_CLIP_SECONDS, reason: 'free' };

  if (context.stylization === 'squashStretch') {
    const nearest = nearestContact(context.contacts, time);
    if (nearest && nearest.distance <= CONTACT_REACH * context.threshold) {
      const squash = Math.max(1, Math.round(SQUASH_SECONDS * fps)) / fps;
      const centre = (nearest.contact.start + nearest.contact.end) / 2;
      return { start: Math.max(0, centre - squash / 2), duration: squash, reason: 'contact' };
    }
  }

  const motions = motionPathSpans(doc, context.target);
  if (ALONG_MOTION.includes(context.stylization) && motions.length) {
    const under = motions.find((m) => m.start <= time && time <= m.start + m.duration);
    const span = under ?? motions.reduce((best, m) => (gap(m, time) < gap(best, time) ? m : best));
    return { start: span.start, duration: span.duration, reason: 'motion' };
  }

  const candidates = [...snapCandidates(doc, new Set(), context.playhead, context.contacts.flatMap((c) => [c.start, c.end])), sceneEnd];
  if (context.stylization === 'motionPath' && motions.length === 0) {
    const start = snapTime(time, candidates, context.threshold, fps).time;
    if (sceneEnd - start >= frame) return { start, duration: sceneEnd - start, reason: 'to end' };
  }
  const start = snapSpan(time, NEW_CLIP_SECONDS, candidates, context.threshold, fps).time;
  return { start: Math.max(0, start), duration: NEW_CLIP_SECONDS, reason: 'snapped' };
}

function nearestContact(contacts: DropContext['contacts'], time: number) {
  let best: { contact: DropContext['contacts'][number]; distance: number } | null = null;
  for (const contact of contacts) {
    const distance = time < contact.start ? contact.start - time : time > contact.end ? time - contact.end : 0;
    if (!best || distance < best.distance) best = { contact, distance };
  }
  return best;
}

const gap = (span: { start: number; duration: number }, time: number) => (time < span.start ? span.start - time : Math.max(0, time - span.start - span.duration));

/** The spans of the motion path clips that move the target (or, for a group, any of its members). */
function motionPathSpans(doc: SceneDoc, target: Target): { start: number; duration: number }[] {
  const members = new Set(targetObjectIds(doc, target));
  return doc.tracks
    .filter((track) => track.stylization === 'motionPath' && !track.muted && targetObjectIds(doc, track.target).some((id) => members.has(id)))
    .flatMap((track) => track.clips.map((clip) => ({ start: clip.start, duration: clip.duration })))
    .sort((a, b) => a.start - b.start);
}
