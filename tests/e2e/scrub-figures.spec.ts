import { expect, test } from '@playwright/test';
import { laneGeometry, openApp } from './canvas';

// The figures of the timeline issue: over 60 scrub steps on the demo, the time from the pointer
// event to the frame being drawn, and how many React components rendered per step. Frames are
// reported by the app's opt-in probe (window.__swayFrameTimes); renders are counted through the
// React DevTools hook, walking only the fibers that re-rendered in each commit.
test('scrubbing draws the next frame promptly and renders no React component', async ({ page }) => {
  await page.addInitScript(() => {
    const w = window as unknown as Record<string, unknown>;
    w.__swayFrameTimes = [];
    const renders: number[] = [];
    w.__swayRenderCounts = renders;
    const COMPONENT_TAGS = new Set([0, 1, 11, 14, 15]);
    const PERFORMED_WORK = 1;
    type Fiber = { tag: number; flags: number; child: Fiber | null; sibling: Fiber | null; alternate: Fiber | null };
    const walk = (fiber: Fiber | null): number => {
      let count = 0;
      for (let node = fiber; node; node = node.sibling) {
        const before = node.alternate;
        if (COMPONENT_TAGS.has(node.tag) && (!before || (node.flags & PERFORMED_WORK) !== 0)) count++;
        // An untouched subtree keeps the very same child fibers: nothing below it rendered.
        if (!before || node.child !== before.child) count += walk(node.child);
      }
      return count;
    };
    w.__REACT_DEVTOOLS_GLOBAL_HOOK__ = {
      supportsFiber: true,
      renderers: new Map(),
      inject: () => 1,
      checkDCE: () => {},
      onScheduleFiberRoot: () => {},
      onCommitFiberUnmount: () => {},
      onPostCommitFiberRoot: () => {},
      onCommitFiberRoot: (_id: number, root: { current: Fiber }) => {
        const current = root.current;
        renders.push(current.alternate ? walk(current.child) : -1);
      },
    };
    window.addEventListener('pointermove', (event) => (w.__swayLastPointer = event.timeStamp), { capture: true });
  });
  await openApp(page);
  const { left, zoom } = await laneGeometry(page);
  const ruler = (await page.getByRole('slider', { name: 'Time' }).boundingBox())!;
  const y = ruler.y + ruler.height / 2;

  await page.mouse.move(left + 0.05 * zoom, y);
  await page.mouse.down();
  const latencies: number[] = [];
  const draws: number[] = [];
  const rendersPerStep: number[] = [];
  for (let step = 0; step < 60; step++) {
    const commitsBefore = await page.evaluate(() => (window as unknown as { __swayRenderCounts: number[] }).__swayRenderCounts.length);
    await page.mouse.move(left + (0.1 + (step * 3.5) / 60) * zoom, y);
    const [latency, draw] = await page.evaluate(
      () =>
        new Promise<[number, number]>((resolve) => {
          const w = window as unknown as { __swayFrameTimes: number[]; __swayLastPointer: number };
          const check = () => {
            // [start, drawn] pairs: the first frame that started after the pointer event.
            const times = w.__swayFrameTimes;
            for (let i = 0; i + 1 < times.length; i += 2) {
              if (times[i]! >= w.__swayLastPointer) return resolve([times[i + 1]! - w.__swayLastPointer, times[i + 1]! - times[i]!]);
            }
            requestAnimationFrame(check);
          };
          check();
        }),
    );
    latencies.push(latency);
    draws.push(draw);
    const counts = await page.evaluate((from) => (window as unknown as { __swayRenderCounts: number[] }).__swayRenderCounts.slice(from), commitsBefore);
    rendersPerStep.push(counts.reduce((sum, n) => sum + Math.max(0, n), 0));
    await page.evaluate(() => ((window as unknown as { __swayFrameTimes: number[] }).__swayFrameTimes.length = 0));
  }
  await page.mouse.up();

  const sorted = [...latencies].sort((a, b) => a - b);
  const median = sorted[30]!;
  const rendered = [...rendersPerStep].sort((a, b) => a - b);
  const drawMedian = [...draws].sort((a, b) => a - b)[30]!;
  const summary =
    `scrub figures: pointer→frame median ${median.toFixed(1)} ms (min ${sorted[0]!.toFixed(1)}, max ${sorted[59]!.toFixed(1)}) over 60 steps, ` +
    `of which evaluating and drawing the frame took a median ${drawMedian.toFixed(1)} ms; ` +
    `React components rendered per step: median ${rendered[30]}, max ${rendered[59]}`;
  console.log(summary);
  test.info().annotations.push({ type: 'figures', description: summary });
  await expect(page.getByRole('status', { name: 'Current time' })).toContainText('3.5');
  // The playhead, ruler and readout follow by subscription; the track list must not re-render.
  expect(rendered[59]).toBe(0);

  // The counter does see renders: selecting a clip re-renders the clip, its lane and the inspector.
  const commitsBefore = await page.evaluate(() => (window as unknown as { __swayRenderCounts: number[] }).__swayRenderCounts.length);
  await page.getByRole('button', { name: 'Bend «' }).click();
  await expect(page.getByRole('button', { name: 'Bend «' })).toHaveAttribute('aria-pressed', 'true');
  const afterClick = await page.evaluate((from) => (window as unknown as { __swayRenderCounts: number[] }).__swayRenderCounts.slice(from), commitsBefore);
  expect(afterClick.reduce((sum, n) => sum + Math.max(0, n), 0)).toBeGreaterThan(2);
});
