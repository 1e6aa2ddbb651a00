// Scene essentials as a person meets them: a new scene, its name and file; adding, placing (gizmo
// and fields), hiding, duplicating and removing objects; the Objects panel names a clip's object;
// a refused typed value goes back on blur; no deprecation warning at load.
import { expect, test, type Page } from '@playwright/test';
import { findColour, installPixelHelpers, nextFrames, openApp, waitForColour } from './canvas';

const inspector = (page: Page) => page.getByRole('complementary', { name: 'Inspector' });
const objects = (page: Page) => page.getByRole('complementary', { name: 'Objects' });

/** The yellow of a new duck (#f2c230), lit. */
async function findDuck(page: Page) {
  await installPixelHelpers(page);
  return page.evaluate(() => {
    const { data, width, height, scale } = window.__swayPixels!.viewport();
    let count = 0, sx = 0, sy = 0;
    for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) {
      const i = 4 * (y * width + x);
      const r = data[i]!, g = data[i + 1]!, b = data[i + 2]!;
      if (r > 150 && g > 110 && b < 90 && r - b > 100 && g > r * 0.6) { count++; sx += x; sy += y; }
    }
    const rect = document.querySelector('.viewport canvas')!.getBoundingClientRect();
    return { count, x: rect.left + sx / count / scale, y: rect.top + sy / count / scale };
  });
}

test('new scene, rename it in the top bar, save: the file is named after it', async ({ page }) => {
  const messages: string[] = [];
  page.on('console', (message) => messages.push(message.text()));
  await openApp(page);
  expect(messages.filter((m) => /THREE\.Clock/.test(m))).toEqual([]);

  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: 'New scene' }).click();
  const name = page.getByRole('textbox', { name: 'Scene name' });
  await expect(name).toHaveValue('Untitled');
  await expect(objects(page).getByRole('button', { name: /^Floor/ })).toHaveCount(1);
  await expect(objects(page).getByRole('button', { name: /^(Ball|Fish)/ })).toHaveCount(0);
  await nextFrames(page, 3);
  expect((await findColour(page, 'red')).count).toBe(0);

  await name.click();
  await name.fill('Bouncing ball');
  await page.keyboard.press('Enter');
  await expect(name).toHaveValue('Bouncing ball');
  // Escape while typing goes back to the name.
  await name.fill('Oops');
  await name.press('Escape');
  await expect(name).toHaveValue('Bouncing ball');

  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save', exact: true }).click();
  expect((await download).suggestedFilename()).toBe('Bouncing ball.sway.json');
  await expect(page.getByText('Saved Bouncing ball.sway.json')).toBeVisible();

  // Undo takes back the rename, then the new scene: the demo is back.
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByText('Undo: rename scene')).toBeVisible();
  await expect(name).toHaveValue('Untitled');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByText('Undo: new scene')).toBeVisible();
  await waitForColour(page, 'red');
});

test('add a duck from the Add menu, move it with the gizmo, undo; fields, hide, duplicate, remove', async ({ page }) => {
  await openApp(page);
  await objects(page).getByRole('button', { name: 'Add ▾' }).click();
  for (const label of ['Ball', 'Duck', 'Fish', 'Box', 'Cylinder', 'Cone', 'Torus', 'Capsule']) {
    await expect(page.getByRole('menuitem', { name: label, exact: true })).toBeVisible();
  }
  await page.getByRole('menuitem', { name: 'Duck', exact: true }).click();
  await expect(objects(page).getByRole('button', { name: /^Duck/ })).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByRole('button', { name: 'Add clip to Duck' })).toBeVisible();
  const x = inspector(page).getByLabel('Position X');
  await expect(x).toHaveValue('0');
  await expect.poll(async () => (await findDuck(page)).count).toBeGreaterThan(200);
  const start = await findDuck(page);

  // Drag the gizmo's centre handle (it moves in the view's plane) 120 px to the right.
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(start.x + 120, start.y, { steps: 10 });
  await page.mouse.up();
  await expect.poll(async () => Number(await x.inputValue())).toBeGreaterThan(0.5);
  const moved = await findDuck(page);
  expect(moved.x - start.x).toBeGreaterThan(80);
  // The drag did not orbit the camera, and the duck stays selected.
  await expect(objects(page).getByRole('button', { name: /^Duck/ })).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('Control+z');
  await expect(page.getByText('Undo: move object')).toBeVisible();
  await expect(x).toHaveValue('0');
  await nextFrames(page, 3);
  expect(Math.abs((await findDuck(page)).x - start.x)).toBeLessThan(4);

  // Typed placement: Y up by one unit moves the duck up on screen.
  const y = inspector(page).getByLabel('Position Y');
  await y.fill('1.43');
  await y.press('Enter');
  await nextFrames(page, 3);
  expect((await findDuck(page)).y).toBeLessThan(start.y - 30);
  // The gizmo rotates with E: the Rotate button is pressed.
  await inspector(page).getByRole('heading', { name: 'Duck' }).click();
  await page.keyboard.press('e');
  await expect(page.getByRole('button', { name: 'Rotate', exact: true })).toHaveAttribute('aria-pressed', 'true');

  // Hide it from the Objects panel: gone from the canvas; one undo brings it back.
  await objects(page).getByRole('button', { name: 'Hide Duck' }).click();
  await nextFrames(page, 3);
  expect((await findDuck(page)).count).toBe(0);
  await page.keyboard.press('Control+z');
  await nextFrames(page, 3);
  expect((await findDuck(page)).count).toBeGreaterThan(200);

  // Duplicate (Ctrl+D with no clip selected), then remove the copy with Delete; undo brings it back.
  await objects(page).getByRole('button', { name: /^Duck/ }).click();
  await page.keyboard.press('Control+d');
  await expect(objects(page).getByRole('button', { name: /^Duck copy/ })).toHaveAttribute('aria-pressed', 'true');
  await expect(inspector(page).getByLabel('Position X')).toHaveValue('1.5');
  await page.keyboard.press('Delete');
  await expect(objects(page).getByRole('button', { name: /^Duck copy/ })).toHaveCount(0);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByText('Undo: remove object')).toBeVisible();
  await expect(objects(page).getByRole('button', { name: /^Duck copy/ })).toHaveCount(1);
  // The inspector's Remove button removes an object with its row in the timeline.
  await objects(page).getByRole('button', { name: /^Duck copy/ }).click();
  await inspector(page).getByRole('button', { name: 'Remove', exact: true }).click();
  await expect(page.getByRole('button', { name: 'Add clip to Duck copy' })).toHaveCount(0);
});

test('the Objects panel names the clip’s object; a refused typed value goes back on blur, the message stays', async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Bend »' }).click();
  await expect(page.getByTestId('selection')).toHaveText('Selected: Bend clip of Fish');

  const field = inspector(page).getByLabel('Bend Factor', { exact: true });
  await field.fill('99');
  await field.press('Tab');
  await expect(field).toHaveValue('0.4');
  await expect(inspector(page).getByRole('alert')).toHaveText('Enter a number from -10 to 10');
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();
});
