// Document format migrations as a checked list (io/migrations.ts, after tldraw). The list's
// mechanics are tested on synthetic lists and versions; the shipped migrations on their fixtures.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { evaluate } from '../../src/engine/evaluate';
import { serializeScene } from '../../src/io/files';
import { parseScene } from '../../src/io/restore';
import { MIGRATIONS, checkMigrations, migrate, type Migration, type RawDoc } from '../../src/io/migrations';
import { SCENE_VERSION } from '../../src/engine/schema';

/** v1 → v2 renames `title` to `name`; v2 → v3 wraps `fps` into `settings`. Each logs its call. */
function syntheticList(log: string[]): Migration[] {
  return [
    {
      from: 1,
      describe: 'rename title to name',
      up: ({ title, ...rest }) => {
        log.push(`1→2 saw version ${rest.version}`);
        return { ...rest, name: title };
      },
    },
    {
      from: 2,
      describe: 'move fps into settings',
      up: ({ fps, ...rest }) => {
        log.push(`2→3 saw version ${rest.version}, name ${String(rest.name)}`);
        return { ...rest, settings: { fps } };
      },
    },
  ];
}

describe('checkMigrations', () => {
  it('accepts the shipped list for the current version', () => {
    expect(() => checkMigrations(MIGRATIONS, SCENE_VERSION)).not.toThrow();
  });

  it('accepts a well-formed list', () => {
    expect(() => checkMigrations(syntheticList([]), 3)).not.toThrow();
    expect(() => checkMigrations([], 1)).not.toThrow();
  });

  it('throws when the list has the wrong length', () => {
    expect(() => checkMigrations(syntheticList([]), 4)).toThrow('migrations: expected 3 migrations to reach version 4, found 2');
    expect(() => checkMigrations(syntheticList([]).slice(0, 1), 3)).toThrow('migrations: expected 2 migrations to reach version 3, found 1');
  });

  it('throws at a gap or a migration out of order', () => {
    const [first, second] = syntheticList([]);
    expect(() => checkMigrations([first!, { ...second!, from: 3 }], 3)).toThrow('migrations[1]: expected to upgrade from version 2, upgrades from 3');
    expect(() => checkMigrations([second!, first!], 3)).toThrow('migrations[0]: expected to upgrade from version 1, upgrades from 2');
  });
});

describe('migrate', () => {
  it('runs every migration from version 1 to 3 in order, stamping each version', () => {
    const log: string[] = [];
    const result = migrate({ version: 1, title: 'Ball', fps: 24 }, syntheticList(log), 3);
    expect(result).toEqual({ ok: true, doc: { version: 3, name: 'Ball', settings: { fps: 24 } } });
    expect(log).toEqual(['1→2 saw version 1', '2→3 saw version 2, name Ball']);
  });

  it('starts from the document’s own version', () => {
    const log: string[] = [];
    const result = migrate({ version: 2, name: 'Ball', fps: 60 }, syntheticList(log), 3);
    expect(result).toEqual({ ok: true, doc: { version: 3, name: 'Ball', settings: { fps: 60 } } });
    expect(log).toEqual(['2→3 saw version 2, name Ball']);
  });

  it('passes a current document through unchanged', () => {
    const doc: RawDoc = { version: 3, name: 'Ball', settings: { fps: 30 } };
    expect(migrate(doc, syntheticList([]), 3)).toEqual({ ok: true, doc });
  });

  it('turns a throwing migration into an error message, not an exception', () => {
    const list = syntheticList([]);
    list[1] = { ...list[1]!, up: () => { throw new Error('settings is read-only'); } };
    let result: ReturnType<typeof migrate> | undefined;
    expect(() => { result = migrate({ version: 1, title: 'x' }, list, 3); }).not.toThrow();
    expect(result).toEqual({ ok: false, error: 'version: upgrading from version 2 (move fps into settings) failed: Error: settings is read-only' });
  });

  it('refuses a document from a newer version with a readable message', () => {
    expect(migrate({ version: 5 }, syntheticList([]), 3)).toEqual({
      ok: false,
      error: 'version: this document is version 5, made by a newer Sway; this one reads up to version 3',
    });
  });

  it.each([[0], [-1], [2.5], ['2'], [null], [undefined]])('refuses version %j', (version) => {
    const result = migrate({ version }, syntheticList([]), 3);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error).toMatch(/^version: expected a whole number from 1 to 3, got /);
  });

  it('reports a missing migration instead of skipping it', () => {
    expect(migrate({ version: 1 }, [], 2)).toEqual({ ok: false, error: 'version: no migration from version 1' });
  });
});

describe('version 1 → 2: typed handles on graph edges (the shipped migration)', () => {
  const text = readFileSync(new URL('./fixtures/version-1-saved.sway.json', import.meta.url), 'utf8');

  it('gives every edge of the saved version-1 file the handles of its nodes, and makes the Custom-Effect track a Custom track', () => {
    const result = migrate(JSON.parse(text));
    if (!result.ok) throw new Error(result.error);
    const graph = (result.doc.graphs as { edges: Record<string, unknown>[] }[])[0]!;
    expect(graph.edges.map((e) => [e.source, e.sourceHandle, e.target, e.targetHandle])).toEqual([
      ['fish-spin-graph-animation', 'progress', 'fish-spin-graph-action', 'progress'],
      ['fish-spin-graph-action', 'action', 'fish-spin-graph-effect', 'action'],
    ]);
    const custom = (result.doc.tracks as Record<string, unknown>[]).filter((t) => t.stylization === 'custom');
    expect(custom.map((t) => t.id)).toEqual(['fish-spin']);
  });

  it('round-trips: the migrated file saves and reopens as the same document, evaluating the same at every frame', () => {
    const first = parseScene(text);
    if (!first.ok) throw new Error(first.errors.join('\n'));
    const second = parseScene(serializeScene(first.doc));
    if (!second.ok) throw new Error(second.errors.join('\n'));
    expect(second.warnings).toEqual([]);
    expect(second.doc).toEqual(first.doc);
    for (let frame = 0; frame <= 120; frame += 7) {
      const a = evaluate(first.doc, frame / 30).map((p) => [...p.position.toArray(), ...p.quaternion.toArray(), ...p.lattice]);
      const b = evaluate(second.doc, frame / 30).map((p) => [...p.position.toArray(), ...p.quaternion.toArray(), ...p.lattice]);
      expect(b).toEqual(a);
    }
  });

  it('leaves edges that already name handles, and malformed graphs, for restore to judge', () => {
    const doc: RawDoc = { version: 1, graphs: [{ id: 'g', nodes: 'oops', edges: [] }, { id: 'h', nodes: [], edges: [{ id: 'e', source: 'a', target: 'b', sourceHandle: 'action', targetHandle: 'action' }] }] };
    const result = migrate(doc);
    expect(result.ok && result.doc.graphs).toEqual(doc.graphs);
  });
});
