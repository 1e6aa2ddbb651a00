// Writes scene records off the main thread: IndexedDB copies a value as it is put, and so does
// postMessage, and a scene at the clip limit is about 3 MB of text, which held the page for tens of
// milliseconds at each. The page sends a patch (scene-json.ts): the pieces of the text this worker
// does not hold yet, and how to put the text together; the worker runs the same transaction the
// page would (scene-write.ts).
import { applyScenePatch, type ScenePatch } from './scene-json';
import { writeRecord, type SceneSummary, type WriteOutcome } from './scene-write';

export interface WriteRequest {
  id: number;
  sceneId: string;
  patch: ScenePatch;
  summary: SceneSummary;
  baseRevision: number;
}

export type WriteAnswer = { id: number; outcome?: WriteOutcome; error?: { name: string; message: string }; mismatch?: true };

// The DOM typings describe a window's postMessage; in a worker it takes just the message.
const scope = self as unknown as { onmessage: (event: MessageEvent<WriteRequest>) => void; postMessage(message: WriteAnswer): void };
/** Every piece of scene text the page has sent, by id (the page resets it when it grows). */
const pieces = new Map<number, string>();

scope.onmessage = (event) => {
  const { id, sceneId, patch, summary, baseRevision } = event.data;
  const text = applyScenePatch(patch, pieces);
  // Pieces missing or the wrong length: nothing is written, and the page sends the whole text again.
  if (text === null) return scope.postMessage({ id, mismatch: true });
  writeRecord(sceneId, text, summary, baseRevision).then(
    (outcome) => scope.postMessage({ id, outcome }),
    // The browser's refusal, by name (QuotaExceededError …) and message, for the page to say in words.
    (error: unknown) => scope.postMessage({ id, error: { name: (error as DOMException | undefined)?.name ?? 'Error', message: error instanceof Error ? error.message : String(error) } }),
  );
};
