// Pure edits behind the scene essentials: multi-clip editing, objects, the scene, history labels.
import { beforeEach, describe, expect, it } from 'vitest';
import { loadDemoScene } from '../../src/io/demo';
import { parseScene } from '../../src/io/restore';
import { addClip, findClip } from '../../src/store/edits';
import { clipsOfActiveKind, isMixed, patchClipsEasing, setClipsDirection, setClipsParam, setClipsTiming } from '../../src/store/multi-clip-edits';
import { addObject, duplicateObjects, removeObjects, setObjectsHidden, setObjectTransform } from '../../src/store/object-edits';
import { emptyScene, groupObjects, lastClipEnd, renameScene } from '../../src/store/scene-edits';
import { useScene } from '../../src/store/scene-store';
import { extendedDuration } from '../../src/ui/timeline/scene-end';
import { TimerClock } from '../../src/ui/viewport/timer-clock';

const params = (doc: ReturnType<typeof loadDemoScene>, id: string) => findClip(doc, id)!.clip.params;

describe('multi-clip edits', () => {
  const withThirdBend = () => addClip(loadDemoScene(), { target: { kind: 'object', id: 'fish' }, stylization: 'bend', start: 3 });

  it('edits the active clip and the selected clips of its kind, active first', () => {
    const { doc, clipId } = withThirdBend();
    const kinds = clipsOfActiveKind(doc, [clipId, 'ball-squash-1', 'fish-bend-1', 'fish-bend-2']).map((l) => l.clip.id);
    expect(kinds).toEqual([clipId, 'fish-bend-1', 'fish-bend-2']);
    expect(clipsOfActiveKind(doc, ['ball-squash-1', 'fish-bend-1']).map((l) => l.clip.id)).toEqual(['ball-squash-1']);
    expect(clipsOfActiveKind(doc, ['gone', 'fish-bend-1'])).toEqual([]);
  });

  it('sets one parameter on every clip as one document change; the same value is no change', () => {
    const { doc, clipId } = withThirdBend();
    const ids = ['fish-bend-1', 'fish-bend-2', clipId];
    const next = setClipsParam(doc, ids, 'bendFactor', 1.5);
    for (const id of ids) expect(params(next, id).bendFactor).toBe(1.5);
    expect(params(next, 'fish-bend-1').bendDirection).toBe('+Y');
    expect(setClipsParam(next, ids, 'bendFactor', 1.5)).toBe(next);
    expect(doc.tracks.flatMap((t) => t.clips).find((c) => c.id === 'fish-bend-1')!.params.bendFactor).toBe(0.4);
  });

  it('sets one component of a vector and keeps each clip’s others', () => {
    let doc = loadDemoScene();
    const a = addClip(doc, { target: { kind: 'object', id: 'ball' }, stylization: 'scale', start: 0 });
    doc = setClipsParam(a.doc, [a.clipId], 'endScale', [2, 3, 4]);
    const b = addClip(doc, { target: { kind: 'object', id: 'fish' }, stylization: 'scale', start: 0 });
    const next = setClipsParam(b.doc, [a.clipId, b.clipId], 'endScale', (old: unknown) => [9, (old as number[])[1], (old as number[])[2]]);
    expect(params(next, a.clipId).endScale).toEqual([9, 3, 4]);
    expect(params(next, b.clipId).endScale).toEqual([9, ...(params(b.doc, b.clipId).endScale as number[]).slice(1)]);
  });

  it('sets easing and direction on all; timing all or none', () => {
    const doc = loadDemoScene();
    const ids = ['fish-bend-1', 'fish-bend-2'];
    const eased = patchClipsEasing(doc, ids, { mode: 'none', endSpeed: 2 });
    for (const id of ids) expect(findClip(eased, id)!.clip.easing).toEqual({ mode: 'none', startSpeed: 1, endSpeed: 2 });
    const forward = setClipsDirection(doc, ids, 'forward');
    expect(ids.map((id) => findClip(forward, id)!.clip.direction)).toEqual(['forward', 'forward']);
    const short = setClipsTiming(doc, ids, { duration: 0.5 });
    expect(ids.map((id) => findClip(short, id)!.clip.duration)).toEqual([0.5, 0.5]);
    // The same start for two clips of one track would overlap them: refused whole.
    expect(setClipsTiming(doc, ids, { start: 0.2 })).toBe(doc);
    // 1.2 s each: the first would run into the second.
    expect(setClipsTiming(doc, ids, { duration: 1.2 })).toBe(doc);
    expect(setClipsTiming(doc, ids, { duration: -1 })).toBe(doc);
  });

  it('calls values mixed when they differ, deeply', () => {
    expect(isMixed([0.4, 0.4])).toBe(false);
    expect(isMixed([0.4, 0.5])).toBe(true);
    expect(isMixed([[1, 2, 3], [1, 2, 3]])).toBe(false);
    expect(isMixed([[1, 2, 3], [1, 2, 4]])).toBe(true);
  });
});

