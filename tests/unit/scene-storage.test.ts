// The scene records in IndexedDB (fake-indexeddb, in memory): each write checks the stored
// revision in its own transaction, damaged records are set aside, never overwritten, and a
// database left by a newer Sway is left alone.
import 'fake-indexeddb/auto';
import { IDBFactory } from 'fake-indexeddb';
import { beforeEach, describe, expect, it, vi } from 'vitest';
import { emptyScene } from '../../src/store/scene-edits';

type Storage = typeof import('../../src/io/scene-storage');
type Idb = typeof import('../../src/io/idb');

let storage: Storage;
let idb: Idb;

beforeEach(async () => {
  globalThis.indexedDB = new IDBFactory();
  vi.resetModules();
  idb = await import('../../src/io/idb');
  storage = await import('../../src/io/scene-storage');
});

/** Puts raw values in a store of the app's database, as a damaged or foreign store would hold them. */
async function putRaw(store: string, value: unknown, key?: IDBValidKey): Promise<void> {
  const { db } = await idb.openDb();
  const transaction = db.transaction(store, 'readwrite');
  transaction.objectStore(store).put(value, key);
  await idb.committed(transaction);
}

const scene = (name: string) => emptyScene(name);

describe('writes', () => {
  it('counts revisions, and refuses a write based on an older one (a second tab saved since)', async () => {
    expect(await storage.writeScene('s-1', scene('A1'), 0)).toEqual({ ok: true, revision: 1 });
    // Tab B read revision 1; tab A saves twice more.
    expect(await storage.writeScene('s-1', scene('A2'), 1)).toEqual({ ok: true, revision: 2 });
    expect(await storage.writeScene('s-1', scene('B-stale'), 1)).toEqual({ ok: false, why: 'newer' });
    const stored = await storage.readScene('s-1');
    expect(stored.status === 'ok' && JSON.parse(stored.scene.text).name).toBe('A2');
    expect(stored.status === 'ok' && stored.scene.revision).toBe(2);
  });

  it('never writes over a record it cannot read', async () => {
    await putRaw(idb.SCENES, { id: 's-bad', name: 42, savedAt: 'x', text: 7 });
    expect(await storage.writeScene('s-bad', scene('Mine'), 0)).toEqual({ ok: false, why: 'damaged' });
    expect(await storage.readScene('s-bad')).toEqual({ status: 'damaged', reason: 'its document is number 7, not JSON text' });
  });

  it('orders Recent scenes by the order of writes, whatever the clock says', async () => {
    const now = vi.spyOn(Date, 'now').mockReturnValue(Date.UTC(2099, 0, 1));
    await storage.writeScene('s-skewed', scene('Saved with a clock in 2099'), 0);
    now.mockRestore();
    await storage.writeScene('s-later', scene('Saved later'), 0);
    const { entries } = await storage.listScenes();
    expect(entries.map((e) => e.name)).toEqual(['Saved later', 'Saved with a clock in 2099']);
    expect(entries[0]).toMatchObject({ objects: 1, clips: 0, revision: 1 });
  });

  it('keeps every scene: nothing is pruned, however many', async () => {
    for (let i = 0; i < 25; i++) await storage.writeScene(`s-${i}`, scene(`Scene ${i}`), 0);
    expect((await storage.listScenes()).entries).toHaveLength(25);
  });
});

