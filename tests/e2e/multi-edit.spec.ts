// Several clips selected: the inspector edits every one of the active clip's kind, as one undo step,
// showing "—" where they differ; a click inside the selection makes that clip the active one.
import { expect, test, type Locator, type Page } from '@playwright/test';
import { findColour, nextFrames, openApp, setTime, openFirstDemo } from './canvas';

const inspector = (page: Page) => page.getByRole('complementary', { name: 'Inspector' });
const bendFactor = (page: Page) => inspector(page).getByLabel('Bend Factor', { exact: true });

/** Clicks an empty stretch of the Floor's row (clearing the selection), then the clip: it alone is selected. */
async function selectOnly(page: Page, clip: Locator) {
  const lane = (await page.locator('.object-row', { hasText: 'Floor' }).locator('[data-lane]').boundingBox())!;
  await page.mouse.click(lane.x + lane.width - 20, lane.y + lane.height / 2);
  await clip.click();
}

test('three Bend clips take one Bend Factor together, and one Ctrl+Z restores all three', async ({ page }) => {
  await openApp(page);
  // A third Bend clip on the fish, at 3 s, from the + menu (Bend Factor 0.5 by default, the demo's are 0.4).
  await setTime(page, 3);
  await page.getByRole('button', { name: 'Add clip to Fish' }).click();
  await page.getByRole('menuitem', { name: /Bend/ }).click();
  const bends = page.locator('[data-clip-id^="fish-bend"], [data-clip-id^="bend"]');
  await expect(bends).toHaveCount(3);
  const factor0 = await bendFactor(page).inputValue();

  await setTime(page, 1);
  const before = await findColour(page, 'blue');
  // Select the demo's two with shift-clicks, then the new one too: three selected.
  await page.getByRole('button', { name: 'Bend »' }).first().click();
  await page.getByRole('button', { name: 'Bend «' }).click({ modifiers: ['Shift'] });
  await bends.nth(2).click({ modifiers: ['Shift'] });
  await expect(page.getByTestId('multi-edit')).toContainText('Editing 3 Bend clips (Fish)');
  await expect(page.getByTestId('selection')).toHaveText('Selected: 3 clips of Fish');
  // The shift-clicked clip is the active one; the factors differ: a dash.
  await expect(bendFactor(page)).toHaveValue('—');

  await bendFactor(page).fill('1.5');
  await bendFactor(page).press('Enter');
  await expect(bendFactor(page)).toHaveValue('1.5');
  await nextFrames(page, 3);
  const bent = await findColour(page, 'blue');
  expect(Math.abs(bent.maxY - bent.minY - (before.maxY - before.minY)) + Math.abs(bent.count - before.count) / 50).toBeGreaterThan(2);

  // A click inside the selection makes that clip the active one; the selection stays.
  await bends.nth(0).click();
  await expect(page.getByTestId('multi-edit')).toContainText('Editing 3 Bend clips');
  // Each of the three has it: select each alone.
  for (const index of [0, 1, 2]) {
    await selectOnly(page, bends.nth(index));
    await expect(page.getByTestId('multi-edit')).toHaveCount(0);
    await expect(bendFactor(page)).toHaveValue('1.5');
  }
  // Select the three again for the undo.
  await bends.nth(0).click({ modifiers: ['Shift'] });
  await bends.nth(1).click({ modifiers: ['Shift'] });

  // One undo step restores all three (Ctrl+Z once the field is left: in a field it undoes typing).
  await inspector(page).getByRole('heading', { name: 'Bend — Fish' }).click();
  await expect(bendFactor(page)).toHaveValue('1.5');
  await page.keyboard.press('Control+z');
  await expect(page.getByText('Undo: change Bend Factor of 3 clips')).toBeVisible();
  await expect(bendFactor(page)).toHaveValue('—');
  await selectOnly(page, bends.nth(0));
  await expect(bendFactor(page)).toHaveValue('0.4');
  await selectOnly(page, bends.nth(1));
  await expect(bendFactor(page)).toHaveValue('0.4');
  await selectOnly(page, bends.nth(2));
  await expect(bendFactor(page)).toHaveValue(factor0);
  await nextFrames(page, 3);
  const restored = await findColour(page, 'blue');
  expect(Math.abs(restored.count - before.count)).toBeLessThan(Math.max(20, before.count * 0.01));
});

test('a click inside a selection makes that clip the one shown; other kinds are named, not edited', async ({ page }) => {
  await openFirstDemo(page);
  await page.getByRole('button', { name: 'Bend »' }).click();
  await page.getByRole('button', { name: 'Bend «' }).click({ modifiers: ['Shift'] });
  await page.getByRole('button', { name: 'Rotate »' }).click({ modifiers: ['Shift'] });
  // The Rotate clip was added last: it is active, alone of its kind; the two Bends are named.
  await expect(inspector(page).getByRole('heading', { name: 'Rotate — Ball' })).toBeVisible();
  await expect(inspector(page)).toContainText('2 other selected clips are of another kind');
  // Clicking a Bend inside the selection shows the Bends, the selection unchanged.
  await page.getByRole('button', { name: 'Bend «' }).click();
  await expect(inspector(page).getByRole('heading', { name: 'Bend — Fish' })).toBeVisible();
  await expect(page.getByTestId('multi-edit')).toContainText('Editing 2 Bend clips');
  await expect(page.getByRole('button', { name: 'Rotate »' })).toHaveAttribute('aria-pressed', 'true');
  // Their directions differ: neither button is pressed; choosing Forward sets both, one step.
  await expect(inspector(page).getByRole('button', { name: 'Forward »' })).toHaveAttribute('aria-pressed', 'false');
  await expect(inspector(page).getByRole('button', { name: 'Reverse «' })).toHaveAttribute('aria-pressed', 'false');
  await inspector(page).getByRole('button', { name: 'Forward »' }).click();
  await expect(page.getByRole('button', { name: 'Bend »' })).toHaveCount(2);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByRole('button', { name: 'Bend «' })).toHaveCount(1);
  // A duration typed for both applies to both.
  const duration = inspector(page).getByLabel('Duration', { exact: true });
  await duration.fill('0.5');
  await duration.press('Enter');
  await page.getByRole('button', { name: 'Bend »' }).click();
  await expect(duration).toHaveValue('0.5');
  await page.getByRole('button', { name: 'Bend «' }).click();
  await expect(duration).toHaveValue('0.5');
});
