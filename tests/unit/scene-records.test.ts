// The rules of keeping work, as pure functions (shared/DESIGN.md, "Keeping work").
import { describe, expect, it } from 'vitest';
import { loadDemoScene } from '../../src/io/demo';
import {
  autosavePlan,
  bootCandidates,
  checkEntry,
  checkRecord,
  copyName,
  decideWrite,
  recentOrder,
  repairEntry,
  type KnownRecord,
  type SceneEntry,
} from '../../src/io/scene-records';
import { emptyScene } from '../../src/store/scene-edits';

const entry = (id: string, seq: number, savedAt: number, extra: Partial<SceneEntry> = {}): SceneEntry => ({ id, name: id, savedAt, revision: 1, seq, ...extra });

describe('decideWrite: a write never lands over newer or damaged work', () => {
  it('writes a record that is not stored yet, or is stored at the revision the tab read', () => {
    expect(decideWrite(undefined, 0)).toEqual({ write: true, revision: 1 });
    expect(decideWrite(entry('a', 1, 1, { revision: 3 }), 3)).toEqual({ write: true, revision: 4 });
  });

  it('refuses when another tab saved a newer revision since this tab read it', () => {
    expect(decideWrite(entry('a', 1, 1, { revision: 4 }), 3)).toEqual({ write: false, why: 'newer', storedRevision: 4 });
  });

  it('refuses to write over a record it cannot read', () => {
    expect(decideWrite({ id: 'a', name: 42, savedAt: 1 }, 0)).toEqual({ write: false, why: 'damaged' });
    expect(decideWrite('a string', 0)).toEqual({ write: false, why: 'damaged' });
  });

  it('a record saved before revisions existed is revision 0', () => {
    expect(decideWrite({ id: 'a', name: 'Old', savedAt: 1, text: '{}' }, 0)).toEqual({ write: true, revision: 1 });
  });
});

describe('stored entries and records are validated like a scene file', () => {
  it('says in words what is wrong with an entry', () => {
    const bad = checkEntry({ id: 's-1', name: { first: 'x' }, savedAt: 5 });
    expect(bad).toEqual({ ok: false, reason: expect.stringMatching(/^its name is an object/) });
    expect(checkEntry(null)).toEqual({ ok: false, reason: 'the entry is null, not a scene entry' });
    expect(checkEntry({ id: 's-1', name: 'A', savedAt: Number.NaN })).toMatchObject({ ok: false, reason: expect.stringMatching(/^its save time/) });
  });

  it('keeps only the known fields of a sound entry, with defaults for old ones', () => {
    expect(checkEntry({ id: 's-1', name: 'A', savedAt: 5, extra: 'x' })).toEqual({ ok: true, value: { id: 's-1', name: 'A', savedAt: 5, revision: 0, seq: 0 } });
  });

  it('opens a record by its text alone, refusing text that is missing, not text, or too large', () => {
    expect(checkRecord({ id: 's', name: 3, text: '{}' })).toEqual({ ok: true, value: { text: '{}', revision: 0, name: null } });
    expect(checkRecord({ id: 's', text: 17 })).toMatchObject({ ok: false, reason: 'its document is number 17, not JSON text' });
    expect(checkRecord({ id: 's', text: 'x'.repeat(30 * 1024 * 1024) })).toMatchObject({ ok: false, reason: 'its document is 30.0 MB, more than the 8 MB a scene may be' });
  });

  it('rebuilds a damaged entry from its record, field by field', () => {
    const repaired = repairEntry({ id: 's-1', name: 42, savedAt: 10, seq: 4 }, { id: 's-1', name: 'Keep B', savedAt: 'soon', revision: 2, text: '{}' }, 's-1');
    expect(repaired).toEqual({ ok: true, value: { id: 's-1', name: 'Keep B', savedAt: 10, revision: 2, seq: 4 } });
    expect(repairEntry({ name: 42 }, undefined, 's-1')).toMatchObject({ ok: false });
  });
});

describe('which scene comes first', () => {
  it('orders Recent scenes by the order of writes, not by a clock that may be wrong', () => {
    const skewed = entry('future', 2, Date.now() + 365 * 86_400_000);
    const latest = entry('latest', 3, Date.now());
    const old = entry('from-version-2', 0, Date.now() - 1000);
    expect(recentOrder([skewed, old, latest]).map((e) => e.id)).toEqual(['latest', 'future', 'from-version-2']);
  });

  it('a tab reopens the scene it last had open, not the newest of any tab', () => {
    const list = [entry('a', 1, 1), entry('b', 5, 5), entry('c', 3, 3)];
    expect(bootCandidates('a', list)).toEqual(['a', 'b', 'c']);
    expect(bootCandidates(null, list)).toEqual(['b', 'c', 'a']);
    expect(bootCandidates('gone', list)).toEqual(['gone', 'b', 'c', 'a']);
  });
});

describe('autosavePlan: which record is written when', () => {
  const keepA = { ...emptyScene('Keep A') };
  const keepB = { ...emptyScene('Keep B') };

  it('opening a recent scene saves the scene left under its own id, and never writes the opened one', () => {
    const known = new Map<string, KnownRecord>([['A', { doc: keepA, revision: 3 }]]);
    // Keep B was edited a moment ago: its latest state is not stored yet.
    const plan = autosavePlan({ sceneId: 'B', doc: keepB }, { sceneId: 'A', doc: keepA }, known);
    expect(plan).toEqual({ saveLeft: { sceneId: 'B', doc: keepB }, attach: 'A', schedule: false });
  });

  it('a scene left with nothing unsaved is not written again', () => {
    const known = new Map<string, KnownRecord>([['A', { doc: keepA, revision: 3 }], ['B', { doc: keepB, revision: 1 }]]);
    expect(autosavePlan({ sceneId: 'B', doc: keepB }, { sceneId: 'A', doc: keepA }, known)).toEqual({ saveLeft: null, attach: 'A', schedule: false });
  });

  it('a scene opened from a file, a demo, a link or New scene is a new record, saved once', () => {
    const demo = loadDemoScene();
    const known = new Map<string, KnownRecord>([['B', { doc: keepB, revision: 1 }]]);
    expect(autosavePlan({ sceneId: 'B', doc: keepB }, { sceneId: 'new', doc: demo }, known)).toEqual({ saveLeft: null, attach: 'new', schedule: true });
  });

  it('an edit schedules a save; undoing back to what is stored does not', () => {
    const known = new Map<string, KnownRecord>([['A', { doc: keepA, revision: 3 }]]);
    const edited = { ...keepA, name: 'Keep A2' };
    expect(autosavePlan({ sceneId: 'A', doc: keepA }, { sceneId: 'A', doc: edited }, known).schedule).toBe(true);
    expect(autosavePlan({ sceneId: 'A', doc: edited }, { sceneId: 'A', doc: keepA }, known).schedule).toBe(false);
  });
});

describe('copyName', () => {
  it('names a copy after its scene, never like an existing one', () => {
    expect(copyName('Keep A', [])).toBe('Keep A (copy)');
    expect(copyName('Keep A', ['Keep A (copy)'])).toBe('Keep A (copy 2)');
    expect(copyName('Keep A (copy)', ['Keep A (copy)'])).toBe('Keep A (copy 2)');
    expect(copyName('x'.repeat(120), []).length).toBeLessThanOrEqual(120);
  });
});
