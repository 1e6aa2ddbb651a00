import { expect, test, type Locator, type Page } from '@playwright/test';
import { findColour, laneGeometry, nextFrames, openApp, setTime, openFirstDemo } from './canvas';

async function centre(locator: Locator) {
  await locator.scrollIntoViewIfNeeded();
  const box = (await locator.boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2, box };
}

async function drag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, modifiers: { alt?: boolean } = {}) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  if (modifiers.alt) await page.keyboard.down('Alt');
  await page.mouse.move(to.x, to.y, { steps: 12 });
  await page.mouse.up();
  if (modifiers.alt) await page.keyboard.up('Alt');
  await nextFrames(page, 3);
}

const row = (page: Page, name: string) => page.locator('.object-row', { has: page.locator('.row-name', { hasText: new RegExp(`^${name}$`) }) });

test('drag the Scale preset onto the ball, move it, trim it, undo twice; scrubbing moves the ball', async ({ page }) => {
  await openFirstDemo(page);
  await setTime(page, 1.5);
  const plain = await findColour(page, 'red');
  const { left, zoom } = await laneGeometry(page);

  // Drop the preset on the ball's row at 0.5 s: a 1 s Scale clip appears on a new Scale track.
  const ballRow = await centre(row(page, 'Ball'));
  await drag(page, await centre(page.getByRole('button', { name: /^Scale:/ })), { x: left + 0.5 * zoom, y: ballRow.y });
  const clip = page.getByRole('button', { name: 'Scale »' });
  await expect(clip).toHaveCount(1);
  await expect(clip).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByLabel('Start', { exact: true })).toHaveValue('0.5');
  await expect(page.getByLabel('Duration', { exact: true })).toHaveValue('1');
  const grown = await findColour(page, 'red');
  // At 1.5 s the clip has ended at End Scale 1.5: the ball covers about 1.5² as many pixels.
  expect(grown.count / plain.count).toBeGreaterThan(1.8);

  // Move it 0.6 s later by dragging its body (to 1.1–2.1 s: no clip edge or contact near to snap to).
  const body = await centre(clip);
  await drag(page, body, { x: body.x + 0.6 * zoom, y: body.y });
  await expect(page.getByLabel('Start', { exact: true })).toHaveValue('1.1');
  const moved = await findColour(page, 'red');
  expect(moved.count).toBeLessThan(grown.count * 0.85); // 40 % of the way through the clip now

  // Trim its end out to 3 s: at 1.5 s it is only a fifth of the way in.
  const { box } = await centre(clip);
  await drag(page, { x: box.x + box.width - 0.5, y: box.y + box.height / 2 }, { x: left + 3 * zoom, y: box.y + box.height / 2 });
  await expect(page.getByLabel('Duration', { exact: true })).toHaveValue('1.9');
  const trimmed = await findColour(page, 'red');
  expect(trimmed.count).toBeLessThan(moved.count * 0.9);
  expect((await clip.boundingBox())!.width).toBeCloseTo(1.9 * zoom, -1);

  // Undo twice: the trim, then the move. The clip and the picture are as right after the drop.
  await page.getByRole('button', { name: 'Undo' }).click();
  await page.getByRole('button', { name: 'Undo' }).click();
  await nextFrames(page, 3);
  const restored = (await clip.boundingBox())!;
  expect(restored.x).toBeCloseTo(left + 0.5 * zoom, 0);
  expect(restored.width).toBeCloseTo(zoom, -1);
  const back = await findColour(page, 'red');
  expect(Math.abs(back.count - grown.count) / grown.count).toBeLessThan(0.02);
  expect(Math.abs(back.x - grown.x)).toBeLessThan(2);

  // Scrub by dragging along the ruler: the viewport follows the playhead.
  const ruler = await centre(page.getByRole('slider', { name: 'Time' }));
  await drag(page, { x: left + 0.5 * zoom, y: ruler.y }, { x: left + 3 * zoom, y: ruler.y });
  await expect(page.getByRole('status', { name: 'Current time' })).toContainText('3.00 s · frame 90');
  const later = await findColour(page, 'red');
  expect(later.x - back.x).toBeGreaterThan(80);
});

