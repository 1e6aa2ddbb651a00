// npm run bench:browser: the app at the clip limit, in the built page (dist/), as a person uses it:
// open a 16,000-clip scene, play, scrub, undo and redo. Prints how long each took to answer and
// the long tasks (main-thread work of 50 ms or more, which delay input) each caused. Then, in a
// fresh page with the demo scene, a video export as a person makes it (Export ▾ → Video…, 720p,
// the whole scene), timed from the click on Export to the download, per frame, in each format the
// browser encodes. Last, the player (dist/player/sway-player.js, issue 23): from a <sway-player>
// connected to its first frame drawn. And first, `initial JS`: the scripts the app's page loads
// before it is ready (issue 25). `node scripts/measure-limit.mjs load`, `… limit`, `… export` or
// `… player` (after `npm run build`) runs one part only.
import { mkdtemp, rm, stat, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { withBuiltApp } from './built-app.mjs';

const only = process.argv[2];
if (only !== undefined && !['load', 'limit', 'export', 'player'].includes(only)) throw new Error(`unknown part "${only}": load, limit, export or player`);

await withBuiltApp(4391, async (page, url) => {
  if (only === undefined || only === 'load') await measureInitialScripts(page, url);
  if (only === undefined || only === 'limit') await measure(page);
  if (only === undefined || only === 'export') await measureVideoExport(page, url);
  if (only === undefined || only === 'player') await measurePlayer(page, url);
});

/**
 * `initial JS`: every script of its own a fresh load of the page fetches until its viewport has
 * drawn and the network is idle (workers' scripts, parsed off the main thread, are not counted),
 * each gzipped at level 9 as a server would send it. What loads on first use (the node graph, the
 * exports, model import) is not in it until a person asks for it.
 */
async function measureInitialScripts(page, url) {
  const { gzipSync } = await import('node:zlib');
  const fresh = await page.context().browser().newPage({ viewport: { width: 1280, height: 900 } });
  const bodies = [];
  fresh.on('response', (response) => {
    // The page's own scripts; a worker's (the collision sweep's) is parsed off the main thread.
    if (response.request().resourceType() === 'script' && !/\.worker-[\w-]+\.js$/.test(response.url())) bodies.push(response.body().then((body) => [new URL(response.url()).pathname, body]));
  });
  await fresh.goto(url);
  await fresh.waitForFunction(() => document.querySelector('.viewport canvas') !== null);
  await fresh.waitForLoadState('networkidle');
  const scripts = (await Promise.all(bodies)).map(([path, body]) => ({ path, raw: body.length, gzip: gzipSync(body, { level: 9 }).length }));
  const gzip = scripts.reduce((sum, script) => sum + script.gzip, 0);
  const raw = scripts.reduce((sum, script) => sum + script.raw, 0);
  if (process.env.SWAY_LIST_SCRIPTS) for (const script of scripts) console.log(`  ${script.path}: ${(script.gzip / 1024).toFixed(1)} KB gzip`);
  console.log(`initial JS: ${(gzip / 1024).toFixed(0)} KB gzip (${(raw / 1024).toFixed(0)} KB) in ${scripts.length} scripts (goal ≤ 400 KB gzip)`);
  await fresh.close();
}

/**
 * `player first frame`: the demo in a <sway-player> from the built player script, timed from the
 * element's connection to its `ready` event (the first frame drawn). The first run builds the
 * models and compiles the shaders; the later ones reuse them, as a second player on a page would.
 */
async function measurePlayer(page, url) {
  const { readFile } = await import('node:fs/promises');
  const { gzipSync } = await import('node:zlib');
  const script = await readFile(`${process.env.SWAY_DIST ?? 'dist'}/player/sway-player.js`);
  console.log(`player bundle: ${(script.length / 1024).toFixed(0)} KB, ${(gzipSync(script, { level: 9 }).length / 1024).toFixed(1)} KB gzip (budget 200 KB)`);
  const demo = await readFile('src/io/demo-scene.json', 'utf8');
  // A page of the built site with no player on it (the harness pages define nothing).
  await page.goto(`${url}tests/harness/ffd-check.html`);
  const times = await page.evaluate(async (sceneJson) => {
    await import('/player/sway-player.js');
    const blob = URL.createObjectURL(new Blob([sceneJson], { type: 'application/json' }));
    const runs = [];
    for (let run = 0; run < 6; run++) {
      const element = document.createElement('sway-player');
      element.style.cssText = 'width: 640px; height: 360px; display: block';
      element.setAttribute('src', blob);
      const began = performance.now();
      document.body.append(element);
      if (!(await element.ready)) throw new Error(element.lastError?.message ?? 'the player failed');
      runs.push(performance.now() - began);
      element.remove();
    }
    return runs;
  }, demo);
  const warm = times.slice(1).sort((a, b) => a - b);
  console.log(`player first frame: ${times[0].toFixed(0)} ms the first time (models built, shaders compiled), ${warm[2].toFixed(0)} ms median after (${warm[0].toFixed(0)}–${warm[4].toFixed(0)})`);
}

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
  // From a file on disk, as a person picks one: given as a buffer, Playwright decodes it inside the
  // page, a 200 ms task of its own that is no part of opening.
  const folder = await mkdtemp(join(tmpdir(), 'sway-limit-'));
  const file = join(folder, 'limit.json');
  await writeFile(file, text);
  await (await chooser).setFiles(file);
  await sceneName('At the limit');
  await rm(folder, { recursive: true }); // read by now (the browser reads a chosen file when the page asks)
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

  // Autosave after an edit (issue 25: at most 16 ms on the main thread): a clip moved a frame with
  // the keyboard, then the write autosave makes of it: the page's part, from its User Timing measure
  // (the text from cached pieces, handed to the storage worker).
  const autosaves = () => page.evaluate(() => performance.getEntriesByName('sway autosave').map((entry) => entry.duration));
  await page.waitForTimeout(1500); // the open's own write has landed
  const costs = [];
  const longestAfterMove = [];
  for (let edit = 0; edit < 5; edit++) {
    const before = (await autosaves()).length;
    await page.locator('[data-clip-id]').nth(edit * 2).click();
    const moved = await now();
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction((count) => performance.getEntriesByName('sway autosave').length > count, before, { timeout: 30_000, polling: 50 });
    costs.push((await autosaves()).at(-1));
    await page.waitForTimeout(500);
    const tasks = (await page.evaluate(() => window.longTasks)).filter(([start]) => start >= moved);
    longestAfterMove.push(Math.max(0, ...tasks.map(([, duration]) => duration)));
  }
  costs.sort((a, b) => a - b);
  longestAfterMove.sort((a, b) => a - b);
  console.log(`autosave after a clip move: ${costs[2].toFixed(1)} ms median on the main thread (${costs[0].toFixed(1)}–${costs[4].toFixed(1)}, 5 edits; goal ≤ 16 ms)`);
  console.log(`clip move (ArrowRight): longest task ${Math.round(longestAfterMove[2])} ms median (${Math.round(longestAfterMove[0])}–${Math.round(longestAfterMove[4])}; 0: none of 50 ms or more), the edit, its render and frame, autosave and the contact sweep's request`);
}

