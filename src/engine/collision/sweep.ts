// paper §4.1 event markers, found before anyone presses play: the whole timeline sampled at the
// scene's fps, each pair's frames of contact joined into one marker from the first frame of the
// contact to its last. Markers are derived data: computed from a document, never stored in it.
import { evaluate } from '../evaluate';
import type { SceneDoc, Vec3 } from '../schema';
import { CollisionWorld } from './world';

export interface ContactMarker {
  /** Stable for the same pair and first frame: `a~b@frame`. */
  id: string;
  /** The two objects, in document order. */
  a: string;
  b: string;
  /** First and last frame of the contact (at the scene's fps), and them in seconds. */
  startFrame: number;
  endFrame: number;
  start: number;
  end: number;
  /** World point and normal at the first frame; the normal points from b towards a. */
  point: Vec3;
  normal: Vec3;
}

interface Open {
  startFrame: number;
  lastFrame: number;
  point: Vec3;
  normal: Vec3;
}

const round = (value: number) => Math.round(value * 1e4) / 1e4 + 0;

/** The number of the last frame a sweep samples: the scene's end. */
export const lastFrameOf = (doc: SceneDoc) => Math.round(doc.settings.duration * doc.settings.fps);

/**
 * Sweeps the timeline, yielding after every `slice` frames so a caller can stop it (a worker that
 * has received a newer document) or keep the page responsive; returns the markers, by start.
 */
export function* sweepContacts(doc: SceneDoc, slice = 30, world = new CollisionWorld()): Generator<number, ContactMarker[]> {
  const { fps } = doc.settings;
  const last = lastFrameOf(doc);
  const ids = doc.objects.map((o) => o.id);
  const open = new Map<number, Open>();
  const markers: ContactMarker[] = [];
  const close = (key: number, state: Open) => {
    const a = ids[Math.floor(key / ids.length)]!, b = ids[key % ids.length]!;
    markers.push({ id: `${a}~${b}@${state.startFrame}`, a, b, startFrame: state.startFrame, endFrame: state.lastFrame, start: state.startFrame / fps, end: state.lastFrame / fps, point: state.point, normal: state.normal });
    open.delete(key);
  };
  world.sync(doc);
  for (let frame = 0; frame <= last; frame++) {
    const count = world.step(doc, evaluate(doc, frame / fps));
    for (let i = 0; i < count; i++) {
      const contact = world.contact(i);
      const key = contact.a * ids.length + contact.b;
      const state = open.get(key);
      if (state) state.lastFrame = frame;
      else {
        const { point, normal } = contact;
        open.set(key, { startFrame: frame, lastFrame: frame, point: [round(point.x), round(point.y), round(point.z)], normal: [round(normal.x), round(normal.y), round(normal.z)] });
      }
    }
    for (const [key, state] of open) if (state.lastFrame < frame) close(key, state);
    if (frame % slice === slice - 1 && frame < last) yield frame;
  }
  for (const [key, state] of open) close(key, state);
  return markers.sort((p, q) => p.start - q.start || p.a.localeCompare(q.a) || p.b.localeCompare(q.b));
}

/** The whole sweep at once (tests, the bench). */
export function contactMarkers(doc: SceneDoc, world?: CollisionWorld): ContactMarker[] {
  const sweep = sweepContacts(doc, Infinity, world);
  for (;;) {
    const step = sweep.next();
    if (step.done) return step.value;
  }
}
