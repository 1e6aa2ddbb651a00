// <sway-player> and createPlayer (issue 23) in a plain static page: no Vite server, the built
// dist/player/sway-player.js served by a bare Node server, as someone's own site would serve it,
// and nothing else of Sway's: the player needs no other file.
import { expect, test, type Page } from '@playwright/test';
import { createReadStream, existsSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { join } from 'node:path';
import demo from '../../src/io/demo-scene.json' with { type: 'json' };
import { openApp } from './canvas';

const DIST = process.env.SWAY_DIST ?? 'dist';
const pages: Record<string, string> = {};
/** Every path a page asked the static server for (the player asks for nothing but itself). */
const requested: string[] = [];
let server: Server;
let origin = '';

test.beforeAll(async () => {
  server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? '/', 'http://host').pathname);
    if (pages[path] !== undefined) {
      response.writeHead(200, { 'content-type': path.endsWith('.json') ? 'application/json' : 'text/html' }).end(pages[path]);
      return;
    }
    // The built player, alone under /sway/ (its models are built in the page, its textures inline).
    requested.push(path);
    const file = join(DIST, 'player/sway-player.js');
    if (path !== '/sway/player/sway-player.js' || !existsSync(file)) {
      response.writeHead(404).end('not found');
      return;
    }
    response.writeHead(200, { 'content-type': 'text/javascript' });
    createReadStream(file).pipe(response);
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const address = server.address();
  origin = `http://127.0.0.1:${typeof address === 'object' && address ? address.port : 0}`;
});

test.afterAll(() => new Promise<void>((resolve) => server.close(() => resolve())));

const SCRIPT = '<script type="module" src="/sway/player/sway-player.js"></script>';

/** Opens a host page, failing the test on any error the page itself throws. */
async function host(page: Page, name: string, body: string): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  pages[`/${name}.html`] = `<!doctype html><html><head><meta charset="utf-8"></head><body style="margin:0">${body}</body></html>`;
  await page.goto(`${origin}/${name}.html`);
  return errors;
}

/** The player's canvas, compared in the page with an image (a data: URL): the share of pixels more than 8 levels apart. */
async function differingShare(page: Page, imageUrl: string): Promise<number> {
  return page.evaluate(async (url) => {
    const image = new Image();
    image.src = url;
    await image.decode();
    const canvas = document.querySelector('sway-player')!.shadowRoot!.querySelector('canvas')!;
    const read = (source: CanvasImageSource) => {
      const copy = document.createElement('canvas');
      copy.width = canvas.width;
      copy.height = canvas.height;
      const context = copy.getContext('2d')!;
      context.drawImage(source, 0, 0, copy.width, copy.height);
      return context.getImageData(0, 0, copy.width, copy.height).data;
    };
    const a = read(canvas);
    const b = read(image);
    let differing = 0;
    for (let i = 0; i < a.length; i += 4) {
      if (Math.abs(a[i]! - b[i]!) > 8 || Math.abs(a[i + 1]! - b[i + 1]!) > 8 || Math.abs(a[i + 2]! - b[i + 2]!) > 8) differing++;
    }
    return differing / (a.length / 4);
  }, imageUrl);
}

test('a static page plays the demo: the frame at 0.77 s is the export\'s render of it, and seek is exact', async ({ page, context }) => {
  test.setTimeout(90_000);
  // The editor's render of that frame without its overlays: the PNG the exports draw, 640 × 360.
  const editor = await context.newPage();
  await openApp(editor);
  await editor.getByRole('button', { name: 'Export ▾' }).click();
  await editor.getByRole('menuitem', { name: /^PNG sequence/ }).click();
  const dialog = editor.getByRole('dialog');
  await dialog.getByLabel('Size').selectOption('custom');
  await dialog.getByLabel('Width').fill('640');
  await dialog.getByLabel('Height').fill('360');
  await dialog.getByRole('radio', { name: 'Span' }).check();
  await dialog.getByLabel('From (s)').fill('0.77');
  await dialog.getByLabel('To (s)').fill('0.9');
  const download = editor.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const { unzipSync } = await import('fflate');
  const { readFile } = await import('node:fs/promises');
  const files = unzipSync(new Uint8Array(await readFile((await (await download).path())!)));
  // Its first frame is the scene at 0.77 s.
  const png = files[Object.keys(files).sort()[0]!]!;
  const exported = `data:image/png;base64,${Buffer.from(png).toString('base64')}`;
  await editor.close();

  pages['/ball.sway.json'] = JSON.stringify(demo);
  const errors = await host(page, 'frame', `${SCRIPT}<sway-player src="/ball.sway.json" time="0.77" style="width:640px;height:360px"></sway-player>`);
  await page.evaluate(() => customElements.whenDefined('sway-player'));
  expect(await page.locator('sway-player').evaluate((element: HTMLElement & { ready: Promise<boolean> }) => element.ready)).toBe(true);
  expect(await differingShare(page, exported)).toBeLessThan(0.002);

  // seek is frame-exact: away and back draws the same pixels; another time draws others.
  await page.locator('sway-player').evaluate((element: HTMLElement & { seek(t: number): void }) => element.seek(2));
  expect(await differingShare(page, exported)).toBeGreaterThan(0.005);
  await page.locator('sway-player').evaluate((element: HTMLElement & { seek(t: number): void }) => element.seek(0.77));
  expect(await differingShare(page, exported)).toBe(0);
  expect(errors).toEqual([]);
  // It fetched the scene and itself, no model or texture.
  expect(requested.filter((path) => path.startsWith('/sway/') && path !== '/sway/player/sway-player.js')).toEqual([]);
});

