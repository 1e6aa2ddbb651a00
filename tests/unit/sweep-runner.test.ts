// The sweep worker's loop (issue 9): a newer document cancels the running sweep.
import { describe, expect, it } from 'vitest';
import { contactMarkers } from '../../src/engine/collision/sweep';
import { loadDemoScene } from '../../src/io/demo';
import { parseScene } from '../../src/io/restore';
import type { SweepReply } from '../../src/ui/collision/sweep-protocol';
import { sweepRunner } from '../../src/ui/collision/sweep-runner';
import { collisionStressInput } from '../fixtures/stress-scene';

function collect() {
  const replies: SweepReply[] = [];
  let settle: () => void = () => {};
  const done = new Promise<void>((resolve) => (settle = resolve));
  const request = sweepRunner((reply) => {
    replies.push(reply);
    settle();
  });
  return { replies, done, request };
}

describe('the sweep runner', () => {
  it('replies with the markers the sweep finds', async () => {
    const demo = loadDemoScene();
    const { replies, done, request } = collect();
    request({ id: 0, doc: demo });
    await done;
    expect(replies).toEqual([{ id: 0, markers: contactMarkers(demo) }]);
  });

  it('drops a running sweep when a newer document arrives, and answers only the newer one', async () => {
    const stress = parseScene({ ...collisionStressInput(), settings: { fps: 60, duration: 5 } });
    if (!stress.ok) throw new Error(stress.errors.join('\n'));
    const demo = loadDemoScene();
    const { replies, done, request } = collect();
    request({ id: 1, doc: stress.doc }); // most of a second of work
    await new Promise((resolve) => setTimeout(resolve, 30)); // well under way
    const started = performance.now();
    request({ id: 2, doc: demo });
    await done;
    expect(replies.map((r) => r.id)).toEqual([2]);
    // The stress sweep did not run to its end first, and does not answer later either.
    expect(performance.now() - started).toBeLessThan(1000);
    await new Promise((resolve) => setTimeout(resolve, 2500));
    expect(replies.map((r) => r.id)).toEqual([2]);
  });
});
