import { expect, test, type Page } from '@playwright/test';
import { installPixelHelpers, openApp, openFile, setTime, nextFrames } from './canvas';
import demo from '../../src/io/demo-scene.json' with { type: 'json' };
import { zlibSync } from 'fflate';

/**
 * The canvas as RGBA bytes (the renderer keeps its drawing buffer), sent out of the page as
 * base64: as an array of numbers, two megabytes of pixels took seconds to cross.
 */
async function canvasPixels(page: Page): Promise<{ width: number; height: number; data: Buffer }> {
  await installPixelHelpers(page);
  const { width, height, base64 } = await page.evaluate(async () => {
    const { width, height, data } = window.__swayPixels!.viewport();
    const url = await new Promise<string>((resolve) => {
      const reader = new FileReader();
      reader.onload = () => resolve(reader.result as string);
      reader.readAsDataURL(new Blob([data as Uint8ClampedArray<ArrayBuffer>]));
    });
    return { width, height, base64: url.slice(url.indexOf(',') + 1) };
  });
  return { width, height, data: Buffer.from(base64, 'base64') };
}

/** Share of pixels differing by more than a few levels in any channel. */
function differingShare(a: { data: Buffer }, b: { data: Buffer }): number {
  let differing = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (Math.abs(a.data[i]! - b.data[i]!) > 6 || Math.abs(a.data[i + 1]! - b.data[i + 1]!) > 6 || Math.abs(a.data[i + 2]! - b.data[i + 2]!) > 6) differing++;
  }
  return differing / (a.data.length / 4);
}

const ballOnly = () => {
  const scene = structuredClone(demo) as Record<string, any>;
  scene.name = 'Ball only';
  scene.objects = scene.objects.filter((o: { id: string }) => o.id !== 'fish');
  scene.tracks = scene.tracks.filter((t: { target: { id: string } }) => t.target.id !== 'fish');
  return JSON.stringify(scene);
};

const objectsPanel = (page: Page) => page.getByRole('complementary', { name: 'Objects' });

test('Copy link (Ctrl+Shift+C) → the link in a new page draws the same frame', async ({ page, context, baseURL }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: baseURL });
  await openApp(page);
  await setTime(page, 1);
  await page.locator('.viewport').click({ position: { x: 5, y: 5 } }); // focus the page, not a field
  await page.keyboard.press('Control+Shift+C');
  const toast = page.getByRole('status').filter({ hasText: 'Link copied' });
  await expect(toast).toContainText(/Link copied: [\d,]+ characters\./);
  const url = await page.evaluate(() => navigator.clipboard.readText());
  expect(url).toMatch(/#scene=[A-Za-z0-9_-]+$/);
  expect(url.length).toBeLessThan(1500);
  console.log(`demo link: ${url.length} characters`);
  const before = await canvasPixels(page);

  const other = await context.newPage();
  await openApp(other, url);
  await expect(other.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);
  await expect(other).toHaveURL(/\/$/); // the link leaves the address bar once read
  await setTime(other, 1);
  await nextFrames(other, 3);
  const after = await canvasPixels(other);
  expect(after.width).toBe(before.width);
  expect(differingShare(before, after)).toBeLessThan(0.002);
});

test('a cut or changed link says what is wrong, and the scene stays', async ({ page, context, baseURL }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: baseURL });
  await openApp(page);
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Link copied' })).toBeVisible();
  const url = await page.evaluate(() => navigator.clipboard.readText());

  await page.goto(url.slice(0, -40));
  await expect(page.getByRole('alert')).toContainText('Could not open “the link”. Your scene was not changed.');
  await expect(page.getByRole('alert')).toContainText('(link): is cut short');
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);

  await page.goto(url.replace('#scene=', '#scene=%25'));
  await expect(page.getByRole('alert')).toContainText('which a Sway link never contains');
});