test('createPlayer: contact events fire at the demo\'s contacts, in order, then end', async ({ page, context }) => {
  // The markers the editor's timeline shows, computed by the engine in the harness page.
  const harness = await context.newPage();
  await harness.goto('/tests/harness/export-check.html');
  await expect(harness.locator('#result')).toHaveText('ready');
  const expected = await harness.evaluate((json) => (window as unknown as { __exportCheck: { contacts(json: string): string[] } }).__exportCheck.contacts(json), JSON.stringify(demo));
  await harness.close();
  expect(expected.length).toBeGreaterThan(2);

  pages['/ball.sway.json'] = JSON.stringify(demo);
  const errors = await host(page, 'api', `<canvas id="c" style="width:320px;height:180px"></canvas>`);
  const fired = await page.evaluate(async () => {
    const { createPlayer } = await import('/sway/player/sway-player.js' as string);
    const player = createPlayer(document.getElementById('c'), '/ball.sway.json', { autoplay: true, speed: 4 });
    const seen: string[] = [];
    player.addEventListener('contact', (event: CustomEvent) => seen.push(`${event.detail.a}–${event.detail.b} @ ${event.detail.time.toFixed(3)}`));
    await new Promise((resolve) => player.addEventListener('end', resolve));
    return { seen, time: player.time, duration: player.duration };
  });
  expect(fired.seen).toEqual(expected);
  expect(fired.time).toBe(fired.duration);
  expect(errors).toEqual([]);
});

test('a broken document fires error with the editor\'s message, and the host page carries on', async ({ page }) => {
  pages['/broken.sway.json'] = '{"format": "sway-scene", "version": 1, "objects": [';
  const errors = await host(page, 'broken', `${SCRIPT}
    <sway-player id="file" src="/broken.sway.json" style="width:300px;height:150px"></sway-player>
    <sway-player id="missing" src="/nowhere.sway.json" style="width:300px;height:150px"></sway-player>
    <sway-player id="link" scene="not*a*link" style="width:300px;height:150px"></sway-player>`);
  type Element = HTMLElement & { ready: Promise<boolean>; lastError: { message: string } | null };
  const messages = await page.evaluate(async () => {
    await customElements.whenDefined('sway-player');
    return Promise.all(
      ['file', 'missing', 'link'].map(async (id) => {
        const element = document.getElementById(id) as Element;
        return (await element.ready) ? 'played' : element.lastError!.message;
      }),
    );
  });
  expect(messages[0]).toMatch(/line 1, column \d+/);
  expect(messages[1]).toBe(`(file): ${origin}/nowhere.sway.json could not be fetched (HTTP 404)`);
  expect(messages[2]).toMatch(/^\(link\): character 4 of the scene is "\*"/);
  // The element says so in its own box.
  await expect(page.locator('#missing').getByRole('alert')).toContainText('This Sway scene could not be played.');
  expect(errors).toEqual([]);
});

test('prefers-reduced-motion: an autoplaying player starts paused on its first frame', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  pages['/ball.sway.json'] = JSON.stringify(demo);
  await host(page, 'calm', `${SCRIPT}<sway-player src="/ball.sway.json" autoplay loop controls style="width:320px;height:180px"></sway-player>`);
  const player = page.locator('sway-player');
  await page.evaluate(() => customElements.whenDefined('sway-player'));
  expect(await player.evaluate((element: HTMLElement & { ready: Promise<boolean> }) => element.ready)).toBe(true);
  await page.waitForTimeout(500);
  expect(await player.evaluate((element: HTMLElement & { currentTime: number }) => element.currentTime)).toBe(0);
  // Its own Play button starts it.
  await player.getByRole('button', { name: 'Play' }).click();
  await expect.poll(() => player.evaluate((element: HTMLElement & { currentTime: number }) => element.currentTime)).toBeGreaterThan(0);
});

