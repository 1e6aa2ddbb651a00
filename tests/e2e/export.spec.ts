// Export ▾ (issue 22): each export made through its dialog as a person does, then read back with
// other people's readers: the video demuxed and decoded by mediabunny, the GIF decoded by
// gifuct-js, the zip by fflate, the GLB loaded by three's GLTFLoader and played by a mixer.
import { expect, test, type Download, type Page } from '@playwright/test';
import { readFile } from 'node:fs/promises';
import { unzipSync } from 'fflate';
import { decompressFrames, parseGIF } from 'gifuct-js';
import { findColour, openApp, setTime } from './canvas';
import type { FrameBlob, GlbInfo, VideoInfo } from '../harness/export-check';

interface Check {
  videoInfo(bytes: Uint8Array): Promise<VideoInfo>;
  redInFrame(bytes: Uint8Array, t: number): Promise<FrameBlob>;
  alphaInFrame(bytes: Uint8Array, t: number): Promise<{ corner: number; red: number; redPixels: number }>;
  glbInfo(bytes: Uint8Array, times: number[]): Promise<GlbInfo>;
}

async function openExport(page: Page, item: RegExp) {
  await page.getByRole('button', { name: 'Export ▾' }).click();
  await page.getByRole('menuitem', { name: item }).click();
  return page.getByRole('dialog');
}

async function bytesOf(download: Download): Promise<Uint8Array> {
  return new Uint8Array(await readFile((await download.path())!));
}

/** A page with the reading harness, handed the exported bytes as base64 (evaluate carries strings well). */
async function harness(page: Page) {
  const other = await page.context().newPage();
  await other.goto('/tests/harness/export-check.html');
  await expect(other.locator('#result')).toHaveText('ready');
  return {
    call: <K extends keyof Check>(name: K, bytes: Uint8Array, ...rest: unknown[]) =>
      other.evaluate(
        async ([name, base64, rest]) => {
          const bytes = Uint8Array.from(atob(base64 as string), (c) => c.charCodeAt(0));
          const check = (window as unknown as { __exportCheck: Record<string, (...args: unknown[]) => unknown> }).__exportCheck;
          return check[name as string]!(bytes, ...(rest as unknown[]));
        },
        [name, Buffer.from(bytes).toString('base64'), rest] as const,
      ) as ReturnType<Check[K]>,
  };
}

async function viewportSize(page: Page): Promise<{ width: number; height: number }> {
  return page.evaluate(() => {
    const canvas = document.querySelector('.viewport canvas') as HTMLCanvasElement;
    return { width: canvas.width - (canvas.width % 2), height: canvas.height - (canvas.height % 2) };
  });
}

async function exportVideoSpan(page: Page, format: 'WebM (VP9)' | 'MP4 (H.264)', size: { width: number; height: number }, from: number, to: number) {
  const dialog = await openExport(page, /^Video/);
  await dialog.getByLabel('Size').selectOption('custom');
  await dialog.getByLabel('Width').fill(String(size.width));
  await dialog.getByLabel('Height').fill(String(size.height));
  await dialog.getByRole('radio', { name: 'Span' }).check();
  await dialog.getByLabel('From (s)').fill(String(from));
  await dialog.getByLabel('To (s)').fill(String(to));
  await dialog.getByLabel('Format').selectOption({ label: format });
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const file = await download;
  await expect(page.getByRole('status').filter({ hasText: /^Exported/ })).toBeVisible();
  return file;
}