describe('a damaged list', () => {
  it('rebuilds an entry whose name is not text from its scene record', async () => {
    await storage.writeScene('s-1', scene('Keep A'), 0);
    await putRaw(idb.SCENE_LIST, { id: 's-1', name: { $$typeof: 'react.element' }, savedAt: 1 });
    const { entries, problems } = await storage.listScenes();
    expect(entries).toEqual([expect.objectContaining({ id: 's-1', name: 'Keep A' })]);
    expect(problems).toEqual(['The Recent-scenes entry of “Keep A” was damaged (its name is an object (expected text, got an object)); it was rebuilt from the scene itself.']);
    // Repaired in storage: a second read finds nothing wrong.
    expect((await storage.listScenes()).problems).toEqual([]);
  });

  it('sets aside an entry whose scene cannot be read either, and says so', async () => {
    await putRaw(idb.SCENE_LIST, { id: 's-2', name: 5, savedAt: 1 });
    const { entries, problems } = await storage.listScenes();
    expect(entries).toEqual([]);
    expect(problems[0]).toMatch(/^A Recent-scenes entry could not be read \(its name is number 5.*both are kept aside\.$/);
    expect(await storage.setAsideRecords()).toEqual([expect.objectContaining({ id: 's-2', entry: { id: 's-2', name: 5, savedAt: 1 } })]);
  });
});

describe('setting aside and deleting', () => {
  it('moves a record and its entry aside in one step, keeping them whole', async () => {
    await putRaw(idb.SCENES, { id: 's-3', name: 'Corrupt', savedAt: 1, text: '{"format": "sway-scene", ' });
    await putRaw(idb.SCENE_LIST, { id: 's-3', name: 'Corrupt', savedAt: 1 });
    expect(await storage.setAside('s-3', 'not valid JSON')).toBe(true);
    expect(await storage.readScene('s-3')).toEqual({ status: 'missing' });
    const [kept] = await storage.setAsideRecords();
    expect(kept).toMatchObject({ id: 's-3', reason: 'not valid JSON', record: { text: '{"format": "sway-scene", ' } });
  });

  it('a deleted scene can be put back as it was', async () => {
    await storage.writeScene('s-4', scene('Delete me'), 0);
    const deleted = await storage.deleteScene('s-4');
    expect((await storage.listScenes()).entries).toEqual([]);
    expect(await storage.restoreDeletedScene(deleted)).toBe(true);
    expect((await storage.listScenes()).entries.map((e) => e.name)).toEqual(['Delete me']);
  });
});

describe('a database left by a newer Sway', () => {
  it('is left untouched, and work is kept in a database beside it', async () => {
    await new Promise<void>((resolve) => {
      const request = indexedDB.open('sway', 99);
      request.onupgradeneeded = () => request.result.createObjectStore('future-store');
      request.onsuccess = () => {
        request.result.close();
        resolve();
      };
    });
    const opened = await idb.openDb();
    expect(opened.newerVersion).toBe(99);
    expect(await storage.writeScene('s-5', scene('Made in the older Sway'), 0)).toEqual({ ok: true, revision: 1 });
    expect((await storage.listScenes()).entries.map((e) => e.name)).toEqual(['Made in the older Sway']);
    const names = (await indexedDB.databases()).map((d) => `${d.name}@${d.version}`).sort();
    expect(names).toEqual(['sway-alongside-newer@3', 'sway@99']);
  });
});

describe('the upgrade from version 2', () => {
  it('keeps the scenes and their entries, which write on from revision 0', async () => {
    await new Promise<void>((resolve) => {
      const request = indexedDB.open('sway', 2);
      request.onupgradeneeded = () => {
        request.result.createObjectStore('scenes', { keyPath: 'id' }).put({ id: 's-old', name: 'Old', savedAt: 5, text: JSON.stringify(scene('Old')) });
        request.result.createObjectStore('scene-list', { keyPath: 'id' }).put({ id: 's-old', name: 'Old', savedAt: 5 });
        request.result.createObjectStore('models', { keyPath: 'hash' });
      };
      request.onsuccess = () => {
        request.result.close();
        resolve();
      };
    });
    expect((await storage.listScenes()).entries).toEqual([{ id: 's-old', name: 'Old', savedAt: 5, revision: 0, seq: 0 }]);
    expect(await storage.writeScene('s-old', scene('Old, edited'), 0)).toEqual({ ok: true, revision: 1 });
  });
});
