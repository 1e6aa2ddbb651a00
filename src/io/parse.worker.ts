// Reads scene text off the main thread: validating a document at the clip limit takes longer than
// a page may stop answering input (paper-sized scenes take a few milliseconds, but 16,000 clips
// take hundreds). The result is plain data, so it crosses back by structured clone.
import { parseScene } from './restore';

// The DOM typings describe a window's postMessage; in a worker it takes just the message.
const scope = self as unknown as { onmessage: (event: MessageEvent<{ id: number; text: string }>) => void; postMessage(message: unknown): void };

scope.onmessage = (event) => {
  const { id, text } = event.data;
  scope.postMessage({ id, result: parseScene(text) });
};