test('Export ▾ → Video: a WebM and an MP4 of a span, frame-exact, whose frames are the editor\'s', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  const size = await viewportSize(page);
  // The editor's own frames at two times of the span, nothing selected (no overlays).
  const editor: Record<number, Awaited<ReturnType<typeof findColour>>> = {};
  for (const t of [0.6, 0.9]) {
    await setTime(page, t);
    editor[t] = await findColour(page, 'red');
  }
  const check = await harness(page);

  const webm = await exportVideoSpan(page, 'WebM (VP9)', size, 0.5, 1);
  expect(webm.suggestedFilename()).toBe('Bouncing ball (paper Figure 2 e–h).webm');
  const webmBytes = await bytesOf(webm);
  const info = await check.call('videoInfo', webmBytes);
  expect(info).toMatchObject({ frames: 15, width: size.width, height: size.height, codec: 'vp9' });
  expect(info.duration).toBeCloseTo(0.5, 3);
  expect(info.frameStep).toBeCloseTo(1 / 30, 4);
  // Frame n is the scene at 0.5 + n / 30: video 0.1 s is scene 0.6 s.
  const frames: Record<number, FrameBlob> = {};
  for (const t of [0.6, 0.9]) {
    frames[t] = await check.call('redInFrame', webmBytes, t - 0.5 + 1 / 60);
    expect(frames[t]!.count).toBeGreaterThan(200);
    expect(Math.abs(frames[t]!.x - editor[t]!.x)).toBeLessThan(1.5);
    expect(Math.abs(frames[t]!.y - editor[t]!.y)).toBeLessThan(1.5);
    expect(Math.abs(frames[t]!.count - editor[t]!.count) / editor[t]!.count).toBeLessThan(0.05);
  }
  // The two frames differ where the ball moves.
  expect(Math.hypot(frames[0.9]!.x - frames[0.6]!.x, frames[0.9]!.y - frames[0.6]!.y)).toBeGreaterThan(20);
  console.log(`webm ${size.width}×${size.height}, 15 frames: ${webmBytes.length} bytes`);

  const mp4 = await exportVideoSpan(page, 'MP4 (H.264)', size, 0.5, 0.8);
  expect(mp4.suggestedFilename()).toBe('Bouncing ball (paper Figure 2 e–h).mp4');
  const mp4Bytes = await bytesOf(mp4);
  expect(await check.call('videoInfo', mp4Bytes)).toMatchObject({ frames: 9, width: size.width, height: size.height, codec: 'avc' });
  const mp4Frame = await check.call('redInFrame', mp4Bytes, 0.1 + 1 / 60);
  expect(Math.abs(mp4Frame.x - editor[0.6]!.x)).toBeLessThan(1.5);
  expect(Math.abs(mp4Frame.y - editor[0.6]!.y)).toBeLessThan(1.5);

  // A transparent background is WebM with alpha: the floor and the ball opaque, the sky clear.
  const dialog = await openExport(page, /^Video/);
  await dialog.getByLabel('Size').selectOption('480p');
  await dialog.getByRole('radio', { name: 'Span' }).check();
  await dialog.getByLabel('From (s)').fill('0.5');
  await dialog.getByLabel('To (s)').fill('0.7');
  await dialog.getByLabel('Background').selectOption('Transparent');
  await expect(dialog.getByText('Transparent video is WebM (VP9 with alpha).')).toBeVisible();
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const clear = await bytesOf(await download);
  const alpha = await check.call('alphaInFrame', clear, 0.1);
  expect(alpha.corner).toBeLessThan(8);
  expect(alpha.redPixels).toBeGreaterThan(200);
  expect(alpha.red).toBeGreaterThan(240);
});