/** Export ▾ → Video… of the demo scene at 720p, the whole scene (4 s at 30 fps: 120 frames), per format. */
async function measureVideoExport(page, url) {
  // A page of its own: the clip-limit scene above is kept in that page's storage.
  const context = await page.context().browser().newContext({ viewport: { width: 1280, height: 900 } });
  const app = await context.newPage();
  try {
    await app.goto(url);
    await app.waitForFunction(() => document.querySelector('.viewport canvas') !== null);
    await app.waitForTimeout(1500);
    await app.evaluate(() => {
      window.longTasks = [];
      new PerformanceObserver((list) => list.getEntries().forEach((entry) => window.longTasks.push([entry.startTime, entry.duration]))).observe({ type: 'longtask' });
    });
    for (const format of ['WebM (VP9)', 'MP4 (H.264)']) {
      const name = `video export 720p ${format}`;
      await app.getByRole('button', { name: 'Export ▾' }).click();
      await app.getByRole('menuitem', { name: /^Video/ }).click();
      const dialog = app.getByRole('dialog');
      const close = () => dialog.getByRole('button', { name: 'Close', exact: true }).click();
      if ((await dialog.getByLabel('Size').inputValue()) !== '720p') throw new Error('the video dialog no longer starts at 720p');
      const whole = dialog.getByRole('radio', { name: /^Whole scene/ });
      await whole.check();
      // Frames: the scene's duration (named by the radio) times the frame rate, as the dialog counts them.
      const duration = Number(/– ([\d.]+) s/.exec(await whole.evaluate((input) => input.parentElement.textContent))[1]);
      const frames = Math.max(1, Math.round(duration * Number(await dialog.getByLabel('Frame rate').inputValue())));
      // The Format list appears once the browser has said which encoders it has.
      const field = dialog.getByLabel('Format');
      const formats = await field.waitFor({ timeout: 60_000 }).then(() => field.locator('option').allTextContents(), () => []);
      if (!formats.includes(format)) {
        console.log(`${name}: not offered by this browser (it offers ${formats.join(', ') || 'no video format'})`);
        await close();
        continue;
      }
      await field.selectOption({ label: format });
      const tasksFrom = await app.evaluate(() => performance.now());
      const download = app.waitForEvent('download', { timeout: 1_800_000 });
      const failed = dialog.locator('.export-note.error').waitFor({ timeout: 1_800_000 });
      const started = performance.now();
      await dialog.getByRole('button', { name: 'Export', exact: true }).click();
      const outcome = await Promise.race([download, failed.then(() => null)]);
      const ms = performance.now() - started;
      if (!outcome) {
        console.log(`${name}: failed (${await dialog.locator('.export-note.error').textContent()})`);
        await close();
        continue;
      }
      const bytes = (await stat(await outcome.path())).size;
      await app.waitForTimeout(1500);
      const tasks = (await app.evaluate(() => window.longTasks)).filter(([start]) => start >= tasksFrom);
      const longest = Math.max(0, ...tasks.map(([, took]) => took));
      console.log(`${name}: ${Math.round(ms / frames)} ms per frame (${frames} frames in ${(ms / 1000).toFixed(1)} s, ${(bytes / 1048576).toFixed(1)} MB); ${tasks.length} long tasks, longest ${Math.round(longest)} ms`);
    }
  } finally {
    await context.close();
  }
}
