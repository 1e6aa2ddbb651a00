// The contact sweep off the main thread (issue 9): the whole timeline swept after each edit while
// the UI stays responsive; a newer document cancels the running sweep (sweep-runner.ts).
import type { SweepReply, SweepRequest } from './sweep-protocol';
import { sweepRunner } from './sweep-runner';

const scope = self as unknown as { postMessage(message: SweepReply): void; onmessage: ((event: MessageEvent<SweepRequest>) => void) | null };
const request = sweepRunner((reply) => scope.postMessage(reply));
scope.onmessage = (event) => request(event.data);
