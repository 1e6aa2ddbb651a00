// The camera a scene keeps (settings.camera): read through restore like any field, and kept by
// the store outside history, since a view is not an edit.
import { beforeEach, describe, expect, it } from 'vitest';
import type { SavedCamera } from '../../src/engine/schema';
import { loadDemoScene } from '../../src/io/demo';
import { parseScene } from '../../src/io/restore';
import { renameObject } from '../../src/store/scene-edits';
import { useScene } from '../../src/store/scene-store';

const store = () => useScene.getState();
const high: SavedCamera = { position: [0, 9, 4], target: [0, 0, 0], fov: 40 };
const low: SavedCamera = { position: [3, 1, 6], target: [0, 1, 0], fov: 50 };

describe('restore: settings.camera', () => {
  const withCamera = (camera: unknown) => JSON.stringify({ ...loadDemoScene(), settings: { fps: 30, duration: 4, camera } });

  it('keeps a valid camera', () => {
    const result = parseScene(withCamera(high));
    expect(result.ok && result.doc.settings.camera).toEqual(high);
    expect(result.ok && result.warnings).toEqual([]);
  });

  it('leaves out a camera it cannot read, says where, and reads the rest', () => {
    const result = parseScene(withCamera({ position: [0, 'up', 4], target: [0, 0, 0], fov: 40 }));
    if (!result.ok) throw new Error(result.errors.join());
    expect(result.doc.settings.camera).toBeUndefined();
    expect(result.doc.settings.fps).toBe(30);
    expect(result.warnings).toHaveLength(1);
    expect(result.warnings[0]).toMatch(/^settings\.camera\.position\[1\]: .*; left it out$/);
  });

  it('refuses a field of view outside 10–120 degrees', () => {
    const result = parseScene(withCamera({ ...high, fov: 179 }));
    expect(result.ok && result.doc.settings.camera).toBeUndefined();
  });
});

describe('the store keeps the camera outside history', () => {
  beforeEach(() => useScene.setState({ doc: loadDemoScene(), sceneId: 's-demo', past: [], future: [], gestureBase: null, gestureStart: null }));

  it('setCamera changes the document without an undo step', () => {
    store().setCamera(high);
    expect(store().doc.settings.camera).toEqual(high);
    expect(store().past).toHaveLength(0);
  });

  it('undo and redo of an edit keep the camera where it is now', () => {
    store().apply((doc) => renameObject(doc, 'ball', 'Bouncer'));
    store().setCamera(low);
    store().undo();
    expect(store().doc.objects.find((o) => o.id === 'ball')!.name).toBe('Ball');
    expect(store().doc.settings.camera).toEqual(low);
    store().setCamera(high);
    store().redo();
    expect(store().doc.objects.find((o) => o.id === 'ball')!.name).toBe('Bouncer');
    expect(store().doc.settings.camera).toEqual(high);
  });

  it('undo back into another scene brings back that scene\'s own camera', () => {
    store().setCamera(high);
    store().open({ doc: { ...loadDemoScene(), name: 'Other' }, label: 'open other' });
    store().setCamera(low);
    store().undo();
    expect(store().sceneId).toBe('s-demo');
    expect(store().doc.settings.camera).toEqual(high);
  });

  it('an equal camera is no change (the document keeps its identity)', () => {
    store().setCamera(high);
    const doc = store().doc;
    store().setCamera({ ...high, position: [...high.position] });
    expect(store().doc).toBe(doc);
  });
});
