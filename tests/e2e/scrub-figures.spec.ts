import { expect, test } from '@playwright/test';
import { laneGeometry, openApp } from './canvas';
import { commitCount, frameAfterPointer, installFigureProbes, renderPlacesSince, rendersSince } from './figure-probes';

// The figures of the timeline issue: over 60 scrub steps on the demo, the time from the pointer
// event to the frame being drawn, and how many React components rendered per step. Frames are
// reported by the app's opt-in probe and renders counted through the React DevTools hook
// (figure-probes.ts).
test('scrubbing draws the next frame promptly and renders no React component', async ({ page }) => {
  await installFigureProbes(page);
  await openApp(page);
  // The contact sweep runs in a worker after the app opens; its markers (four on each of the ball's
  // and the floor's rows) render when it lands. Scrub once the page is quiet, so the count below is
  // of renders the scrub causes.
  await expect(page.locator('.contact-marker:not(.stale)')).toHaveCount(8);
  const { left, zoom } = await laneGeometry(page);
  const ruler = (await page.getByRole('slider', { name: 'Time' }).boundingBox())!;
  const y = ruler.y + ruler.height / 2;

  await page.mouse.move(left + 0.05 * zoom, y);
  await page.mouse.down();
  const latencies: number[] = [];
  const draws: number[] = [];
  const rendersPerStep: number[] = [];
  const renderedPlaces = new Set<string>();
  for (let step = 0; step < 60; step++) {
    const commitsBefore = await commitCount(page);
    await page.mouse.move(left + (0.1 + (step * 3.5) / 60) * zoom, y);
    const [latency, draw] = await frameAfterPointer(page);
    latencies.push(latency);
    draws.push(draw);
    const renders = await rendersSince(page, commitsBefore);
    rendersPerStep.push(renders);
    if (renders > 0) for (const place of await renderPlacesSince(page, commitsBefore)) renderedPlaces.add(`step ${step}: ${place}`);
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
  expect(rendered[59], `components rendered while scrubbing: ${[...renderedPlaces].join('; ')}`).toBe(0);

  // The counter does see renders: selecting a clip re-renders the clip, its lane and the inspector.
  const commitsBefore = await commitCount(page);
  await page.getByRole('button', { name: 'Bend «' }).click();
  await expect(page.getByRole('button', { name: 'Bend «' })).toHaveAttribute('aria-pressed', 'true');
  expect(await rendersSince(page, commitsBefore)).toBeGreaterThan(2);
});
