// parseScene in a Web Worker (parse.worker.ts), for files the user opens: the page keeps answering
// while a large document is validated. Where there are no workers (Node, the unit tests), it parses
// in place. A newer request does not cancel an older one; each gets its own answer.
import { parseScene, type ParseResult } from './restore';

let worker: Worker | null = null;
let nextId = 0;
const pending = new Map<number, (result: ParseResult) => void>();

function parseWorker(): Worker {
  if (worker) return worker;
  const created = new Worker(new URL('./parse.worker.ts', import.meta.url), { type: 'module' });
  created.onmessage = (event: MessageEvent<{ id: number; result: ParseResult }>) => {
    pending.get(event.data.id)?.(event.data.result);
    pending.delete(event.data.id);
  };
  created.onerror = (event) => {
    // A worker that failed to start (or crashed): answer everyone waiting, and parse in place from now on.
    event.preventDefault();
    for (const [, answer] of pending) answer({ ok: false, errors: ['(document): could not be read: the reader stopped unexpectedly'] });
    pending.clear();
    created.terminate();
    worker = null;
    unavailable = true;
  };
  return (worker = created);
}
let unavailable = typeof Worker === 'undefined';

export function parseSceneOffThread(text: string): Promise<ParseResult> {
  if (unavailable) return Promise.resolve(parseScene(text));
  const id = nextId++;
  return new Promise((resolve) => {
    pending.set(id, resolve);
    parseWorker().postMessage({ id, text });
  });
}
