// The sweep worker's loop, apart from the worker so it can be tested in Node. A newer request
// cancels the running sweep: the sweep yields every few milliseconds, and gives up when a newer
// request has arrived meanwhile.
import { sweepContacts } from '../../engine/collision/sweep';
import type { SweepReply, SweepRequest } from './sweep-protocol';

const SLICE_MS = 8;
/** How often a yield goes through a timer, so that no other source of tasks waits long behind the port's. */
const TIMER_EVERY_MS = 50;

/** Returns the function that takes each request; replies go to `post`, only for the latest request. */
export function sweepRunner(post: (reply: SweepReply) => void): (request: SweepRequest) => void {
  let latest = -1;
  // A zero-delay yield that lets queued requests in (a worker's messages and a port's share a task
  // source, so they keep their order); nested setTimeouts are clamped to 4 ms, so only some use one.
  const channel = new MessageChannel();
  const waiting: (() => void)[] = [];
  channel.port1.onmessage = () => waiting.shift()?.();
  let lastTimer = performance.now();
  const yieldToRequests = () => new Promise<void>((resolve) => {
    if (performance.now() - lastTimer < TIMER_EVERY_MS) {
      waiting.push(resolve);
      channel.port2.postMessage(null);
      return;
    }
    lastTimer = performance.now();
    setTimeout(resolve, 0);
  });

  async function run({ id, doc }: SweepRequest): Promise<void> {
    try {
      const sweep = sweepContacts(doc, 1);
      for (;;) {
        await yieldToRequests();
        if (id !== latest) return;
        const sliceEnd = performance.now() + SLICE_MS;
        let step = sweep.next();
        while (!step.done && performance.now() < sliceEnd) step = sweep.next();
        if (step.done) {
          post({ id, markers: step.value });
          return;
        }
      }
    } catch (error) {
      post({ id, error: error instanceof Error ? error.message : String(error) });
    }
  }

  return (request) => {
    latest = request.id;
    void run(request);
  };
}
