// The scene records in IndexedDB, one per scene id, written only through the rules of
// scene-records.ts: a write checks the stored revision in the same transaction that writes, a
// record that cannot be read is moved aside (never overwritten), and nothing is pruned.
import type { SceneDoc } from '../engine/schema';
import { idbGet, idbGetAll, inTransaction, SCENE_LIST, SCENES, SET_ASIDE } from './idb';
import { checkEntry, checkRecord, recentOrder, repairEntry, type SceneEntry, type StoredScene } from './scene-records';
import type { SceneSummary, WriteOutcome } from './scene-write';
import { writeSceneOffThread } from './write-off-thread';

export type { WriteOutcome } from './scene-write';

/**
 * Writes `doc` as record `id` if the stored revision is not newer than `baseRevision` (the one this
 * tab read or wrote last). A worker puts the text together from the pieces it was sent and hands it
 * to IndexedDB (storage.worker.ts; in place, with the whole text, where there are no workers).
 */
export function writeScene(id: string, doc: SceneDoc, baseRevision: number): Promise<WriteOutcome> {
  const began = performance.now();
  const summary: SceneSummary = { name: doc.name, objects: doc.objects.length, clips: doc.tracks.reduce((n, track) => n + track.clips.length, 0) };
  const written = writeSceneOffThread(id, doc, summary, baseRevision);
  // What the write costs the page, as User Timing (npm run bench:browser reads it).
  performance.measure('sway autosave', { start: began, end: performance.now() });
  return written;
}

export type ReadOutcome = { status: 'ok'; scene: StoredScene } | { status: 'missing' } | { status: 'damaged'; reason: string };

export async function readScene(id: string): Promise<ReadOutcome> {
  const raw = await idbGet<unknown>(SCENES, id);
  if (raw === undefined) return { status: 'missing' };
  const checked = checkRecord(raw);
  return checked.ok ? { status: 'ok', scene: checked.value } : { status: 'damaged', reason: checked.reason };
}

/** Moves record `id` and its entry to the set-aside store, with why; returns whether there was one. */
export function setAside(id: string, reason: string): Promise<boolean> {
  return inTransaction<boolean>([SCENES, SCENE_LIST, SET_ASIDE], (transaction, settle) => {
    const scenes = transaction.objectStore(SCENES);
    const list = transaction.objectStore(SCENE_LIST);
    const record = scenes.get(id);
    const entry = list.get(id);
    entry.onsuccess = () => {
      if (record.result === undefined && entry.result === undefined) return settle(false);
      transaction.objectStore(SET_ASIDE).add({ id, reason, keptAt: Date.now(), record: record.result, entry: entry.result });
      scenes.delete(id);
      list.delete(id);
      settle(true);
    };
  });
}

export interface SetAsideRecord {
  id: string;
  reason: string;
  keptAt: number;
  record: unknown;
  entry: unknown;
}

export const setAsideRecords = () => idbGetAll<SetAsideRecord>(SET_ASIDE);

export interface SceneList {
  /** Last saved first. */
  entries: SceneEntry[];
  /** What was wrong with the list, in words. */
  problems: string[];
}

/**
 * The Recent-scenes entries, each validated: an entry of the wrong shape is rebuilt from its scene
 * record where that can be opened, else the two are set aside. Nothing is dropped unsaid.
 */
export async function listScenes(): Promise<SceneList> {
  const { keys, values } = await inTransaction<{ keys: IDBValidKey[]; values: unknown[] }>([SCENE_LIST], (transaction, settle) => {
    const list = transaction.objectStore(SCENE_LIST);
    const keys = list.getAllKeys();
    const values = list.getAll();
    values.onsuccess = () => settle({ keys: keys.result, values: values.result });
  });
  const entries: SceneEntry[] = [];
  const problems: string[] = [];
  for (const [index, raw] of values.entries()) {
    const key = keys[index]!;
    const checked = checkEntry(raw);
    if (checked.ok && checked.value.id === key) {
      entries.push(checked.value);
      continue;
    }
    const reason = checked.ok ? 'its id does not match its key' : checked.reason;
    const id = typeof key === 'string' ? key : String(key);
    const repaired = repairEntry(raw, await idbGet<unknown>(SCENES, key), id);
    if (repaired.ok) {
      await inTransaction<void>([SCENE_LIST], (transaction) => {
        transaction.objectStore(SCENE_LIST).delete(key);
        transaction.objectStore(SCENE_LIST).put(repaired.value);
      });
      entries.push(repaired.value);
      problems.push(`The Recent-scenes entry of “${repaired.value.name}” was damaged (${reason}); it was rebuilt from the scene itself.`);
    } else {
      await setAside(id, `entry: ${reason}; record: ${repaired.reason}`);
      problems.push(`A Recent-scenes entry could not be read (${reason}), and neither could its scene (${repaired.reason}); both are kept aside.`);
    }
  }
  return { entries: recentOrder(entries), problems };
}

/** What deleting a scene took out, enough to put it back. */
export interface DeletedScene {
  id: string;
  record: unknown;
  entry: unknown;
}

export function deleteScene(id: string): Promise<DeletedScene> {
  return inTransaction<DeletedScene>([SCENES, SCENE_LIST], (transaction, settle) => {
    const scenes = transaction.objectStore(SCENES);
    const list = transaction.objectStore(SCENE_LIST);
    const record = scenes.get(id);
    const entry = list.get(id);
    entry.onsuccess = () => {
      settle({ id, record: record.result, entry: entry.result });
      scenes.delete(id);
      list.delete(id);
    };
  });
}

/** Puts a deleted scene back as it was (unless a record of that id was written since). */
export function restoreDeletedScene(deleted: DeletedScene): Promise<boolean> {
  return inTransaction<boolean>([SCENES, SCENE_LIST], (transaction, settle) => {
    const scenes = transaction.objectStore(SCENES);
    const current = scenes.get(deleted.id);
    current.onsuccess = () => {
      if (current.result !== undefined) return settle(false);
      if (deleted.record !== undefined) scenes.put(deleted.record);
      if (deleted.entry !== undefined) transaction.objectStore(SCENE_LIST).put(deleted.entry);
      settle(true);
    };
  });
}
