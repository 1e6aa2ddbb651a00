// The contact sweep off the main thread (issue 9): the whole timeline swept after each edit while
// the UI stays responsive. A newer document cancels the running sweep: the sweep yields every few
// milliseconds, and gives up when a newer request has arrived meanwhile.
import { sweepContacts } from '../../engine/collision/sweep';
import type { SceneDoc } from '../../engine/schema';
import type { SweepReply, SweepRequest } from './sweep-protocol';

const SLICE_MS = 8;
let latest = -1;

const scope = self as unknown as { postMessage(message: SweepReply): void; onmessage: ((event: MessageEvent<SweepRequest>) => void) | null };

// A zero-delay yield: nested setTimeouts are clamped to 4 ms.
const channel = new MessageChannel();
const waiting: (() => void)[] = [];
channel.port1.onmessage = () => waiting.shift()?.();
const yieldToMessages = () => new Promise<void>((resolve) => {
  waiting.push(resolve);
  channel.port2.postMessage(null);
});

async function run(id: number, doc: SceneDoc): Promise<void> {
  try {
    const sweep = sweepContacts(doc, 1);
    for (;;) {
      await yieldToMessages();
      if (id !== latest) return;
      const sliceEnd = performance.now() + SLICE_MS;
      let step = sweep.next();
      while (!step.done && performance.now() < sliceEnd) step = sweep.next();
      if (step.done) {
        scope.postMessage({ id, markers: step.value });
        return;
      }
    }
  } catch (error) {
    scope.postMessage({ id, error: error instanceof Error ? error.message : String(error) });
  }
}

scope.onmessage = (event) => {
  latest = event.data.id;
  void run(event.data.id, event.data.doc);
};