test('reload brings the autosaved scene back, without the undo history', async ({ page }) => {
  await openApp(page);
  await openFile(page, 'ball-only.json', ballOnly());
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Ball only/);
  await expect(page.getByRole('button', { name: 'Undo' })).toBeEnabled();
  // The menu lists it once it is kept.
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await expect(page.getByRole('menu', { name: 'Scene' }).getByRole('menuitem', { name: /^Ball only.*open now/ })).toBeVisible();
  await page.keyboard.press('Escape');

  await page.reload();
  await page.waitForFunction(() => performance.getEntriesByName('sway:scene-ready').length > 0);
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Ball only/);
  await expect(objectsPanel(page).getByRole('button', { name: /^Fish/ })).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();
  const ready = await page.evaluate(() => (performance.getEntriesByName('sway:scene-ready')[0] as PerformanceMark).detail as { source: string; ms: number; sinceNavigation: number });
  expect(ready.source).toBe('autosave');
  console.log(`autosave restored ${ready.ms.toFixed(0)} ms after the app started (${ready.sinceNavigation.toFixed(0)} ms after navigation)`);

  // The demo it replaced was never changed, so it is no record of its own: it stays among the demos.
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await expect(page.getByRole('menuitem', { name: /^Ball only/ })).toBeDisabled();
  await expect(page.locator('.recent-row .recent-name')).toHaveText(['Ball only']);
  await page.getByRole('menuitem', { name: /^Bouncing ball and fish/ }).click();
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);
  await expect(objectsPanel(page).getByRole('button', { name: /^Fish/ })).toHaveCount(1);
});

test('a second tab on the same scene warns, and can take it over', async ({ page, context }) => {
  await openApp(page);
  await openFile(page, 'ball-only.json', ballOnly());
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await expect(page.getByRole('menuitem', { name: /^Ball only.*open now/ })).toBeVisible();
  await page.keyboard.press('Escape');

  const second = await context.newPage();
  await openApp(second);
  await expect(second.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Ball only/);
  const warning = second.getByRole('alertdialog', { name: 'Scene open in another tab' });
  await expect(warning).toContainText('This scene is open in another tab.');
  await warning.getByRole('button', { name: 'Edit it here instead' }).click();
  await expect(warning).toHaveCount(0);
  await expect(page.getByRole('alertdialog')).toContainText('This scene is now being edited in another tab, so this tab stopped saving it.');
  await page.getByRole('button', { name: 'Keep working on a copy' }).click();
  await expect(page.getByRole('alertdialog')).toHaveCount(0);
});

test('a decompression bomb link is refused, and the scene stays', async ({ page }) => {
  const bomb = '#scene=' + Buffer.from(zlibSync(new Uint8Array(64 * 1024 * 1024), { level: 9 })).toString('base64url');
  await page.goto('/' + bomb);
  await expect(page.getByRole('alert')).toContainText('inflates to more than the 8 MB a scene may be');
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);
  const read = await page.evaluate(() => (performance.getEntriesByName('sway:link-read')[0] as PerformanceMark).detail as { ok: boolean; ms: number });
  expect(read.ok).toBe(false);
  // The time is a figure, not a pass mark (npm run bench has it for Node): printed for the notes.
  console.log(`bomb link of ${bomb.length} characters (64 MB of zeros) refused in ${read.ms.toFixed(0)} ms`);
});

test('Save writes “<scene name>.sway.json”, which Open… reads back', async ({ page }) => {
  await openApp(page);
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save' }).click();
  const file = await download;
  expect(file.suggestedFilename()).toBe('Bouncing ball (paper Figure 2 e–h).sway.json');
  const text = await (await file.createReadStream()).toArray().then((chunks) => Buffer.concat(chunks).toString('utf8'));
  await openFile(page, file.suggestedFilename(), text.replace('Bouncing ball (paper Figure 2 e–h)', 'Saved and opened'));
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Saved and opened/);
});

test('a scene autosaved by the version-1 database is still listed and reopened after the upgrade', async ({ page }) => {
  // Before the app's scripts run, the first time only: the database as the previous release left
  // it (one store of whole scene records, no list), holding one scene.
  const saved = JSON.parse(ballOnly()) as { name: string };
  saved.name = 'Kept from before';
  await page.addInitScript((text) => {
    if (sessionStorage.getItem('seeded')) return;
    sessionStorage.setItem('seeded', '1');
    const request = indexedDB.open('sway', 1);
    request.onupgradeneeded = () => {
      request.result.createObjectStore('scenes', { keyPath: 'id' }).put({ id: 's-old', name: 'Kept from before', savedAt: 1, text });
      request.result.createObjectStore('models', { keyPath: 'hash' });
    };
    request.onsuccess = () => request.result.close();
  }, JSON.stringify(saved));
  await openApp(page);
  // The app reopens the newest autosaved scene, which is that one, and lists it.
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Kept from before');
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await expect(page.getByRole('menuitem', { name: /^Kept from before.*open now/ })).toBeVisible();
});