test('Export ▾ → GIF and PNG sequence: every frame, the scene\'s timing, named after the scene', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  let dialog = await openExport(page, /^GIF/);
  await expect(dialog.getByLabel('Size')).toHaveValue('480 px');
  await dialog.getByLabel('Size').selectOption('320 px');
  await dialog.getByLabel('Frame rate').selectOption('15');
  await dialog.getByLabel(/Dither/).check();
  let download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const gif = await download;
  expect(gif.suggestedFilename()).toBe('Bouncing ball (paper Figure 2 e–h).gif');
  const parsed = parseGIF((await bytesOf(gif)).buffer as ArrayBuffer);
  const frames = decompressFrames(parsed, true);
  // 4 s at 15 fps: 60 frames whose delays add up to the scene's 4 s exactly.
  expect(frames).toHaveLength(60);
  expect(parsed.lsd).toMatchObject({ width: 320, height: 180 });
  expect(frames.reduce((sum, f) => sum + f.delay, 0)).toBe(4000);
  // The ball moves between the first frame and the 20th (1.33 s).
  const redAt = (f: (typeof frames)[number]) => {
    let sx = 0, n = 0;
    for (let i = 0; i < f.patch.length; i += 4) if (f.patch[i]! > 110 && f.patch[i]! > 2 * f.patch[i + 1]! && f.patch[i]! > 2 * f.patch[i + 2]!) (n++, (sx += (i / 4) % f.dims.width));
    return { n, x: sx / n };
  };
  expect(redAt(frames[0]!).n).toBeGreaterThan(30);
  expect(Math.abs(redAt(frames[20]!).x - redAt(frames[0]!).x)).toBeGreaterThan(10);

  dialog = await openExport(page, /^PNG sequence/);
  await dialog.getByLabel('Size').selectOption('480p');
  await dialog.getByRole('radio', { name: 'Span' }).check();
  await dialog.getByLabel('From (s)').fill('1');
  await dialog.getByLabel('To (s)').fill('1.5');
  await dialog.getByLabel('Background').selectOption('Transparent');
  download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  const zip = await download;
  expect(zip.suggestedFilename()).toBe('Bouncing ball (paper Figure 2 e–h) frames.zip');
  const files = unzipSync(await bytesOf(zip));
  const names = Object.keys(files).sort();
  expect(names).toHaveLength(15);
  expect(names[0]).toBe('Bouncing ball (paper Figure 2 e–h)/Bouncing ball (paper Figure 2 e–h)-0001.png');
  const png = files[names[0]!]!;
  const view = new DataView(png.buffer, png.byteOffset);
  expect([...png.subarray(1, 4)].map((c) => String.fromCharCode(c)).join('')).toBe('PNG');
  expect([view.getUint32(16), view.getUint32(20)]).toEqual([854, 480]);
  expect(png[25]).toBe(6); // colour type 6: RGBA, the background left transparent
});

test('Export ▾ → glTF: the GLB plays in three.js with the scene\'s motion and its morph targets', async ({ page }) => {
  await openApp(page);
  const dialog = await openExport(page, /^glTF/);
  // The bake runs as the dialog opens and says what the file holds.
  const summary = dialog.getByRole('status');
  await expect(summary).toContainText(/\d+ KB · 3 objects · 121 frames at 30 fps · 18 morph targets/);
  await expect(summary).toContainText('Floor: no deformation, still');
  await expect(dialog).toContainText('The staging trail is a shader effect and is left out.');
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Save .glb' }).click();
  const glb = await download;
  expect(glb.suggestedFilename()).toBe('Bouncing ball (paper Figure 2 e–h).glb');
  const check = await harness(page);
  const info = await check.call('glbInfo', await bytesOf(glb), [0, 1, 2]);
  expect(info.animations).toHaveLength(1);
  expect(info.animations[0]!.duration).toBeCloseTo(4, 5);
  expect(info.meshes.map((m) => [m.name, m.morphTargets])).toEqual(expect.arrayContaining([['Ball', 2], ['Fish', 16], ['Floor', 0]]));
  // The ball travels along its path: its centre differs from second to second.
  const ball = info.centres['Ball']!;
  expect(Math.hypot(ball[1]![0] - ball[0]![0], ball[1]![2] - ball[0]![2])).toBeGreaterThan(0.3);
  expect(info.centres['Floor']![0]).toEqual(info.centres['Floor']![2]);
});

test('an export can be cancelled, and a browser without a video encoder is offered GIF or PNG', async ({ page }) => {
  await openApp(page);
  let downloads = 0;
  page.on('download', () => downloads++);
  const dialog = await openExport(page, /^Video/);
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  await expect(dialog.getByText(/Frame \d+ of 120/)).toBeVisible();
  await dialog.getByRole('button', { name: 'Cancel export' }).click();
  await expect(dialog.getByText('Export cancelled: nothing was saved.')).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  expect(downloads).toBe(0);

  // Without WebCodecs (older Firefox, some Safari versions) the dialog says so, in words.
  await page.addInitScript(() => delete (window as { VideoEncoder?: unknown }).VideoEncoder);
  await openApp(page);
  const again = await openExport(page, /^Video/);
  await expect(again.getByRole('alert')).toContainText('This browser cannot encode video');
  await expect(again.getByRole('button', { name: 'Export', exact: true })).toBeDisabled();
  await again.getByRole('button', { name: 'GIF' }).click();
  await expect(page.getByRole('dialog', { name: 'Export GIF' })).toBeVisible();
});
