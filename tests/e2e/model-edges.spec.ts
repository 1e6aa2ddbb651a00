import { expect, test, type Page } from '@playwright/test';
import { openApp, openFile } from './canvas';

// Bad input gets a clear message, and nothing is lost: models whose glTF points outside itself or
// nests too deep, and a scene file that nests too deep, are refused in words with the scene kept.

const TRIANGLE = Buffer.from(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer).toString('base64');

/** A one-triangle glTF JSON whose buffer is `uri` and whose nodes form a chain `depth` long. */
function gltfText(uri: string, depth = 1): string {
  const nodes = Array.from({ length: depth }, (_, i) => (i < depth - 1 ? { children: [i + 1] } : { mesh: 0 }));
  return JSON.stringify({
    asset: { version: '2.0' },
    buffers: [{ uri, byteLength: 36 }],
    bufferViews: [{ buffer: 0, byteLength: 36 }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
    nodes,
    scenes: [{ nodes: [0] }],
    scene: 0,
  });
}

/** Everything that would reach the page as an error: thrown errors, unhandled rejections, console errors. */
async function watchPageErrors(page: Page): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(`pageerror: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`console: ${message.text()}`);
  });
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __swayPageErrors: string[] }).__swayPageErrors = seen;
    window.addEventListener('error', (event) => seen.push(`error: ${event.message}`));
    window.addEventListener('unhandledrejection', (event) => seen.push(`unhandledrejection: ${String(event.reason)}`));
  });
  return errors;
}

const pageErrors = (page: Page) => page.evaluate(() => (window as unknown as { __swayPageErrors: string[] }).__swayPageErrors);

async function addModel(page: Page, name: string, text: string): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: 'Add model…' }).click();
  await (await chooser).setFiles({ name, mimeType: 'model/gltf+json', buffer: Buffer.from(text) });
}

const objectsPanel = (page: Page) => page.getByRole('complementary', { name: 'Objects' });

test('a .gltf that refers to a file beside it is refused in words, and nothing is fetched for it', async ({ page }) => {
  const errors = await watchPageErrors(page);
  const requested: string[] = [];
  page.on('request', (request) => requested.push(request.url()));
  await openApp(page);
  await expect(objectsPanel(page).getByRole('listitem')).toHaveCount(3);

  await addModel(page, 'scene.gltf', gltfText('cube.bin'));
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('Could not open “scene.gltf”. Your scene was not changed.');
  await expect(alert).toContainText('(model): “scene.gltf” refers to files beside it (buffers[0] “cube.bin”); export it as .glb, or as .gltf with embedded data');
  await page.waitForTimeout(300); // a request the loader would make starts within a tick
  expect(requested.filter((url) => url.includes('cube.bin'))).toEqual([]);
  await page.getByRole('button', { name: 'Dismiss' }).click();
  await expect(objectsPanel(page).getByRole('listitem')).toHaveCount(3);

  // The same model with its buffer embedded is added.
  await addModel(page, 'triangle.gltf', gltfText(`data:application/octet-stream;base64,${TRIANGLE}`));
  await expect(page.getByRole('status').filter({ hasText: 'Added “triangle.gltf” as a new object.' })).toBeVisible();
  await expect(objectsPanel(page).getByRole('listitem')).toHaveCount(4);
  expect(errors).toEqual([]);
  expect(await pageErrors(page)).toEqual([]);
});

test('a model with 10,000 nested nodes is refused in words, and no error reaches the page', async ({ page }) => {
  const errors = await watchPageErrors(page);
  await openApp(page);
  await addModel(page, 'deep.gltf', gltfText(`data:application/octet-stream;base64,${TRIANGLE}`, 10_000));
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('Could not open “deep.gltf”. Your scene was not changed.');
  await expect(alert).toContainText('(model): “deep.gltf” nests its nodes more than 256 levels deep');
  await expect(alert).not.toContainText(/RangeError|call stack/i);
  await page.waitForTimeout(500);
  await expect(objectsPanel(page).getByRole('listitem')).toHaveCount(3);
  expect(errors).toEqual([]);
  expect(await pageErrors(page)).toEqual([]);
});

test('a scene file of 100 KB of “[” is refused with where it nests too deep', async ({ page }) => {
  const errors = await watchPageErrors(page);
  await openApp(page);
  await openFile(page, 'brackets.json', '['.repeat(100 * 1024));
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('Could not open “brackets.json”. Your scene was not changed.');
  await expect(alert).toContainText('(document): is not valid JSON: nested more than 512 levels deep at line 1, column 513');
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);
  expect(errors).toEqual([]);
  expect(await pageErrors(page)).toEqual([]);
});
