import { describe, expect, it } from 'vitest';
import { addClip, copyClips, deleteClips, duplicateClips, findClip, fitsInTrack, moveClips, pasteClips, setClipTiming, toggleDirection, trimClip } from '../../src/store/edits';
import { groupObjects, renameObject, setSceneDuration, setTrackMuted, ungroup } from '../../src/store/scene-edits';
import { evaluate } from '../../src/engine/evaluate';
import { parseScene } from '../../src/io/restore';
import { serializeScene } from '../../src/io/files';
import type { SceneDoc } from '../../src/engine/schema';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

/** Ball with a scale track holding clips a [0, 1) and b [2, 3), and a bend track holding c [0, 2). */
function scene(): SceneDoc {
  return restore(
    rawScene({
      settings: { fps: 30, duration: 6 },
      objects: [object('ball', 'ball'), object('duck', 'duck')],
      tracks: [
        track('scale-1', 'scale', 'ball', [linearClip('a', 0, 1, {}), linearClip('b', 2, 1, {})]),
        track('bend-1', 'bend', 'ball', [linearClip('c', 0, 2, {})]),
        track('scale-2', 'scale', 'ball', []),
      ],
    }),
  );
}

const span = (doc: SceneDoc, id: string) => {
  const clip = findClip(doc, id)!.clip;
  return [clip.start, clip.start + clip.duration];
};
const trackOf = (doc: SceneDoc, id: string) => findClip(doc, id)!.track.id;
/** Every edit result must still be a document the restore path accepts. */
const valid = (doc: SceneDoc) => {
  const result = parseScene(serializeScene(doc));
  expect(result.ok ? [] : result.errors).toEqual([]);
  return doc;
};

describe('adding a preset clip', () => {
  it('goes on the existing track of its stylization when that range is free', () => {
    const { doc, clipId } = addClip(scene(), { target: { kind: 'object', id: 'ball' }, stylization: 'scale', start: 1, duration: 1 });
    expect(trackOf(valid(doc), clipId)).toBe('scale-1');
    expect(span(doc, clipId)).toEqual([1, 2]);
  });

  it('goes on another track of that stylization, or a new one, when the range is taken', () => {
    const first = addClip(scene(), { target: { kind: 'object', id: 'ball' }, stylization: 'scale', start: 0.5 });
    expect(trackOf(first.doc, first.clipId)).toBe('scale-2');
    const second = addClip(first.doc, { target: { kind: 'object', id: 'ball' }, stylization: 'scale', start: 0.5 });
    const newTrack = findClip(valid(second.doc), second.clipId)!.track;
    expect(['scale-1', 'scale-2']).not.toContain(newTrack.id);
    expect(newTrack).toMatchObject({ stylization: 'scale', target: { kind: 'object', id: 'ball' } });
  });

  it('prefers the track it was dropped on', () => {
    const { doc, clipId } = addClip(scene(), { target: { kind: 'object', id: 'ball' }, stylization: 'scale', start: 4, trackId: 'scale-2' });
    expect(trackOf(doc, clipId)).toBe('scale-2');
  });

  it('gives a motion path clip a path of its own that starts where the object stands', () => {
    const base = restore(rawScene({ objects: [object('duck', 'duck', { position: [2, 0.5, -1] })] }));
    const { doc, clipId } = addClip(base, { target: { kind: 'object', id: 'duck' }, stylization: 'motionPath', start: 0 });
    const params = findClip(valid(doc), clipId)!.clip.params as { pathId: string };
    expect(doc.paths.find((p) => p.id === params.pathId)!.points[0]).toEqual([2, 0.5, -1]);
    expect(evaluate(doc, 0)[0]!.position.toArray()).toEqual([2, 0.5, -1]);
    expect(evaluate(doc, 1)[0]!.position.x).toBeCloseTo(5, 4);
  });
});

describe('moving clips', () => {
  it('moves a clip into free time', () => {
    expect(span(valid(moveClips(scene(), ['a'], 0.5)), 'a')).toEqual([0.5, 1.5]);
  });

  it('refuses, all or nothing, a move that would overlap or start before 0', () => {
    const doc = scene();
    expect(moveClips(doc, ['a'], 1.5)).toBe(doc);
    expect(moveClips(doc, ['b'], -2.5)).toBe(doc);
    expect(moveClips(doc, ['a', 'c'], -0.1)).toBe(doc);
  });

  it('moves several clips together, even within one track', () => {
    const doc = valid(moveClips(scene(), ['a', 'b'], 1));
    expect(span(doc, 'a')).toEqual([1, 2]);
    expect(span(doc, 'b')).toEqual([3, 4]);
  });

  it('moves one clip to another track of the same stylization, not of another', () => {
    const doc = scene();
    expect(trackOf(moveClips(doc, ['a'], 0, 'scale-2'), 'a')).toBe('scale-2');
    expect(moveClips(doc, ['a'], 0, 'bend-1')).toBe(doc);
  });
});

