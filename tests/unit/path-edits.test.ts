// Path edits (store/path-edits.ts): pure, one document each, refused edits return the same document.
import { describe, expect, it } from 'vitest';
import { evaluate } from '../../src/engine/evaluate';
import { shapePoints } from '../../src/engine/path-shapes';
import {
  createPathForClip, deleteVertex, insertVertex, moveVertex, pathsOfObject, setPathProps, setShapeParams, translatePath,
} from '../../src/store/path-edits';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

const base = () => restore(rawScene({
  objects: [object('ball', 'ball', { position: [1, 2, 3] })],
  paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], smoothness: 0 }],
  tracks: [track('t', 'motionPath', 'ball', [linearClip('c', 0, 1, { pathId: 'p' })])],
}));

describe('path edits', () => {
  it('creates a helix for a clip, starting where its object stands', () => {
    const doc = createPathForClip(base(), 'c', 'helix');
    const pathId = doc.tracks[0]!.clips[0]!.params.pathId as string;
    const path = doc.paths.find((p) => p.id === pathId)!;
    expect(path.shape?.kind).toBe('helix');
    expect(path.points[0]!.map((c) => Number(c.toFixed(9)))).toEqual([1, 2, 3]);
    expect(path.points).toEqual(shapePoints(path.shape!));
    // The clip's old path, used by nothing else, is gone: no stray line.
    expect(doc.paths.map((p) => p.id)).toEqual([pathId]);
  });

  it('keeps the old path when another clip still moves along it', () => {
    const shared = restore(rawScene({
      objects: [object('ball', 'ball')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0]] }],
      tracks: [track('t', 'motionPath', 'ball', [linearClip('c', 0, 1, { pathId: 'p' }), linearClip('d', 2, 1, { pathId: 'p' })])],
    }));
    const doc = createPathForClip(shared, 'c', 'circle');
    expect(doc.paths.map((p) => p.id)).toContain('p');
    expect(doc.paths).toHaveLength(2);
  });

  it('a new Bounce path gives a clip still on the default Easing physical timing, and leaves a chosen Easing alone', () => {
    const eased = restore(rawScene({
      objects: [object('ball', 'ball')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0]] }],
      tracks: [track('t', 'motionPath', 'ball', [{ id: 'c', start: 0, duration: 2, params: { pathId: 'p' } }, linearClip('d', 3, 1, { pathId: 'p' })])],
    }));
    const bounced = createPathForClip(eased, 'c', 'bounce');
    expect(bounced.tracks[0]!.clips[0]!.easing.mode).toBe('physical');
    expect(createPathForClip(eased, 'd', 'bounce').tracks[0]!.clips[1]!.easing.mode).toBe('none');
    expect(createPathForClip(eased, 'c', 'circle').tracks[0]!.clips[0]!.easing.mode).toBe('slowInSlowOut');
  });

  it('creates a freeform path as a short line', () => {
    const doc = createPathForClip(base(), 'c', 'freeform');
    const path = doc.paths.at(-1)!;
    expect(path.shape).toBeUndefined();
    expect(path.points).toEqual([[1, 2, 3], [3, 2, 3]]);
  });

  it('changing a shape parameter reshapes the path; out of range is refused', () => {
    const doc = createPathForClip(base(), 'c', 'circle');
    const id = doc.paths.at(-1)!.id;
    const bigger = setShapeParams(doc, id, { radius: 3 });
    const centre = bigger.paths.at(-1)!.shape!.position;
    for (const p of bigger.paths.at(-1)!.points) expect(Math.hypot(p[0] - centre[0], p[2] - centre[2])).toBeCloseTo(3, 9);
    expect(setShapeParams(doc, id, { radius: -1 })).toBe(doc);
    expect(setShapeParams(doc, 'p', { radius: 2 })).toBe(doc); // freeform: no shape
  });

  it('editing a vertex of a shape makes it freeform, keeping its vertices', () => {
    const doc = createPathForClip(base(), 'c', 'polygon');
    const id = doc.paths.at(-1)!.id;
    const moved = moveVertex(doc, id, 2, [9, 9, 9]);
    expect(moved.paths.at(-1)!.shape).toBeUndefined();
    expect(moved.paths.at(-1)!.points[2]).toEqual([9, 9, 9]);
    expect(moved.paths.at(-1)!.points[3]).toEqual(doc.paths.at(-1)!.points[3]);
    // The shape is still in the document before: undo (the store's previous document) brings it back.
    expect(doc.paths.at(-1)!.shape?.kind).toBe('polygon');
  });

  it('inserts and deletes vertices, keeping at least two', () => {
    const doc = base();
    const inserted = insertVertex(doc, 'p', 1, [0.5, 1, 0]);
    expect(inserted.paths[0]!.points).toEqual([[0, 0, 0], [0.5, 1, 0], [1, 0, 0], [2, 0, 0]]);
    const deleted = deleteVertex(inserted, 'p', 0);
    expect(deleted.paths[0]!.points).toEqual([[0.5, 1, 0], [1, 0, 0], [2, 0, 0]]);
    const two = deleteVertex(doc, 'p', 1);
    expect(deleteVertex(two, 'p', 0)).toBe(two);
    expect(moveVertex(doc, 'p', 7, [0, 0, 0])).toBe(doc);
    expect(moveVertex(doc, 'p', 0, [Infinity, 0, 0])).toBe(doc);
  });

  it('moving a whole path moves the animation with it, timing unchanged (Figure 2h)', () => {
    const doc = base();
    const moved = translatePath(doc, 'p', [0, 5, 0]);
    expect(evaluate(moved, 0.5)[0]!.position.toArray()).toEqual([expect.closeTo(1, 5), 5, 0]);
    expect(moved.tracks).toBe(doc.tracks);
    const shaped = createPathForClip(doc, 'c', 'star');
    const id = shaped.paths.at(-1)!.id;
    const shifted = translatePath(shaped, id, [1, 0, 0]);
    expect(shifted.paths.at(-1)!.shape?.kind).toBe('star');
    expect(shifted.paths.at(-1)!.points[0]![0]).toBeCloseTo(shaped.paths.at(-1)!.points[0]![0] + 1, 9);
  });

  it('sets Smoothness and Closed, refusing out of range', () => {
    const doc = base();
    expect(setPathProps(doc, 'p', { smoothness: 1, closed: true }).paths[0]).toMatchObject({ smoothness: 1, closed: true });
    expect(setPathProps(doc, 'p', { smoothness: 2 })).toBe(doc);
    expect(setPathProps(doc, 'p', { smoothness: 0 })).toBe(doc);
  });

  it('lists the paths an object’s clips use', () => {
    expect(pathsOfObject(base(), 'ball')).toEqual(['p']);
  });
});
