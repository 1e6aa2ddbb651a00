// Where a dropped preset lands (issue 21, store/drop-placement.ts).
import { describe, expect, it } from 'vitest';
import { dropPlacement, NEW_CLIP_SECONDS, type DropContext } from '../../src/store/drop-placement';
import type { SceneDoc } from '../../src/engine/schema';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

const empty = () => restore(rawScene({ settings: { fps: 30, duration: 4 }, objects: [object('ball', 'ball')] }));
const moving = () =>
  restore(rawScene({
    settings: { fps: 30, duration: 4 },
    objects: [object('duck', 'duck'), object('fish', 'fish')],
    paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0]] }],
    groups: [{ id: 'g', name: 'g', members: ['duck', 'fish'] }],
    tracks: [track('m', 'motionPath', 'duck', [linearClip('a', 0.5, 1.5, { pathId: 'p' }), linearClip('b', 2.5, 1, { pathId: 'p' })])],
  }));
const at = (doc: SceneDoc, context: Partial<DropContext> & Pick<DropContext, 'stylization' | 'time'>) =>
  dropPlacement(doc, { target: { kind: 'object', id: doc.objects[0]!.id }, threshold: 0.1, playhead: 0, contacts: [], free: false, ...context });

describe('drop placement', () => {
  it('a motion path on an object that has none runs from the drop to the scene’s end', () => {
    expect(at(empty(), { stylization: 'motionPath', time: 0.04 })).toEqual({ start: 0, duration: 4, reason: 'to end' });
    const later = at(empty(), { stylization: 'motionPath', time: 1.51 });
    expect(later.start).toBeCloseTo(1.5, 9);
    expect(later.start + later.duration).toBeCloseTo(4, 9);
  });

  it('a second motion path takes the default length', () => {
    expect(at(moving(), { stylization: 'motionPath', time: 3.7 }).duration).toBe(NEW_CLIP_SECONDS);
  });

  it('Arc, Staging and Follow Through take the span of the motion path clip under the drop, else the nearest', () => {
    for (const stylization of ['arc', 'staging', 'followThrough'] as const) {
      expect(at(moving(), { stylization, time: 1 })).toMatchObject({ start: 0.5, duration: 1.5, reason: 'motion' });
      expect(at(moving(), { stylization, time: 3.9 })).toMatchObject({ start: 2.5, duration: 1 });
      expect(at(moving(), { stylization, time: 2.4 })).toMatchObject({ start: 2.5, duration: 1 });
      expect(at(moving(), { stylization, time: 2.1 })).toMatchObject({ start: 0.5, duration: 1.5 });
    }
    // A group takes its members' motion.
    expect(at(moving(), { stylization: 'arc', time: 1, target: { kind: 'group', id: 'g' } })).toMatchObject({ start: 0.5, duration: 1.5 });
    // An object with no motion path: the default length.
    expect(at(moving(), { stylization: 'arc', time: 1, target: { kind: 'object', id: 'fish' } }).duration).toBe(NEW_CLIP_SECONDS);
  });

  it('a Squash & Stretch near a contact is a squash centred on it; far from any, the default length', () => {
    const contacts = [{ start: 0.7, end: 0.7 }, { start: 1.8, end: 1.9 }];
    const near = at(empty(), { stylization: 'squashStretch', time: 1.62, contacts });
    expect(near.reason).toBe('contact');
    expect(near.start + near.duration / 2).toBeCloseTo(1.85, 9);
    expect(near.duration).toBeCloseTo(5 / 30, 9);
    expect(at(empty(), { stylization: 'squashStretch', time: 3, contacts }).reason).toBe('snapped');
  });

  it('otherwise snaps either edge to 0, the scene’s end, clip edges, the playhead and contacts, or to a frame', () => {
    expect(at(empty(), { stylization: 'rotate', time: 2.95 })).toMatchObject({ start: 3, duration: 1 }); // its end on the scene's end
    expect(at(moving(), { stylization: 'rotate', time: 2.04 })).toMatchObject({ start: 2 }); // its start on a clip's end
    expect(at(empty(), { stylization: 'rotate', time: 1.2, playhead: 1.25 }).start).toBeCloseTo(1.25, 9);
    expect(at(empty(), { stylization: 'rotate', time: 1.213 }).start).toBeCloseTo(36 / 30, 9);
  });

  it('Alt places freely: where it is dropped, the default length', () => {
    expect(at(moving(), { stylization: 'arc', time: 1.013, free: true })).toEqual({ start: 1.013, duration: 1, reason: 'free' });
    expect(at(empty(), { stylization: 'motionPath', time: 1.013, free: true })).toEqual({ start: 1.013, duration: 1, reason: 'free' });
  });
});
