// A scene record's write: one transaction that checks the stored revision, counts the write and
// puts the record and its entry. Run by the storage worker (storage.worker.ts), or in place.
import { inTransaction, META, SCENE_LIST, SCENES } from './idb';
import { decideWrite, type SceneEntry } from './scene-records';

export type WriteOutcome = { ok: true; revision: number } | { ok: false; why: 'newer' | 'damaged' };

/** What a record's entry says of its scene, counted on the page (the rest is settled in the write's transaction). */
export interface SceneSummary {
  name: string;
  objects: number;
  clips: number;
}

/** The write, in one transaction: never over a newer revision or a record that cannot be read (decideWrite). */
export function writeRecord(id: string, text: string, summary: SceneSummary, baseRevision: number): Promise<WriteOutcome> {
  return inTransaction<WriteOutcome>([SCENES, SCENE_LIST, META], (transaction, settle) => {
    const scenes = transaction.objectStore(SCENES);
    const stored = scenes.get(id);
    stored.onsuccess = () => {
      const decision = decideWrite(stored.result, baseRevision);
      if (!decision.write) return settle({ ok: false, why: decision.why });
      const meta = transaction.objectStore(META);
      const lastSeq = meta.get('seq');
      lastSeq.onsuccess = () => {
        const seq = (Number.isSafeInteger(lastSeq.result) ? (lastSeq.result as number) : 0) + 1;
        const entry: SceneEntry = { id, name: summary.name, savedAt: Date.now(), revision: decision.revision, seq, objects: summary.objects, clips: summary.clips };
        meta.put(seq, 'seq');
        scenes.put({ ...entry, text });
        transaction.objectStore(SCENE_LIST).put(entry);
        settle({ ok: true, revision: decision.revision });
      };
    };
  });
}

