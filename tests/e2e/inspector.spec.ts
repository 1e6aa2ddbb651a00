import { expect, test, type Page } from '@playwright/test';
import { findColour, nextFrames, openApp, setTime, type Blob2D } from './canvas';

// The demo's first Bend clip (fish-bend-1: 0.5–1.5 s, Slow-in & Slow-out, Bend Factor 0.4).
async function selectFirstBendClip(page: Page) {
  await page.getByRole('button', { name: /^Bend »/ }).first().click();
  await expect(page.getByRole('heading', { name: 'Bend — Fish' })).toBeVisible();
}

const inspector = (page: Page) => page.getByRole('complementary', { name: 'Inspector' });
const bendFactor = (page: Page) => inspector(page).getByLabel('Bend Factor', { exact: true });

/** How far apart two pictures of the fish are, in pixels of count and extent. */
function blobDistance(a: Blob2D, b: Blob2D): number {
  return Math.abs(a.count - b.count) / Math.max(1, a.count) * 100 + Math.abs(a.minY - b.minY) + Math.abs(a.maxY - b.maxY) + Math.abs(a.y - b.y);
}

test('Easing None exposes both speeds and changes the animation curve', async ({ page }) => {
  await openApp(page);
  await selectFirstBendClip(page);
  const curve = inspector(page).getByTestId('curve-path');
  const easedPath = await curve.getAttribute('d');
  expect(easedPath).toMatch(/^M/);
  // Slow-in & Slow-out eases both ends: no speeds to set.
  await expect(inspector(page).getByLabel('Start Speed', { exact: true })).toHaveCount(0);
  await expect(inspector(page).getByLabel('End Speed', { exact: true })).toHaveCount(0);

  await inspector(page).getByLabel('Easing', { exact: true }).selectOption({ label: 'None' });
  await expect(curve).not.toHaveAttribute('d', easedPath!);
  await expect(inspector(page).getByLabel('Start Speed', { exact: true })).toHaveValue('1');
  await expect(inspector(page).getByLabel('End Speed', { exact: true })).toHaveValue('1');
  await expect(inspector(page).getByRole('slider', { name: 'Start Speed' })).toBeVisible();

  // Slow-in exposes End Speed only (paper §4.2.3).
  await inspector(page).getByLabel('Easing', { exact: true }).selectOption({ label: 'Slow-in' });
  await expect(inspector(page).getByLabel('Start Speed', { exact: true })).toHaveCount(0);
  await expect(inspector(page).getByLabel('End Speed', { exact: true })).toBeVisible();

  // Reverse shows on the plot's caption.
  await inspector(page).getByRole('button', { name: 'Reverse «' }).click();
  await expect(inspector(page).getByRole('button', { name: 'Reverse «' })).toHaveAttribute('aria-pressed', 'true');
  await expect(inspector(page).getByText(/plays in reverse/)).toBeVisible();
});

test('a typed Bend Factor that is not a number is refused; 0.8 bends the fish more', async ({ page }) => {
  await openApp(page);
  await setTime(page, 1.2);
  const before = await findColour(page, 'blue');
  expect(before.count).toBeGreaterThan(200);
  await selectFirstBendClip(page);
  const undo = page.getByRole('button', { name: 'Undo' });
  await expect(undo).toBeDisabled();

  const field = bendFactor(page);
  for (const bad of ['abc', '1e999', '', '11']) {
    await field.fill(bad);
    await field.press('Enter');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(inspector(page).getByRole('alert')).toHaveText('Enter a number from -10 to 10');
  }
  // Nothing was applied: no undo step, the same picture.
  await expect(undo).toBeDisabled();
  await nextFrames(page, 3);
  expect(blobDistance(await findColour(page, 'blue'), before)).toBeLessThan(0.5);
  // Escape clears the error and shows the clip's value again.
  await field.press('Escape');
  await expect(field).not.toHaveAttribute('aria-invalid', 'true');
  await expect(field).toHaveValue('0.4');

  await field.fill('0.8');
  await field.press('Enter');
  await expect(field).not.toHaveAttribute('aria-invalid', 'true');
  await expect(inspector(page).getByRole('alert')).toHaveCount(0);
  await expect(field).toHaveValue('0.8');
  await expect(undo).toBeEnabled();
  await nextFrames(page, 3);
  expect(blobDistance(await findColour(page, 'blue'), before)).toBeGreaterThan(2);
});

test('a timing change that would overlap the next clip is refused with a message', async ({ page }) => {
  await openApp(page);
  await selectFirstBendClip(page);
  const duration = inspector(page).getByLabel('Duration', { exact: true });
  await duration.fill('2');
  await duration.press('Enter');
  await expect(duration).toHaveAttribute('aria-invalid', 'true');
  await expect(inspector(page).getByRole('alert')).toHaveText('That would overlap another clip on this track');
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();
  await duration.fill('0.75');
  await duration.press('Tab');
  await expect(duration).not.toHaveAttribute('aria-invalid', 'true');
  await expect(duration).toHaveValue('0.75');
});

test('a slider drag is one undo step', async ({ page }) => {
  await openApp(page);
  await selectFirstBendClip(page);
  const slider = inspector(page).getByRole('slider', { name: 'Bend Factor' });
  await slider.scrollIntoViewIfNeeded();
  const box = (await slider.boundingBox())!;
  // 0.4 on −10…10 sits just right of the middle; drag the thumb from there well to the right.
  const y = box.y + box.height / 2;
  const fromX = box.x + box.width * 0.52;
  await page.mouse.move(fromX, y);
  await page.mouse.down();
  await page.mouse.move(fromX + box.width * 0.1, y, { steps: 5 });
  await page.mouse.move(fromX + box.width * 0.25, y, { steps: 5 });
  await page.mouse.up();
  const dragged = Number(await bendFactor(page).inputValue());
  expect(dragged).toBeGreaterThan(3);

  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(bendFactor(page)).toHaveValue('0.4');
  // The whole drag was one step: nothing is left to undo.
  await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();
  await page.getByRole('button', { name: 'Redo' }).click();
  await expect(bendFactor(page)).toHaveValue(String(dragged));
});

test('selecting an object shows its name, colour and model; renaming it', async ({ page }) => {
  await openApp(page);
  await expect(inspector(page)).toContainText('Select a clip or an object to see its settings.');
  const objects = page.getByRole('complementary', { name: 'Objects' });
  await objects.getByRole('button', { name: /^Ball/ }).click();
  await expect(inspector(page).getByRole('heading', { name: 'Object' })).toBeVisible();
  await expect(inspector(page)).toContainText('ball');

  const name = inspector(page).getByLabel('Name', { exact: true });
  await expect(name).toHaveValue('Ball');
  await name.fill('Bouncy ball');
  await name.press('Enter');
  await expect(objects.getByRole('button', { name: /^Bouncy ball/ })).toBeVisible();
  // An empty name is no edit: the field goes back to the name.
  await name.fill('  ');
  await name.press('Enter');
  await expect(name).toHaveValue('Bouncy ball');

  const colour = inspector(page).getByLabel('Colour', { exact: true });
  await expect(colour).toHaveValue('#e8412c');
  await colour.fill('#2050ff');
  await expect(inspector(page)).toContainText('#2050ff');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(colour).toHaveValue('#e8412c');
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(name).toHaveValue('Ball');
});
