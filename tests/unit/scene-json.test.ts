// Autosave's text (io/scene-json.ts) against the oracle, JSON.stringify, over random JSON values and
// over runs of real edits: cached pieces never make a text that differs from the document's own.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { SceneDoc } from '../../src/engine/schema';
import { DEMO_SCENES, loadDemoScene, type DemoName } from '../../src/io/demo';
import { applyScenePatch, sceneJson, scenePatch } from '../../src/io/scene-json';
import { deleteClips, moveClips, setClipParams, toggleDirection, trimClip } from '../../src/store/edits';
import { mulberry32, pick, uniform } from './helpers/random';

describe('sceneJson', () => {
  it('is JSON.stringify for any JSON-like value, however nested, with undefined left out as it does', () => {
    const value = fc.letrec((tie) => ({
      leaf: fc.oneof(fc.integer(), fc.double(), fc.string(), fc.boolean(), fc.constant(null), fc.constant(undefined), fc.constant(-0)),
      list: fc.array(tie('node'), { maxLength: 4 }),
      object: fc.dictionary(fc.string({ maxLength: 4 }), tie('node'), { maxKeys: 4 }),
      node: fc.oneof({ depthSize: 'small' }, tie('leaf'), tie('list'), tie('object')),
    })).object;
    fc.assert(fc.property(fc.dictionary(fc.string({ maxLength: 5 }), value as fc.Arbitrary<unknown>, { maxKeys: 6 }), (doc) => {
      expect(sceneJson(doc)).toBe(JSON.stringify(doc));
      // A second time, from the cache.
      expect(sceneJson(doc)).toBe(JSON.stringify(doc));
      // And as a patch to a receiver that holds nothing.
      expect(applyScenePatch(scenePatch(doc, { ids: new Set() }), new Map())).toBe(JSON.stringify(doc));
    }), { numRuns: 300, seed: 25 });
  });

  it('follows a run of edits of the demo scenes: each text is the edited document’s, unchanged parts from the cache', () => {
    const random = mulberry32(7);
    for (const name of Object.keys(DEMO_SCENES) as DemoName[]) {
      let doc: SceneDoc = loadDemoScene(name);
      const history = [doc];
      // The storage worker's side: the pieces it holds, and what the page believes it holds.
      const table = new Map<number, string>();
      const held = { ids: new Set<number>() };
      for (let step = 0; step < 60; step++) {
        const clips = doc.tracks.flatMap((track) => track.clips);
        if (clips.length === 0) break;
        const clip = pick(random, clips);
        const edits = [
          () => moveClips(doc, [clip.id], uniform(random, -0.2, 0.2)),
          () => trimClip(doc, clip.id, 'end', clip.start + clip.duration * uniform(random, 0.5, 1.5)),
          () => toggleDirection(doc, [clip.id]),
          () => setClipParams(doc, clip.id, { ...clip.params }),
          () => (random() < 0.1 ? deleteClips(doc, [clip.id]) : doc),
          // Undo: back to an earlier document, whose pieces are cached already.
          () => history[Math.floor(random() * history.length)]!,
        ];
        const before = doc;
        doc = pick(random, edits)();
        history.push(doc);
        expect(sceneJson(doc)).toBe(JSON.stringify(doc));
        const patch = scenePatch(doc, held);
        expect(applyScenePatch(patch, table)).toBe(JSON.stringify(doc));
        expect(new Set(table.keys())).toEqual(held.ids);
        // One clip changed: its text is all the patch carries (an undo may bring back a few).
        if (history.length > 2 && doc !== before && history.indexOf(doc) === history.length - 1) expect(patch.define.ids.length).toBeLessThanOrEqual(1);
      }
    }
  });

  it('a receiver missing a piece assembles nothing, rather than a text without it', () => {
    const doc = loadDemoScene('ball');
    const held = { ids: new Set<number>() };
    const table = new Map<number, string>();
    expect(applyScenePatch(scenePatch(doc, held), table)).toBe(JSON.stringify(doc));
    const next = scenePatch(doc, held);
    expect(next.define.ids.length).toBe(0);
    table.delete([...table.keys()][0]!);
    expect(applyScenePatch(next, table)).toBeNull();
  });

  it('starts the receiver over when it holds far more pieces than the scene uses', () => {
    const held = { ids: new Set<number>() };
    const table = new Map<number, string>();
    let doc = loadDemoScene('ball');
    let resets = 0;
    for (let step = 0; step < 1200; step++) {
      const clip = doc.tracks[0]!.clips[0]!;
      doc = setClipParams(doc, clip.id, { ...clip.params });
      const patch = scenePatch(doc, held);
      if (patch.reset) resets++;
      expect(applyScenePatch(patch, table)).toBe(JSON.stringify(doc));
      expect(table.size).toBeLessThanOrEqual(1100);
    }
    expect(resets).toBeGreaterThan(0);
  });
});
