// A render error in one panel shows a readable message in that panel, with Try again, Save file and
// Reload, never a blank page; the other panels and the scene are untouched.
import { expect, test } from '@playwright/test';

test('a panel that fails to render says so in its place, and the page goes on', async ({ page }) => {
  const pageErrors: string[] = [];
  page.on('pageerror', (error) => pageErrors.push(error.message));
  await page.goto('/tests/harness/panel-boundary.html');
  await page.getByRole('button', { name: 'Break this panel' }).click();

  const message = page.getByRole('alert', { name: 'The timeline stopped' });
  await expect(message).toContainText('The timeline hit a problem and stopped. Your scene is not lost');
  await expect(message).toContainText('Objects are not valid as a React child');
  await expect(page.getByRole('region', { name: 'Other panel' })).toContainText('The other panel works.');
  expect(pageErrors).toEqual([]);

  const download = page.waitForEvent('download');
  await message.getByRole('button', { name: 'Save file' }).click();
  expect((await download).suggestedFilename()).toBe('Bouncing ball (paper Figure 2 e–h).sway.json');

  await message.getByRole('button', { name: 'Try again' }).click();
  await expect(page.getByRole('region', { name: 'Breakable panel' })).toContainText('This panel works.');
  await expect(message).toHaveCount(0);
});
