import { expect, test } from '@playwright/test';
import { openApp } from './canvas';
import { settledBox } from './settle';
import { commitCount, frameAfterPointer, installFigureProbes, renderPlacesSince, rendersSince } from './figure-probes';

// The figures of the node graph issue: over 30 steps of dragging a point of an Animation node's
// curve (the fish's first Bend clip in the demo), the time from the pointer event to the frame
// drawn, and how many React components rendered per step (aim: the Animation node, its clip and
// the viewport).
test('dragging a curve point in the node graph: time to the frame drawn and components rendered per step, and one undo step', async ({ page }) => {
  test.setTimeout(120_000);
  await installFigureProbes(page);
  await openApp(page);
  await page.getByRole('button', { name: 'Node graph' }).click();
  const clip = page.getByRole('button', { name: 'Bend »' });
  await clip.click();
  const editor = page.getByRole('region', { name: 'Node graph' }).locator('.react-flow__node').filter({ has: page.locator('[data-node-kind="animation"]') }).filter({ has: page.locator('.highlighted') }).getByRole('img', { name: 'Animation curve editor' });
  // The panel frames the selected clip's cluster once it has measured it: wait until it stays put,
  // and until the contact sweep has landed, so the page is quiet for the drag.
  await expect(page.locator('.contact-marker.stale')).toHaveCount(0);
  const box = await settledBox(page, editor);
  const line = await clip.getByTestId('clip-curve-line').getAttribute('d');

  // A press on the plot adds a point at its middle and drags it.
  await page.mouse.move(box.x + box.width / 2, box.y + box.height * 0.6);
  await page.mouse.down();
  await expect(editor.locator('[data-point]')).toHaveCount(3); // the preset's two ends and the new point
  const latencies: number[] = [];
  const draws: number[] = [];
  const rendersPerStep: number[] = [];
  const dragStart = await commitCount(page);
  for (let step = 0; step < 30; step++) {
    const before = await commitCount(page);
    await page.mouse.move(box.x + box.width / 2 + (step % 2) * 2, box.y + box.height * (0.55 - step * 0.012));
    const [latency, draw] = await frameAfterPointer(page);
    latencies.push(latency);
    draws.push(draw);
    rendersPerStep.push(await rendersSince(page, before));
  }
  const places = await renderPlacesSince(page, dragStart);
  await page.mouse.up();
  console.log(`curve-drag renders: ${places.join('; ')}`);
  // Only what shows this curve: its Animation node, the track's clips (both Bend clips run on the
  // track's one cluster, so both curve lines change) and the inspector's plot of it. The viewport
  // draws without React; the timeline, the library and the graph around the node do not render.
  const node = await editor.evaluate((element) => element.closest('.react-flow__node')!.getAttribute('data-id'));
  expect(places).toEqual(['Inspector', 'clip Bend «', 'clip Bend »', `graph node ${node}`]);
  const median = (list: number[]) => [...list].sort((a, b) => a - b)[15]!;
  const summary =
    `curve-drag figures: pointer→frame median ${median(latencies).toFixed(1)} ms (min ${Math.min(...latencies).toFixed(1)}, max ${Math.max(...latencies).toFixed(1)}) over 30 steps, ` +
    `of which evaluating and drawing the frame took a median ${median(draws).toFixed(1)} ms; ` +
    `React components rendered per step: median ${median(rendersPerStep)}, max ${Math.max(...rendersPerStep)}`;
  console.log(summary);
  test.info().annotations.push({ type: 'figures', description: summary });
  // What draws the curve re-renders (the Animation node and its editor, the clips' curve lines, the
  // inspector's plot), not the timeline, the library or the graph panel around the node.
  expect(median(rendersPerStep)).toBeLessThan(20);
  await expect.poll(() => clip.getByTestId('clip-curve-line').getAttribute('d')).not.toBe(line);
  // One undo step for the whole drag, the added point included.
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(() => clip.getByTestId('clip-curve-line').getAttribute('d')).toBe(line);
});
