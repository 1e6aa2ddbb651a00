// compileScene(doc, previous): an edited document reuses what the tracks it kept compiled to.
// The oracle is the cold compile of the same document: the same curves, the same tables, the
// same poses at every frame.
import { describe, expect, it } from 'vitest';
import { compileScene, type CompiledScene } from '../../src/engine/compile';
import { evaluate } from '../../src/engine/evaluate';
import type { SceneDoc } from '../../src/engine/schema';
import { loadDemoScene } from '../../src/io/demo';
import { moveClips, setClipTiming } from '../../src/store/edits';
import { moveVertex } from '../../src/store/path-edits';
import { renameObject, setTrackMuted } from '../../src/store/scene-edits';

/** What the frame loop reads of a compiled scene, as plain data. */
function tables(scene: CompiledScene) {
  return {
    curves: [...scene.curves],
    actions: scene.tracks.map((track) => [track.action.type, track.first, track.count, Array.from(track.targets)]),
    timings: Array.from(scene.timings),
    curveData: Array.from(scene.curveData),
    curveBounds: Array.from(scene.curveBounds),
    targetList: Array.from(scene.targetList),
  };
}

/** Every pose of `doc` at each frame, the document compiled on its own (a copy: no track of it was compiled before). */
function posesAlone(doc: SceneDoc): number[][] {
  const copy = structuredClone(doc);
  const frames = Math.round(doc.settings.duration * doc.settings.fps);
  const out: number[][] = [];
  for (let f = 0; f <= frames; f += 3) {
    out.push(evaluate(copy, f / doc.settings.fps).flatMap((pose) => [...pose.position.toArray(), ...pose.quaternion.toArray(), ...pose.lattice]));
  }
  return out;
}

function posesAfter(original: SceneDoc, edited: SceneDoc): number[][] {
  evaluate(original, 0); // compiled last: the edit compiles from its memos
  const frames = Math.round(edited.settings.duration * edited.settings.fps);
  const out: number[][] = [];
  for (let f = 0; f <= frames; f += 3) {
    out.push(evaluate(edited, f / edited.settings.fps).flatMap((pose) => [...pose.position.toArray(), ...pose.quaternion.toArray(), ...pose.lattice]));
  }
  return out;
}

const ball = () => loadDemoScene('ball');
const EDITS: [string, (doc: SceneDoc) => SceneDoc][] = [
  // A squash clip moved: its pause moves in the kept motion path track's curve.
  ['a squash clip moved', (doc) => moveClips(doc, ['ball-squash-4'], 0.1)],
  ['a squash clip lengthened', (doc) => setClipTiming(doc, 'ball-squash-4', 3.258, 0.3)],
  ['the squash track muted (the pauses go)', (doc) => setTrackMuted(doc, 'ball-squash', true)],
  ['a bend clip moved (no other track reads it)', (doc) => moveClips(doc, ['fish-bend-2'], 0.2)],
  ['a vertex of the fish’s path moved (the arc reads it)', (doc) => moveVertex(doc, 'swim-path', 1, [0.5, 2.4, -1])],
  ['an object renamed (the objects change)', (doc) => renameObject(doc, 'fish', 'Carp')],
];

describe('compiling an edited document from the one before it', () => {
  for (const [name, edit] of EDITS) {
    it(`${name}: the same tables and poses as compiling it alone`, () => {
      const original = ball();
      const edited = edit(original);
      expect(edited).not.toBe(original);
      const previous = compileScene(original);
      expect(tables(compileScene(edited, previous.memos))).toEqual(tables(compileScene(edited)));
      expect(posesAfter(original, edited)).toEqual(posesAlone(edited));
    });
  }

  it('reuses the clips of the tracks it kept, and compiles again the ones whose curves changed', () => {
    const original = ball();
    const previous = compileScene(original);
    // The compiled tracks are in phase order: a clip is found by its timing.
    const clipAt = (scene: CompiledScene, start: number, duration: number) => scene.tracks.flatMap((t) => t.clips).find((c) => c.start === start && c.duration === duration);
    const edited = moveClips(original, ['ball-squash-4'], 0.1);
    expect(edited).not.toBe(original);
    const next = compileScene(edited, previous.memos);
    const bend = original.tracks.find((t) => t.id === 'fish-bend')!.clips[0]!;
    expect(clipAt(next, bend.start, bend.duration)).toBe(clipAt(previous, bend.start, bend.duration));
    // The ball's motion path is kept as a track, but the squash's pause moved in its curve.
    const path = original.tracks.find((t) => t.id === 'ball-path')!.clips[0]!;
    expect(clipAt(next, path.start, path.duration)).not.toBe(clipAt(previous, path.start, path.duration));
    // A path edit compiles every track again (the paths are read by motion paths and arcs).
    const moved = compileScene(moveVertex(original, 'swim-path', 1, [0.5, 2.4, -1]), previous.memos);
    expect(clipAt(moved, bend.start, bend.duration)).not.toBe(clipAt(previous, bend.start, bend.duration));
  });
});