test('Export ▾ → Embed: the HTML holds the player and the scene, the preview plays it, and the viewer link opens it full-window', async ({ page, context, baseURL }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: baseURL });
  await openApp(page);
  await page.getByRole('button', { name: 'Export ▾' }).click();
  await page.getByRole('menuitem', { name: /^Embed in a web page/ }).click();
  const dialog = page.getByRole('dialog', { name: 'Embed in a web page' });
  // The live preview is the snippet's element, drawing the scene.
  const preview = dialog.getByTestId('embed-preview').locator('sway-player');
  expect(await preview.evaluate((element: HTMLElement & { ready: Promise<boolean> }) => element.ready)).toBe(true);
  await dialog.getByRole('checkbox', { name: 'Loop' }).uncheck();
  await dialog.getByRole('button', { name: 'Copy HTML' }).click();
  await expect(dialog.getByRole('status')).toHaveText('HTML copied.');
  const html = await page.evaluate(() => navigator.clipboard.readText());
  expect(html).toMatch(new RegExp(`^<script type="module" src="${baseURL}player/sway-player.js"></script>\\n<sway-player scene="[A-Za-z0-9_-]+" autoplay controls style="width: 640px; height: 360px"></sway-player>$`));

  // The snippet, pasted into a plain page of someone's site, plays.
  const scene = /scene="([^"]+)"/.exec(html)![1]!;
  const errors = await host(page, 'pasted', html.replace(`${baseURL}player/`, '/sway/player/'));
  await page.evaluate(() => customElements.whenDefined('sway-player'));
  expect(await page.locator('sway-player').evaluate((element: HTMLElement & { ready: Promise<boolean> }) => element.ready)).toBe(true);
  expect(errors).toEqual([]);

  // The viewer link: player.html plays the scene full-window, with Open in Sway.
  await page.goto(`${baseURL}player.html#scene=${scene}`);
  await page.evaluate(() => customElements.whenDefined('sway-player'));
  expect(await page.locator('sway-player').evaluate((element: HTMLElement & { ready: Promise<boolean> }) => element.ready)).toBe(true);
  await expect(page.locator('#title')).toHaveText('Bouncing ball (paper Figure 2 e–h)');
  await page.getByRole('link', { name: 'Open in Sway' }).click();
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Bouncing ball (paper Figure 2 e–h)');
});

test('the controls\' scrubber follows the time while the player plays', async ({ page }) => {
  pages['/ball.sway.json'] = JSON.stringify(demo);
  await host(page, 'scrub', `${SCRIPT}<sway-player src="/ball.sway.json" autoplay loop controls style="width:320px;height:180px"></sway-player>`);
  const player = page.locator('sway-player');
  await page.evaluate(() => customElements.whenDefined('sway-player'));
  expect(await player.evaluate((element: HTMLElement & { ready: Promise<boolean> }) => element.ready)).toBe(true);
  const scrubber = player.getByRole('slider', { name: 'Time' });
  await expect.poll(async () => Number(await scrubber.inputValue())).toBeGreaterThan(0.5);
  await player.getByRole('button', { name: 'Pause' }).click();
  const held = Number(await scrubber.inputValue());
  expect(Math.abs(held - (await player.evaluate((element: HTMLElement & { currentTime: number }) => element.currentTime)))).toBeLessThan(0.05);
});

test('camera="orbit": a visitor turns the view by dragging and with the arrow keys, and zooms with the wheel', async ({ page }) => {
  pages['/ball.sway.json'] = JSON.stringify(demo);
  const errors = await host(page, 'orbit', `${SCRIPT}<sway-player src="/ball.sway.json" time="0.77" camera="orbit" style="width:480px;height:270px"></sway-player>`);
  const player = page.locator('sway-player');
  await page.evaluate(() => customElements.whenDefined('sway-player'));
  expect(await player.evaluate((element: HTMLElement & { ready: Promise<boolean> }) => element.ready)).toBe(true);
  const canvas = player.getByLabel(/^Animated 3D scene: drag or use the arrow keys to turn it/);
  const snapshot = () => canvas.evaluate((element: HTMLCanvasElement) => element.toDataURL());
  const saved = await snapshot();

  // The keyboard: Tab reaches the canvas; ← turns one way and → turns back to the same pixels.
  await page.keyboard.press('Tab');
  await expect(canvas).toBeFocused();
  await page.keyboard.press('ArrowLeft');
  expect(await differingShare(page, saved)).toBeGreaterThan(0.02);
  await page.keyboard.press('ArrowRight');
  expect(await differingShare(page, saved)).toBeLessThan(0.001);

  // A drag across a third of its width turns the camera: another view of the same frame.
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 160, box.y + box.height / 2, { steps: 8 });
  await page.mouse.up();
  expect(await differingShare(page, saved)).toBeGreaterThan(0.05);
  const dragged = await snapshot();

  // The wheel zooms out; the page does not scroll.
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 400);
  await expect.poll(() => differingShare(page, dragged)).toBeGreaterThan(0.02);
  expect(await page.evaluate(() => window.scrollY)).toBe(0);
  // Still the frame it was asked for: turning the camera does not move the time.
  expect(await player.evaluate((element: HTMLElement & { currentTime: number }) => element.currentTime)).toBe(0.77);
  expect(errors).toEqual([]);
});

test('the player file stays within its budget: 200 KB gzip, three inside', async () => {
  const { readFileSync } = await import('node:fs');
  const { gzipSync } = await import('node:zlib');
  const script = readFileSync(join(DIST, 'player/sway-player.js'));
  expect(gzipSync(script, { level: 9 }).length / 1024).toBeLessThanOrEqual(200);
});
