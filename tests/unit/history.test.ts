import { beforeEach, describe, expect, it } from 'vitest';
import { moveClips } from '../../src/store/edits';
import { renameObject } from '../../src/store/scene-edits';
import { loadDemoScene } from '../../src/io/demo';
import { useScene } from '../../src/store/scene-store';
import { useUi } from '../../src/store/ui-store';

const store = () => useScene.getState();
const ballName = () => store().doc.objects.find((o) => o.id === 'ball')!.name;
const clipStart = (id: string) => store().doc.tracks.flatMap((t) => t.clips).find((c) => c.id === id)!.start;

describe('undo and redo', () => {
  beforeEach(() => useScene.setState({ doc: loadDemoScene(), sceneId: 's-demo', past: [], future: [], gestureBase: null, gestureStart: null }));

  it('undoes and redoes a sequence of edits in order', () => {
    store().apply((doc) => renameObject(doc, 'ball', 'One'));
    store().apply((doc) => renameObject(doc, 'ball', 'Two'));
    store().undo();
    expect(ballName()).toBe('One');
    store().undo();
    expect(ballName()).toBe('Ball');
    store().undo(); // nothing left: no change
    expect(ballName()).toBe('Ball');
    store().redo();
    store().redo();
    expect(ballName()).toBe('Two');
  });

  it('a refused edit is not a step', () => {
    store().apply((doc) => renameObject(doc, 'ball', ''));
    expect(store().past).toHaveLength(0);
  });

  it('a new edit clears redo; selection and zoom do not', () => {
    store().apply((doc) => renameObject(doc, 'ball', 'One'));
    store().undo();
    useUi.getState().selectClips(['fish-bend-1']);
    useUi.getState().setZoom(300);
    useUi.getState().selectObject('ball');
    expect(store().future).toHaveLength(1);
    store().apply((doc) => renameObject(doc, 'ball', 'Other'));
    expect(store().future).toHaveLength(0);
  });

  it('a whole drag is one step, previewed live from where it began', () => {
    store().beginGesture();
    for (const delta of [0.1, 0.2, 0.3]) store().preview((doc) => moveClips(doc, ['fish-bend-2'], delta));
    expect(clipStart('fish-bend-2')).toBeCloseTo(1.8, 9);
    store().commitGesture();
    expect(store().past).toHaveLength(1);
    store().undo();
    expect(clipStart('fish-bend-2')).toBe(1.5);
    store().redo();
    expect(clipStart('fish-bend-2')).toBeCloseTo(1.8, 9);
  });

  it('a cancelled or motionless drag leaves no step', () => {
    store().beginGesture();
    store().preview((doc) => moveClips(doc, ['fish-bend-2'], 0.2));
    store().cancelGesture();
    expect(clipStart('fish-bend-2')).toBe(1.5);
    store().beginGesture();
    store().commitGesture();
    expect(store().past).toHaveLength(0);
  });

  it('a prepared drag makes its preparation once: what it changed keeps its identity through the previews, and it undoes with the drag', () => {
    const before = store().doc;
    let prepared = 0;
    store().beginGesture('move curve point', (doc) => {
      prepared++;
      return renameObject(doc, 'ball', 'Prepared');
    });
    expect(store().doc).toBe(before); // nothing shows until the first preview
    store().preview((doc) => moveClips(doc, ['fish-bend-2'], 0.1));
    const objects = store().doc.objects;
    store().preview((doc) => moveClips(doc, ['fish-bend-2'], 0.2));
    expect(store().doc.objects).toBe(objects);
    expect(prepared).toBe(1);
    expect(ballName()).toBe('Prepared');
    expect(clipStart('fish-bend-2')).toBeCloseTo(1.7, 9);
    store().commitGesture();
    expect(store().past).toHaveLength(1);
    store().undo();
    expect(store().doc).toBe(before);
    // A prepared drag without a preview leaves no step.
    store().beginGesture('move curve point', (doc) => renameObject(doc, 'ball', 'Prepared'));
    store().commitGesture();
    expect(store().doc).toBe(before);
    expect(store().past).toHaveLength(0);
  });

  it('opening a document is a step; a malformed one changes nothing', () => {
    const before = store().doc;
    expect(store().load('{"format": "nope"}', 'bad.json')).toBe(false);
    expect(store().doc).toBe(before);
    expect(store().loadReport?.errors[0]).toContain('format');
    expect(store().load(JSON.stringify({ ...before, name: 'Other' }), 'other.json')).toBe(true);
    store().undo();
    expect(store().doc).toBe(before);
  });

  it('opening a document starts a record of its own; undo brings back the scene and its record together', () => {
    const before = store().doc;
    expect(store().load(JSON.stringify({ ...before, name: 'Opened' }), 'opened.json')).toBe(true);
    const openedId = store().sceneId;
    expect(openedId).not.toBe('s-demo');
    store().apply((doc) => renameObject(doc, 'ball', 'Edited in the opened scene'));
    expect(store().sceneId).toBe(openedId); // an edit stays in its scene's record
    store().open({ doc: { ...before, name: 'Keep A' }, sceneId: 's-keep-a', label: 'open “Keep A”' });
    expect(store().sceneId).toBe('s-keep-a');
    expect(store().undo()).toBe('open “Keep A”');
    expect(store().sceneId).toBe(openedId);
    expect(ballName()).toBe('Edited in the opened scene');
    store().undo();
    store().undo();
    expect(store().sceneId).toBe('s-demo');
    expect(store().doc).toBe(before);
    store().redo();
    expect(store().sceneId).toBe(openedId);
  });

  it('retargeting moves the open scene and its history of one record to a copy, and no other', () => {
    store().apply((doc) => renameObject(doc, 'ball', 'One'));
    store().open({ doc: store().doc, sceneId: 's-other', label: 'open other' });
    store().apply((doc) => renameObject(doc, 'ball', 'Two'));
    store().retarget('s-other', 's-copy', 'Other (copy)');
    expect(store().sceneId).toBe('s-copy');
    expect(store().doc.name).toBe('Other (copy)');
    expect(store().past.map((entry) => entry.sceneId)).toEqual(['s-demo', 's-demo', 's-copy']);
  });
});
