// parseScene in a Web Worker (parse.worker.ts), for files the user opens: the page keeps answering
// while a large document is validated. Where there are no workers (Node, the unit tests), it parses
// in place. A newer request does not cancel an older one; each gets its own answer.
//
// A document that arrives is compiled for the engine in the task that receives it, and handed on in
// the next: whoever applies it (React's render of the new scene) then runs in a task of its own. At
// the clip limit each is under 100 ms; the two together held the page twice as long.
import { compiledSceneOf } from '../engine/evaluate';
import { parseScene, type ParseResult } from './restore';

let worker: Worker | null = null;
let nextId = 0;
const pending = new Map<number, (result: ParseResult) => void>();

function parseWorker(): Worker {
  if (worker) return worker;
  const created = new Worker(new URL('./parse.worker.ts', import.meta.url), { type: 'module' });
  created.onmessage = (event: MessageEvent<{ id: number; result: ParseResult }>) => {
    const { id, result } = event.data;
    const answer = pending.get(id);
    pending.delete(id);
    if (!answer) return;
    try {
      if (result.ok) compiledSceneOf(result.doc);
    } catch {
      // Left to where the scene is first drawn, which compiles it again and reports what failed.
    }
    setTimeout(() => answer(result), 0);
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