test('a move that would overlap is refused visibly; Alt turns snapping off', async ({ page }) => {
  await openFirstDemo(page);
  const { left, zoom } = await laneGeometry(page);
  const reverse = page.getByRole('button', { name: 'Bend «' });
  const start = (await reverse.boundingBox())!.x;
  const body = await centre(reverse);
  // Drag the second bend clip half a second left, onto the first.
  await page.mouse.move(body.x, body.y);
  await page.mouse.down();
  await page.mouse.move(body.x - 0.5 * zoom, body.y, { steps: 10 });
  await expect(page.locator('.clip-refused')).toBeVisible();
  await expect(page.getByText('Clips in one track can’t overlap')).toBeVisible();
  await page.mouse.up();
  expect((await reverse.boundingBox())!.x).toBeCloseTo(start, 0);
  await expect(page.locator('.clip-refused')).toHaveCount(0);

  // Snapping: dropped 3 px from the playhead (at 2.8 s) the clip's start lands on it.
  await setTime(page, 2.8);
  const next = await centre(reverse);
  await drag(page, next, { x: next.x + 1.3 * zoom - 3, y: next.y });
  await expect(page.getByLabel('Start', { exact: true })).toHaveValue('2.8');
  // With Alt held it lands where the pointer says, off the frame grid.
  const again = await centre(reverse);
  await drag(page, again, { x: again.x + 0.3 * zoom + 1, y: again.y }, { alt: true });
  const value = Number(await page.getByLabel('Start', { exact: true }).inputValue());
  expect(value).toBeGreaterThan(3.04);
  expect(Math.abs(value * 30 - Math.round(value * 30))).toBeGreaterThan(0.01);
  expect(left).toBeGreaterThan(0);
});

test('the + menu adds clips, rows rename, collapse and mute, and groups animate every member', async ({ page }) => {
  await openFirstDemo(page);
  await page.getByRole('button', { name: 'Add clip to Ball' }).click();
  await page.getByRole('menuitem', { name: 'Rotate' }).click();
  // The ball's rotate track is busy at 0 s, so the new clip gets a track of its own.
  await expect(page.getByRole('button', { name: 'Rotate »' })).toHaveCount(2);

  await row(page, 'Fish').locator('.row-name').dblclick();
  await page.getByLabel('Rename Fish').fill('Nemo');
  await page.keyboard.press('Enter');
  await expect(page.getByRole('button', { name: /^Nemo/ }).first()).toBeVisible();
  await expect(row(page, 'Nemo')).toHaveCount(1);

  await page.getByRole('button', { name: 'Collapse Nemo' }).click();
  await expect(page.getByRole('button', { name: 'Bend »' })).toHaveCount(0);
  await page.getByRole('button', { name: 'Expand Nemo' }).click();
  await expect(page.getByRole('button', { name: 'Bend »' })).toHaveCount(1);

  // Muting the ball's motion path leaves it where it stands.
  await page.getByRole('button', { name: 'Mute Motion Path track of Ball' }).click();
  await setTime(page, 0.5);
  const a = await findColour(page, 'red');
  await setTime(page, 2.5);
  const b = await findColour(page, 'red');
  expect(Math.abs(a.x - b.x)).toBeLessThan(3);

  // Group ball and fish; a Scale clip on the group grows both.
  await page.getByRole('button', { name: 'Mute Motion Path track of Ball' }).click();
  const objects = page.getByRole('complementary', { name: 'Objects' });
  await objects.getByRole('button', { name: /^Ball/ }).click();
  await objects.getByRole('button', { name: /^Nemo/ }).click({ modifiers: ['Shift'] });
  await page.getByRole('button', { name: 'Group', exact: true }).click();
  await expect(row(page, 'Group 1')).toHaveCount(1);
  await setTime(page, 0);
  const fishBefore = await findColour(page, 'blue');
  const ballBefore = await findColour(page, 'red');
  await page.getByRole('button', { name: 'Add clip to Group 1' }).click();
  await page.getByRole('menuitem', { name: 'Scale' }).click();
  // The clip starts at the playhead (0 s) and ends at 1 s, at End Scale 1.5.
  await setTime(page, 1);
  const fishAfter = await findColour(page, 'blue');
  const ballAfter = await findColour(page, 'red');
  expect(fishAfter.count).toBeGreaterThan(fishBefore.count * 1.3);
  expect(ballAfter.count).toBeGreaterThan(ballBefore.count * 1.3);
});

