// "Add squash" at an event marker (issue 9): a squash centred on the contact with stretches
// around it, whose pause holds the ball at the impact.
import { readFileSync } from 'node:fs';
import { Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { contactMarkers } from '../../src/engine/collision/sweep';
import { compiledSceneOf, evaluate } from '../../src/engine/evaluate';
import { addSquashAtContact, addSquashAtEveryContact } from '../../src/store/contact-edits';
import { markerFrom } from '../../src/store/contacts';
import { restore } from './helpers/scene';

const firstDemo = () => restore(JSON.parse(readFileSync(new URL('../e2e/fixtures/first-demo.json', import.meta.url), 'utf8')));
/** The first demo without the ball's roll, so its own axes are the world's. */
const unrolled = () => {
  const doc = firstDemo();
  return { ...doc, tracks: doc.tracks.filter((t) => t.id !== 'ball-roll') };
};

describe('adding a squash at a contact', () => {
  const doc = unrolled();
  const marker = contactMarkers(doc).find((m) => m.b === 'ball' && m.startFrame > 40)!;
  const contact = { objectId: 'ball', time: marker.start, end: marker.end, point: marker.point, normal: markerFrom(marker, 'ball').normal };
  const result = addSquashAtContact(doc, contact);

  it('adds a stretch, a squash centred on the contact and a reversed stretch, on a new Squash & Stretch track of the object', () => {
    expect(result.error).toBeNull();
    const track = result.doc.tracks.find((t) => t.stylization === 'squashStretch')!;
    expect(track.target).toEqual({ kind: 'object', id: 'ball' });
    const [before, squash, after] = track.clips;
    expect(track.clips.map((c) => [c.params.squashOrStretch, c.direction])).toEqual([['stretch', 'forward'], ['squash', 'forward'], ['stretch', 'reverse']]);
    expect(squash!.start + squash!.duration / 2).toBeCloseTo((marker.start + marker.end) / 2, 9);
    expect(before!.start + before!.duration).toBeCloseTo(squash!.start, 9);
    expect(after!.start).toBeCloseTo(squash!.start + squash!.duration, 9);
    // The floor is below: squash along Y about the ball's bottom.
    expect(squash!.params).toMatchObject({ scaleAxis: 'Y', scaleCenter: 'bottomCenter' });
    expect(result.clipIds).toEqual(track.clips.map((c) => c.id));
  });

  it('pauses the motion path over the squash, with the ball held on the floor at the impact', () => {
    const squash = result.doc.tracks.find((t) => t.stylization === 'squashStretch')!.clips[1]!;
    const ball = result.doc.objects.findIndex((o) => o.id === 'ball');
    const at = (t: number) => evaluate(result.doc, t)[ball]!.position.clone();
    const start = at(squash.start + 0.01), middle = at(squash.start + squash.duration / 2), end = at(squash.start + squash.duration - 0.01);
    expect(start.distanceTo(end)).toBeLessThan(1e-6);
    expect(middle.x).toBeCloseTo(marker.point[0], 1);
    expect(middle.y).toBeCloseTo(0.5, 1);
    expect(compiledSceneOf(result.doc).curves.size).toBeGreaterThan(0);
    // And the ball still touches the floor there.
    expect(contactMarkers(result.doc).some((m) => m.b === 'ball' && m.start <= squash.start + squash.duration / 2 && squash.start + squash.duration / 2 <= m.end)).toBe(true);
  });

  it('refuses a second squash at the same contact, saying why, and leaves the document as it was', () => {
    const again = addSquashAtContact(result.doc, contact);
    expect(again.doc).toBe(result.doc);
    expect(again.error).toMatch(/^Ball already has a Squash & Stretch clip at 1\.\d\d s\.$/);
  });

  it('fits the stretches into the room the track has, and squashes about the contact point when it is beside the object', () => {
    const squash = result.doc.tracks.find((t) => t.stylization === 'squashStretch')!.clips[1]!;
    // A wall contact on the +X side of the ball, 0.45 s after that squash: the stretch before it starts where the last one ends.
    const side = addSquashAtContact(result.doc, { objectId: 'ball', time: squash.start + squash.duration + 0.45, end: squash.start + squash.duration + 0.45, point: [0, 0.5, 0], normal: [-1, 0, 0] });
    expect(side.error).toBeNull();
    const clips = side.doc.tracks.find((t) => t.stylization === 'squashStretch')!.clips;
    const ids: readonly string[] = side.clipIds;
    const added = clips.filter((c) => ids.includes(c.id));
    expect(added[0]!.start).toBeCloseTo(clips[2]!.start + clips[2]!.duration, 9); // after the reversed stretch, not over it
    expect(added.find((c) => c.params.squashOrStretch === 'squash')!.params).toMatchObject({ scaleAxis: 'X', scaleCenter: 'freeform' });
  });

  it('squashes a rolling ball along its own axis nearest the contact normal, about the contact point', () => {
    const rolling = firstDemo();
    const rolled = contactMarkers(rolling).find((m) => m.b === 'ball' && m.startFrame > 40)!;
    const added = addSquashAtContact(rolling, { objectId: 'ball', time: rolled.start, end: rolled.end, point: rolled.point, normal: markerFrom(rolled, 'ball').normal });
    const squash = added.doc.tracks.find((t) => t.stylization === 'squashStretch')!.clips.find((c) => c.params.squashOrStretch === 'squash')!;
    const ball = evaluate(rolling, squash.start + squash.duration / 2)[rolling.objects.findIndex((o) => o.id === 'ball')]!;
    // World up (the floor's normal) in the ball's own frame at the squash.
    const localUp = new Vector3(0, 1, 0).applyQuaternion(ball.quaternion.clone().invert());
    const magnitudes = [Math.abs(localUp.x), Math.abs(localUp.y), Math.abs(localUp.z)];
    expect(squash.params.scaleAxis).toBe('XYZ'[magnitudes.indexOf(Math.max(...magnitudes))]);
    if (squash.params.scaleCenter === 'freeform') expect(Math.hypot(...(squash.params.scaleCenterPoint as number[]))).toBeCloseTo(0.5, 1);
  });

  it('says so when the object is gone', () => {
    expect(addSquashAtContact(doc, { ...contact, objectId: 'nobody' }).error).toBe('That object is no longer in the scene.');
  });
});

describe('stretches sized to the motion, and a squash at every contact', () => {
  const doc = unrolled();
  const ball = doc.objects.findIndex((o) => o.id === 'ball');
  const height = (d: typeof doc, t: number) => evaluate(d, t)[ball]!.position.y;
  const contacts = contactMarkers(doc).filter((m) => m.b === 'ball').map((m) => ({ objectId: 'ball', time: m.start, end: m.end, point: m.point, normal: markerFrom(m, 'ball').normal }));

  it('a stretch into a contact starts no earlier than the top of the fall, and one out of it ends no later than the next top', () => {
    const all = addSquashAtEveryContact(doc, contacts);
    const clips = all.doc.tracks.find((t) => t.stylization === 'squashStretch')!.clips;
    for (const clip of clips.filter((c) => c.params.squashOrStretch === 'stretch')) {
      const [from, to] = clip.direction === 'forward' ? [clip.start, clip.start + clip.duration] : [clip.start + clip.duration, clip.start];
      // From its far end towards the contact the ball only comes nearer the floor: no top inside the stretch.
      const step = (to - from) / 12;
      for (let k = 0; k < 12; k++) expect(height(doc, from + (k + 1) * step), `stretch at ${clip.start.toFixed(2)} s`).toBeLessThanOrEqual(height(doc, from + k * step) + 1e-6);
    }
    // The first fall (from 2.6 at 0 s to the floor at 0.77 s) is longer than a stretch: the whole 0.3 s.
    const first = clips[0]!;
    expect(first.params.squashOrStretch).toBe('stretch');
    expect(first.duration).toBeCloseTo(0.3, 9);
  });

  it('adds a squash and its stretches at each contact as one document, skipping those that have one', () => {
    const all = addSquashAtEveryContact(doc, contacts);
    expect(all.added).toBe(contacts.length);
    expect(all.skipped).toBe(0);
    const squashes = all.doc.tracks.find((t) => t.stylization === 'squashStretch')!.clips.filter((c) => c.params.squashOrStretch === 'squash');
    expect(squashes).toHaveLength(contacts.length);
    contacts.forEach((contact, i) => expect(squashes[i]!.start).toBeLessThanOrEqual(contact.time + 1e-9));
    // The rolling end of the path (a long contact): squashed as it lands, no stretch out of it.
    const last = all.doc.tracks.find((t) => t.stylization === 'squashStretch')!.clips.at(-1)!;
    expect(last.params.squashOrStretch).toBe('squash');
    const again = addSquashAtEveryContact(all.doc, contacts);
    expect(again.doc).toBe(all.doc);
    expect(again.skipped).toBe(contacts.length);
  });
});
