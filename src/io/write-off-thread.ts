// The page's side of storage.worker.ts: one worker, started on the first write, answering each
// write in turn. The page sends a patch of the scene's text (scene-json.ts) and counts the pieces
// the worker holds. Where there are no workers (Node, the unit tests), when the worker fails, and
// while the page is hidden, the write runs in place with the whole text; a write is never dropped.
import { sceneJson, scenePatch, type HeldPieces } from './scene-json';
import { writeRecord, type SceneSummary, type WriteOutcome } from './scene-write';
import type { WriteAnswer, WriteRequest } from './storage.worker';

let worker: Worker | null = null;
let unavailable = typeof Worker === 'undefined';
let nextId = 0;
/** The pieces the worker holds: every one it was sent since it started or last reset. */
const held: HeldPieces = { ids: new Set() };
const pending = new Map<number, (answer: WriteAnswer | null) => void>();

function storageWorker(): Worker {
  if (worker) return worker;
  const created = new Worker(new URL('./storage.worker.ts', import.meta.url), { type: 'module' });
  held.ids.clear();
  created.onmessage = (event: MessageEvent<WriteAnswer>) => {
    pending.get(event.data.id)?.(event.data);
    pending.delete(event.data.id);
  };
  created.onerror = (event) => {
    // A worker that failed to start or crashed: every write it held runs in place, and so do later ones.
    event.preventDefault();
    created.terminate();
    worker = null;
    unavailable = true;
    for (const [, answer] of pending) answer(null);
    pending.clear();
  };
  return (worker = created);
}

function refusal(error: { name: string; message: string }): DOMException {
  return new DOMException(error.message, error.name);
}

function inWorker(sceneId: string, doc: object, summary: SceneSummary, baseRevision: number): Promise<WriteAnswer | null> {
  const target = storageWorker();
  const request: WriteRequest = { id: nextId++, sceneId, patch: scenePatch(doc, held), summary, baseRevision };
  return new Promise((resolve) => {
    pending.set(request.id, resolve);
    target.postMessage(request);
  });
}

/**
 * A hidden page may be on its way out (autosave writes what is waiting when the page is hidden or
 * closed), and a worker can be stopped with the page before its write commits: then the page
 * writes in place.
 */
const pageHidden = () => typeof document !== 'undefined' && document.visibilityState === 'hidden';

/** Writes record `sceneId` (see writeRecord), building its text in the worker from a patch. */
export async function writeSceneOffThread(sceneId: string, doc: object, summary: SceneSummary, baseRevision: number): Promise<WriteOutcome> {
  for (let attempt = 0; attempt < 2 && !unavailable && !pageHidden(); attempt++) {
    const answer = await inWorker(sceneId, doc, summary, baseRevision);
    if (!answer) break; // the worker stopped: in place below
    if (answer.mismatch) {
      held.ids.clear(); // it holds nothing we can count on: the next patch sends every piece
      continue;
    }
    if (answer.error) throw refusal(answer.error);
    return answer.outcome!;
  }
  return writeRecord(sceneId, sceneJson(doc), summary, baseRevision);
}