test('select with shift-click and marquee; copy, paste at the playhead, duplicate, reverse and delete by keyboard', async ({ page }) => {
  await openApp(page);
  const forward = page.getByRole('button', { name: 'Bend »' });
  const backward = page.getByRole('button', { name: 'Bend «' });
  await forward.click();
  await backward.click({ modifiers: ['Shift'] });
  await expect(forward).toHaveAttribute('aria-pressed', 'true');
  await expect(backward).toHaveAttribute('aria-pressed', 'true');

  await page.keyboard.press('Control+c');
  await setTime(page, 3);
  await page.keyboard.press('Control+v');
  await expect(page.getByRole('button', { name: /^Bend [»«],/ })).toHaveCount(4);
  const { left, zoom } = await laneGeometry(page);
  const pasted = (await page.getByRole('button', { name: /^Bend [»«],/ }).nth(2).boundingBox())!;
  expect(pasted.x).toBeCloseTo(left + 3 * zoom, 0);

  await page.keyboard.press('Delete');
  await expect(page.getByRole('button', { name: /^Bend [»«],/ })).toHaveCount(2);

  // Marquee: drag across empty lane space over both bend clips.
  const track = await centre(page.locator('.track-row', { has: forward }).locator('[data-lane]'));
  const f = (await forward.boundingBox())!;
  await drag(page, { x: left + 3.2 * zoom, y: f.y - 1 }, { x: f.x + 10, y: f.y + f.height + 1 });
  await expect(forward).toHaveAttribute('aria-pressed', 'true');
  await expect(backward).toHaveAttribute('aria-pressed', 'true');
  expect(track.y).toBeGreaterThan(0);

  await page.getByRole('button', { name: 'Reverse', exact: true }).click();
  await expect(page.getByRole('button', { name: 'Bend «' })).toHaveCount(1);
  await expect(page.getByRole('button', { name: 'Bend »' })).toHaveCount(1);
  await page.keyboard.press('Control+d');
  await expect(page.getByRole('button', { name: /^Bend [»«],/ })).toHaveCount(4);
  await page.keyboard.press('Control+z');
  await expect(page.getByRole('button', { name: /^Bend [»«],/ })).toHaveCount(2);
});

test('zoom with ctrl+wheel, transport buttons and the scene duration field', async ({ page }) => {
  await openApp(page);
  const clip = page.getByRole('button', { name: 'Motion Path »' }).first();
  const before = (await clip.boundingBox())!.width;
  const over = await centre(clip);
  await page.mouse.move(over.x, over.y);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -300);
  await page.keyboard.up('Control');
  await expect.poll(async () => (await clip.boundingBox())!.width).toBeGreaterThan(before * 1.3);

  const readout = page.getByRole('status', { name: 'Current time' });
  await page.getByRole('button', { name: 'Next frame' }).click();
  await page.getByRole('button', { name: 'Next frame' }).click();
  await expect(readout).toContainText('frame 2');
  await page.getByRole('button', { name: 'Jump to start' }).click();
  await expect(readout).toContainText('frame 0');

  const field = page.getByLabel('Scene duration');
  await field.fill('abc');
  await field.press('Enter');
  await expect(page.getByText('Enter a number from 0.1 to 3600')).toBeVisible();
  await expect(readout).toContainText('/ 4.00 s');
  await field.fill('6');
  await field.press('Enter');
  await expect(readout).toContainText('/ 6.00 s');
});
