// Issue 24: the timeline by keyboard alone. Tab reaches the timeline's one tab stop (a roving
// tabindex over its clips); with a clip focused the arrows move, trim and go between clips, Enter
// selects, Delete removes; each edit is one undo step and the status line says what happened. A
// preset card takes Enter. No mouse, and no canvas read.
import { expect, test, type Page } from '@playwright/test';

async function open(page: Page): Promise<void> {
  await page.goto('/');
  await page.waitForFunction(() => performance.getEntriesByName('sway:scene-ready').length > 0);
}

const focusedClip = (page: Page) => page.evaluate(() => (document.activeElement as HTMLElement | null)?.dataset.clipId ?? null);
const status = (page: Page) => page.locator('.tl-status');
const startField = (page: Page) => page.getByLabel('Start', { exact: true });
const durationField = (page: Page) => page.getByLabel('Duration', { exact: true });

/** Presses Tab until a clip has the focus; returns how many presses it took. */
async function tabToTimeline(page: Page): Promise<number> {
  for (let presses = 1; presses <= 80; presses++) {
    await page.keyboard.press('Tab');
    if (await focusedClip(page)) return presses;
  }
  throw new Error('Tab never reached a clip');
}

test('move, trim, go between and delete clips with the keyboard; each is one undo step', async ({ page }) => {
  await open(page);
  await tabToTimeline(page);
  const first = (await focusedClip(page))!;
  // One tab stop: the next Tab leaves the timeline rather than visiting every clip.
  await page.keyboard.press('Tab');
  expect(await focusedClip(page)).toBeNull();
  await page.keyboard.press('Shift+Tab');
  expect(await focusedClip(page)).toBe(first);

  // Enter: the inspector shows it.
  await page.keyboard.press('Enter');
  const clip = page.locator(`[data-clip-id="${first}"]`);
  await expect(clip).toHaveAttribute('aria-pressed', 'true');
  const start = Number(await startField(page).inputValue());
  const duration = Number(await durationField(page).inputValue());

  // → moves it a frame later; Ctrl+Z puts it back.
  await page.keyboard.press('ArrowRight');
  await expect(startField(page)).toHaveValue(String(Number((start + 1 / 30).toFixed(3))));
  await expect(status(page)).toHaveText(/moved to \d+\.\d\d s\./);
  await page.keyboard.press('Control+z');
  await expect(startField(page)).toHaveValue(String(start));

  // Alt + Shift + → trims its end a frame later; Alt + → its start; each one undo step.
  await clip.focus();
  await page.keyboard.press('Alt+Shift+ArrowRight');
  await expect(durationField(page)).toHaveValue(String(Number((duration + 1 / 30).toFixed(3))));
  await expect(status(page)).toHaveText(/ends at \d+\.\d\d s\./);
  await page.keyboard.press('Alt+ArrowRight');
  await expect(startField(page)).toHaveValue(String(Number((start + 1 / 30).toFixed(3))));
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  await expect(startField(page)).toHaveValue(String(start));
  await expect(durationField(page)).toHaveValue(String(duration));

  // ↓ goes to the nearest clip on the next track; Delete removes the focused clip, Ctrl+Z brings it back.
  await clip.focus();
  await page.keyboard.press('ArrowDown');
  const below = (await focusedClip(page))!;
  expect(below).not.toBe(first);
  await page.keyboard.press('Delete');
  await expect(page.locator(`[data-clip-id="${below}"]`)).toHaveCount(0);
  await page.keyboard.press('Control+z');
  await expect(page.locator(`[data-clip-id="${below}"]`)).toHaveCount(1);
});

test('a preset card takes Enter: the preset is added to the selected object at the playhead', async ({ page }) => {
  await open(page);
  const ball = page.getByRole('complementary', { name: 'Objects' }).getByRole('button', { name: /^Ball/ });
  await ball.focus();
  await page.keyboard.press('Enter');
  await expect(ball).toHaveAttribute('aria-pressed', 'true');
  const before = await page.locator('[data-clip-id]').count();
  await page.getByRole('button', { name: /^Rotate:/ }).focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('[data-clip-id]')).toHaveCount(before + 1);
  await expect(page.getByRole('button', { name: /^Rotate », Ball, 0\.00 to 1\.00 s/ })).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('Control+z');
  await expect(page.locator('[data-clip-id]')).toHaveCount(before);
});
