// npm run bench:browser: the app at the clip limit, in the built page (dist/), as a person uses it:
// open a 16,000-clip scene, play, scrub, undo and redo. Prints how long each took to answer and
// the long tasks (main-thread work of 50 ms or more, which delay input) each caused.
import { withBuiltApp } from './built-app.mjs';

await withBuiltApp(4391, measure);

async function measure(page) {
  const tracks = Array.from({ length: 8 }, (_, t) => ({
    id: `t${t}`, target: { kind: 'object', id: 'a' }, stylization: 'bend',
    clips: Array.from({ length: 2000 }, (_, c) => ({ id: `c${t}-${c}`, start: c * 0.5, duration: 0.4, params: { bendFactor: 0.3 } })),
  }));
  const text = JSON.stringify({ format: 'sway-scene', version: 1, name: 'At the limit', settings: { fps: 30, duration: 1000 }, objects: [{ id: 'a', name: 'Duck', model: 'duck' }], tracks });
  await page.waitForFunction(() => document.querySelector('.viewport canvas') !== null);
  await page.waitForTimeout(1500);
  await page.evaluate(() => {
    window.longTasks = [];
    new PerformanceObserver((list) => list.getEntries().forEach((entry) => window.longTasks.push([entry.startTime, entry.duration]))).observe({ type: 'longtask' });
  });
  const now = () => page.evaluate(() => performance.now());
  const report = async (name, started, answered) => {
    await page.waitForTimeout(1500);
    const tasks = (await page.evaluate(() => window.longTasks)).filter(([start]) => start >= started);
    const longest = Math.max(0, ...tasks.map(([, duration]) => duration));
    console.log(`${name}: answered in ${Math.round(answered - started)} ms; ${tasks.length} long tasks, longest ${Math.round(longest)} ms`);
  };
  const sceneName = (name) => page.waitForFunction((n) => document.querySelector('.scene-name')?.value === n, name, { timeout: 120_000, polling: 10 });

  let started = await now();
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open…' }).click();
  await (await chooser).setFiles({ name: 'limit.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await sceneName('At the limit');
  await report('open 16,000 clips (scene name shown)', started, await now());

  const readout = () => page.evaluate(() => document.querySelector('.time-readout')?.textContent);
  const before = await readout();
  started = await now();
  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForFunction((text) => document.querySelector('.time-readout')?.textContent !== text, before, { polling: 10 });
  const answered = await now();
  await page.getByRole('button', { name: 'Pause' }).click();
  await report('play (time readout moves)', started, answered);

  const ruler = await page.getByRole('slider', { name: 'Time' }).boundingBox();
  started = await now();
  await page.mouse.move(ruler.x + 300, ruler.y + ruler.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) await page.mouse.move(ruler.x + 300 + i * 20, ruler.y + ruler.height / 2);
  await page.mouse.up();
  await report('scrub (20 pointer moves)', started, await now());

  started = await now();
  await page.getByRole('button', { name: 'Undo' }).click();
  await page.waitForFunction(() => document.querySelector('.scene-name')?.value !== 'At the limit', null, { polling: 10 });
  await report('undo the open', started, await now());
  started = await now();
  await page.getByRole('button', { name: 'Redo' }).click();
  await sceneName('At the limit');
  await report('redo it', started, await now());
}
