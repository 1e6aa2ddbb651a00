// The contact sweep off the main thread (issue 9): the whole timeline swept after each edit while
// the UI stays responsive; a newer document cancels the running sweep (sweep-runner.ts).
import type { SweepMessage, SweepReply } from './sweep-protocol';
import { sweepRunner } from './sweep-runner';

const scope = self as unknown as { postMessage(message: SweepReply): void; onmessage: ((event: MessageEvent<SweepMessage>) => void) | null };
const request = sweepRunner((reply) => scope.postMessage(reply));
scope.onmessage = (event) => request({ id: event.data.id, doc: JSON.parse(event.data.text) });