describe('object edits', () => {
  it('adds a bundled model standing on the floor at a free spot, with a fresh name', () => {
    const first = addObject(loadDemoScene(), 'duck');
    const duck = first.doc.objects.find((o) => o.id === first.objectId)!;
    expect(duck).toMatchObject({ name: 'Duck', model: 'duck', position: [0, 0.43, 1.5], hidden: false });
    const second = addObject(first.doc, 'duck');
    const other = second.doc.objects.find((o) => o.id === second.objectId)!;
    expect(other.name).toBe('Duck 2');
    expect(other.position[0]).not.toBe(0);
    expect(addObject(loadDemoScene(), 'teapot').objectId).toBeNull();
    // What it adds survives the restore path, as a saved file would.
    expect(parseScene(second.doc).ok).toBe(true);
  });

  it('removes objects with their tracks, and empties groups away', () => {
    const grouped = groupObjects(loadDemoScene(), ['ball', 'fish']);
    const withTrack = addClip(grouped.doc, { target: { kind: 'group', id: grouped.groupId! }, stylization: 'scale', start: 0 }).doc;
    const noBall = removeObjects(withTrack, ['ball']);
    expect(noBall.objects.map((o) => o.id)).toEqual(['floor', 'fish']);
    expect(noBall.tracks.some((t) => t.target.id === 'ball')).toBe(false);
    expect(noBall.groups[0]!.members).toEqual(['fish']);
    const neither = removeObjects(noBall, ['fish']);
    expect(neither.groups).toEqual([]);
    expect(neither.tracks).toEqual([]);
    expect(removeObjects(neither, ['nobody'])).toBe(neither);
  });

  it('duplicates an object beside it with its clips, and a copy of the path it follows', () => {
    const doc = loadDemoScene();
    const { doc: next, objectIds } = duplicateObjects(doc, ['ball']);
    const copy = next.objects.find((o) => o.id === objectIds[0])!;
    expect(copy.name).toBe('Ball copy');
    expect(copy.position).toEqual([-2.5, 2.5, 0]);
    const tracks = next.tracks.filter((t) => t.target.id === copy.id);
    expect(tracks.map((t) => t.stylization)).toEqual(['motionPath', 'squashStretch']);
    const pathId = tracks[0]!.clips[0]!.params.pathId as string;
    expect(pathId).not.toBe('bounce-path');
    expect(next.paths.find((p) => p.id === pathId)!.points[0]).toEqual([-2.5, 2.6, 0]);
    expect(parseScene(next)).toMatchObject({ ok: true, warnings: [] });
  });

  it('places the rest pose within range, and hides', () => {
    const doc = loadDemoScene();
    const moved = setObjectTransform(doc, 'ball', { position: [1, 2, 3], rotation: [0, 90, 0] });
    expect(moved.objects.find((o) => o.id === 'ball')).toMatchObject({ position: [1, 2, 3], rotation: [0, 90, 0], scale: [1, 1, 1] });
    expect(setObjectTransform(doc, 'ball', { scale: [0, 1, 1] })).toBe(doc);
    expect(setObjectTransform(doc, 'ball', { position: [Infinity, 0, 0] })).toBe(doc);
    expect(setObjectTransform(moved, 'ball', { position: [1, 2, 3] })).toBe(moved);
    const hidden = setObjectsHidden(doc, ['ball', 'fish'], true);
    expect(hidden.objects.filter((o) => o.hidden).map((o) => o.id)).toEqual(['ball', 'fish']);
    expect(setObjectsHidden(hidden, ['ball'], true)).toBe(hidden);
  });
});

describe('scene edits', () => {
  it('a new scene is empty but for a floor, and valid', () => {
    const doc = emptyScene();
    expect(doc.objects.map((o) => o.model)).toEqual(['floor']);
    expect(parseScene(doc)).toMatchObject({ ok: true, warnings: [], doc });
  });

  it('renames the scene, refusing an empty or unchanged name', () => {
    const doc = emptyScene();
    expect(renameScene(doc, '  Bouncing ball ').name).toBe('Bouncing ball');
    expect(renameScene(doc, '   ')).toBe(doc);
    expect(renameScene(doc, 'Untitled')).toBe(doc);
  });

  it('finds the last clip’s end and rounds an extension up to a frame', () => {
    expect(lastClipEnd(emptyScene())).toBe(0);
    expect(lastClipEnd(loadDemoScene())).toBe(3.75);
    expect(extendedDuration(5.2, 30)).toBeCloseTo(5.2, 9);
    expect(extendedDuration(5.21, 30)).toBeCloseTo(5.2333333, 6);
  });
});

describe('history labels', () => {
  beforeEach(() => useScene.setState({ doc: loadDemoScene(), past: [], future: [], gestureBase: null, gestureStart: null }));

  it('undo and redo return the label of the step they undid or redid', () => {
    const store = () => useScene.getState();
    store().apply((doc) => renameScene(doc, 'One'), 'rename scene');
    store().beginGesture('move object');
    store().preview((doc) => setObjectTransform(doc, 'ball', { position: [0, 1, 0] }));
    store().commitGesture();
    expect(store().past.map((s) => s.label)).toEqual(['rename scene', 'move object']);
    expect(store().undo()).toBe('move object');
    expect(store().undo()).toBe('rename scene');
    expect(store().undo()).toBeNull();
    expect(store().redo()).toBe('rename scene');
    expect(store().doc.name).toBe('One');
  });
});

describe('TimerClock (r3f’s clock on THREE.Timer)', () => {
  it('starts on the first delta and counts elapsed time', async () => {
    const clock = new TimerClock();
    expect(clock.getDelta()).toBe(0);
    expect(clock.running).toBe(true);
    await new Promise((resolve) => setTimeout(resolve, 20));
    const delta = clock.getDelta();
    expect(delta).toBeGreaterThan(0.01);
    expect(clock.elapsedTime).toBeCloseTo(delta, 9);
    clock.stop();
    expect(clock.running).toBe(false);
    expect(clock.getDelta()).toBe(0);
  });
});
