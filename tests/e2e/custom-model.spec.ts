import { expect, test, type Locator, type Page } from '@playwright/test';
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { findColour, installPixelHelpers, laneGeometry, nextFrames, openApp, setTime, waitForColour } from './canvas';

// Node has Blob but no FileReader; GLTFExporter's binary mode needs only readAsArrayBuffer.
if (typeof globalThis.FileReader === 'undefined') {
  (globalThis as Record<string, unknown>).FileReader = class {
    result: ArrayBuffer | null = null;
    onloadend: (() => void) | null = null;
    readAsArrayBuffer(blob: Blob) {
      void blob.arrayBuffer().then((buffer) => {
        this.result = buffer;
        this.onloadend?.();
      });
    }
  };
}

/** A small green crate, 3 units wide and off-centre, as a user's own .glb. */
async function crateGlb(): Promise<number[]> {
  const root = new THREE.Group();
  root.position.set(5, 2, -1);
  root.add(new THREE.Mesh(new THREE.BoxGeometry(3, 2, 2, 4, 4, 4), new THREE.MeshStandardMaterial({ color: '#18c83c', roughness: 0.7 })));
  const glb = (await new GLTFExporter().parseAsync(root, { binary: true })) as ArrayBuffer;
  return Array.from(new Uint8Array(glb));
}

async function greenPixels(page: Page): Promise<number> {
  await nextFrames(page, 2);
  await installPixelHelpers(page);
  return page.evaluate(() => {
    const { data } = window.__swayPixels!.viewport();
    let count = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i + 1]! > 90 && data[i + 1]! > data[i]! + 40 && data[i + 1]! > data[i + 2]! + 40) count++;
    return count;
  });
}

async function dropFile(page: Page, target: Locator, name: string, bytes: number[]): Promise<void> {
  const dataTransfer = await page.evaluateHandle(({ name, bytes }) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([new Uint8Array(bytes)], name, { type: 'model/gltf-binary' }));
    return transfer;
  }, { name, bytes });
  await target.dispatchEvent('dragover', { dataTransfer });
  await target.dispatchEvent('drop', { dataTransfer });
}

async function centre(locator: Locator) {
  await locator.scrollIntoViewIfNeeded();
  const box = (await locator.boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

const objectsPanel = (page: Page) => page.getByRole('complementary', { name: 'Objects' });

test('drop a .glb: a new object with its lattice appears, takes a clip, and survives a reload', async ({ page, context, baseURL }) => {
  const glb = await crateGlb();
  await openApp(page);
  expect(await greenPixels(page)).toBe(0);

  await dropFile(page, page.locator('.viewport'), 'crate.glb', glb);
  await expect(page.getByRole('status').filter({ hasText: 'Added “crate.glb” as a new object.' })).toBeVisible();
  await expect(objectsPanel(page).getByRole('button', { name: /Crate.*crate\.glb/ })).toHaveAttribute('aria-pressed', 'true');
  await setTime(page, 0);
  const rest = await greenPixels(page);
  expect(rest).toBeGreaterThan(300);
  expect((await findColour(page, 'amber')).count).toBeGreaterThan(100); // its lattice, since it is selected

  // Give it a Scale clip by dragging the preset onto its timeline row at 0.5 s.
  const { left, zoom } = await laneGeometry(page);
  const row = page.locator('.object-row', { has: page.locator('.row-name', { hasText: /^Crate$/ }) });
  const to = await centre(row);
  const from = await centre(page.getByRole('button', { name: /^Scale:/ }));
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(left + 0.5 * zoom, to.y, { steps: 12 });
  await page.mouse.up();
  await expect(page.getByRole('button', { name: 'Scale »' })).toHaveCount(1);
  await setTime(page, 1.5);
  expect(await greenPixels(page)).toBeGreaterThan(rest * 1.6); // End Scale 1.5 through the lattice

  // The model is kept in this browser: after a reload it is drawn again, not as a placeholder.
  await page.waitForTimeout(700); // the autosave's debounce
  await page.reload();
  await expect(objectsPanel(page).getByRole('button', { name: /^Crate/ })).toBeVisible();
  await waitForColour(page, 'red');
  await setTime(page, 0);
  expect(await greenPixels(page)).toBeGreaterThan(rest * 0.8);

  // Someone without the file sees a grey box of its size and is told which model is missing.
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: baseURL });
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Models you added travel by file' })).toBeVisible();
  const url = await page.evaluate(() => navigator.clipboard.readText());
  const stranger = await (await context.browser()!.newContext({ viewport: { width: 1280, height: 900 } })).newPage();
  await openApp(stranger, url);
  await expect(stranger.getByRole('status').filter({ hasText: /repair/ })).toContainText('the model “crate.glb” is not in this browser; it shows as a grey box of its size');
  await setTime(stranger, 0);
  expect(await greenPixels(stranger)).toBe(0);
  await stranger.context().close();
});

test('a broken model file is refused with a message and the scene stays', async ({ page }) => {
  await openApp(page);
  const glb = await crateGlb();
  await dropFile(page, page.locator('.viewport'), 'half.glb', glb.slice(0, 300));
  await expect(page.getByRole('alert')).toContainText('Could not open “half.glb”. Your scene was not changed.');
  await expect(page.getByRole('alert')).toContainText('(model): “half.glb” could not be read as glTF');
  await page.getByRole('button', { name: 'Dismiss' }).click();

  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: 'Add model…' }).click();
  await (await chooser).setFiles({ name: 'notes.gltf', mimeType: 'model/gltf+json', buffer: Buffer.from('not a model') });
  await expect(page.getByRole('alert')).toContainText('neither a binary glTF (.glb) nor a glTF JSON (.gltf) file');
  await expect(objectsPanel(page).getByRole('listitem')).toHaveCount(3);
});