describe('trimming', () => {
  it('trims either edge', () => {
    expect(span(trimClip(scene(), 'b', 'start', 1.5), 'b')).toEqual([1.5, 3]);
    expect(span(trimClip(scene(), 'b', 'end', 4), 'b')).toEqual([2, 4]);
  });

  it('stops at the neighbouring clip and keeps at least one frame', () => {
    expect(span(trimClip(scene(), 'b', 'start', 0.2), 'b')).toEqual([1, 3]);
    expect(span(trimClip(scene(), 'a', 'end', 5), 'a')).toEqual([0, 2]);
    const [start, end] = span(trimClip(scene(), 'a', 'end', -1), 'a');
    expect(end! - start!).toBeCloseTo(1 / 30, 9);
  });
});

describe('timing by typed entry', () => {
  it('sets start and duration, refusing an overlap or a non-positive duration', () => {
    const doc = scene();
    expect(span(setClipTiming(doc, 'b', 4, 0.5), 'b')).toEqual([4, 4.5]);
    expect(setClipTiming(doc, 'b', 0.5, 1)).toBe(doc);
    expect(setClipTiming(doc, 'b', 2, 0)).toBe(doc);
    expect(setClipTiming(doc, 'b', Number.NaN, 1)).toBe(doc);
  });
});

describe('duplicate, copy and paste, delete, direction', () => {
  it('duplicates right after the selection, keeping spacing', () => {
    const { doc, clipIds } = duplicateClips(scene(), ['a', 'b']);
    expect(clipIds).toHaveLength(2);
    expect(span(valid(doc), clipIds[0]!)).toEqual([3, 4]);
    expect(span(doc, clipIds[1]!)).toEqual([5, 6]);
    expect(trackOf(doc, clipIds[0]!)).toBe('scale-1');
  });

  it('pastes at the playhead onto the original track when free, else onto another with room', () => {
    const entries = copyClips(scene(), ['a']);
    const free = pasteClips(scene(), entries, 4);
    expect(span(free.doc, free.clipIds[0]!)).toEqual([4, 5]);
    expect(trackOf(free.doc, free.clipIds[0]!)).toBe('scale-1');
    const taken = pasteClips(scene(), entries, 2.5);
    expect(trackOf(valid(taken.doc), taken.clipIds[0]!)).toBe('scale-2');
    expect(findClip(taken.doc, taken.clipIds[0]!)!.clip.params).toEqual(findClip(scene(), 'a')!.clip.params);
  });

  it('deletes clips and toggles their direction', () => {
    const doc = scene();
    expect(findClip(deleteClips(doc, ['a', 'c']), 'a')).toBeNull();
    expect(deleteClips(doc, ['nope'])).toBe(doc);
    const reversed = toggleDirection(doc, ['a']);
    expect(findClip(reversed, 'a')!.clip.direction).toBe('reverse');
    expect(findClip(toggleDirection(reversed, ['a']), 'a')!.clip.direction).toBe('forward');
  });
});

describe('rows, tracks and the scene', () => {
  it('renames objects (trimmed, never empty), mutes tracks, sets the duration', () => {
    const doc = scene();
    expect(renameObject(doc, 'ball', '  Red ball ').objects[0]!.name).toBe('Red ball');
    expect(renameObject(doc, 'ball', '   ')).toBe(doc);
    expect(setTrackMuted(doc, 'bend-1', true).tracks[1]!.muted).toBe(true);
    expect(setSceneDuration(doc, 8).settings.duration).toBe(8);
    for (const bad of [0, -1, Number.NaN, Infinity]) expect(setSceneDuration(doc, bad)).toBe(doc);
  });

  it('groups objects; a group track deforms every member, and ungrouping removes its tracks', () => {
    const { doc: grouped, groupId } = groupObjects(scene(), ['ball', 'duck']);
    expect(groupId).not.toBeNull();
    const { doc } = addClip(grouped, { target: { kind: 'group', id: groupId! }, stylization: 'bend', start: 3, duration: 1 });
    valid(doc);
    const poses = evaluate(doc, 4);
    expect(Math.max(...poses[1]!.lattice.map(Math.abs))).toBeGreaterThan(0.01); // the duck, whose only track is the group's
    const back = ungroup(doc, groupId!);
    expect(back.groups).toHaveLength(0);
    expect(back.tracks.some((t) => t.target.kind === 'group')).toBe(false);
    expect(groupObjects(scene(), ['ball']).groupId).toBeNull();
  });

  it('checks free ranges with half-open spans', () => {
    const t = scene().tracks[0]!;
    expect(fitsInTrack(t, 1, 1)).toBe(true);
    expect(fitsInTrack(t, 0.99, 1)).toBe(false);
    expect(fitsInTrack(t, 0.5, 1, new Set(['a']))).toBe(true);
  });
});
