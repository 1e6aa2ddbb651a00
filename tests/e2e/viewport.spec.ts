import { expect, test } from '@playwright/test';
import { findColour, nextFrames, openApp, setTime } from './canvas';

test('the demo opens on the bouncing ball, and setting the time moves it along its path', async ({ page }) => {
  await openApp(page);
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);

  await setTime(page, 0.5);
  await expect(page.getByRole('status', { name: 'Current time' })).toContainText('0.50 s · frame 15');
  const early = await findColour(page, 'red');
  expect(early.count).toBeGreaterThan(500);

  await setTime(page, 2.5);
  await expect(page.getByRole('status', { name: 'Current time' })).toContainText('2.50 s · frame 75');
  const late = await findColour(page, 'red');
  expect(late.count).toBeGreaterThan(500);
  // The bounce path runs from left (x = -4) to right (x = 4): the ball is drawn further right.
  expect(late.x - early.x).toBeGreaterThan(150);

  // Going back to the first time draws the ball where it was: evaluation is a function of time.
  await setTime(page, 0.5);
  const again = await findColour(page, 'red');
  expect(Math.abs(again.x - early.x)).toBeLessThan(2);
  expect(Math.abs(again.y - early.y)).toBeLessThan(2);
});

test('play advances the time and pause stops it; space toggles play', async ({ page }) => {
  await openApp(page);
  const readout = page.getByRole('status', { name: 'Current time' });
  await page.getByRole('button', { name: 'Play' }).click();
  await expect(readout).not.toContainText('0.00 s');
  await page.getByRole('button', { name: 'Pause' }).click();
  const paused = await readout.textContent();
  await page.waitForTimeout(300);
  await expect(readout).toHaveText(paused!);

  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
});

test('clicking the ball selects it, clicking empty sky clears the selection', async ({ page }) => {
  await openApp(page);
  await setTime(page, 1);
  const ball = await findColour(page, 'red');
  const canvas = page.locator('.viewport canvas');
  const box = (await canvas.boundingBox())!;
  await page.mouse.click(box.x + ball.x, box.y + ball.y);
  await expect(page.getByTestId('selection')).toHaveText('Selected: Ball');
  await expect(page.getByRole('complementary', { name: 'Objects' }).getByRole('button', { name: /^Ball/ })).toHaveAttribute('aria-pressed', 'true');

  await page.mouse.click(box.x + box.width - 20, box.y + 20);
  await expect(page.getByTestId('selection')).toHaveText('Nothing selected');
});

test('dragging in the viewport orbits the camera', async ({ page }) => {
  await openApp(page);
  await setTime(page, 1);
  const before = await findColour(page, 'red');
  const box = (await page.locator('.viewport canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height * 0.8);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 250, box.y + box.height * 0.8, { steps: 8 });
  await page.mouse.up();
  await nextFrames(page, 3);
  const after = await findColour(page, 'red');
  expect(Math.abs(after.x - before.x)).toBeGreaterThan(40);
  // An orbit drag is not a click: nothing got selected.
  await expect(page.getByTestId('selection')).toHaveText('Nothing selected');
});
