// Issue 21, "a layout that fits": at 1280 × 800 the timeline toolbar keeps to one row with the node
// graph open, the status line says all it has (its tooltip), the Library's presets are all in
// reach without scrolling at 900 px, the Scene menu stays inside the window, and the view
// preferences (lattice checkbox, node graph, timeline height) survive a reload. No canvas is read.
import { expect, test, type Page } from '@playwright/test';

async function open(page: Page): Promise<void> {
  await page.goto('/');
  await page.waitForFunction(() => document.querySelector('.viewport canvas') !== null && performance.getEntriesByName('sway:scene-ready').length > 0);
}

const toolbar = (page: Page) => page.getByRole('toolbar', { name: 'Timeline' });

/** How many rows the toolbar's controls sit on (by their tops). */
async function toolbarRows(page: Page): Promise<number> {
  return toolbar(page).evaluate((bar) => {
    const tops = [...bar.children].filter((c) => (c as HTMLElement).offsetParent !== null).map((c) => Math.round(c.getBoundingClientRect().top + c.getBoundingClientRect().height / 2));
    return new Set(tops.map((t) => Math.round(t / 12))).size;
  });
}

test('at 1280 × 800 the timeline toolbar stays on one row, with the node graph open too, and the status line has its whole text', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await open(page);
  expect(await toolbarRows(page)).toBe(1);
  await page.getByRole('button', { name: 'Node graph' }).click();
  await expect(page.getByRole('button', { name: 'Node graph' })).toHaveAttribute('aria-pressed', 'true');
  expect(await toolbarRows(page)).toBe(1);
  // A long status: cut to its room on screen, whole in its tooltip and for a screen reader.
  await page.getByRole('button', { name: /^Scale:/ }).click(); // nothing selected: it says what to do
  const status = toolbar(page).locator('.tl-status');
  await expect(status).not.toBeEmpty();
  const text = (await status.textContent())!;
  expect(text).toMatch(/^Drag a preset onto a row of the timeline, or select an object first/);
  await expect(status).toHaveAttribute('title', text);
});

test('every preset in the Library is in reach without scrolling at 900 px', async ({ page }) => {
  await open(page);
  const library = page.getByRole('complementary', { name: 'Preset library' });
  const cards = library.locator('.preset-card');
  await expect(cards).toHaveCount(9);
  const bottom = (await library.boundingBox())!;
  for (const card of await cards.all()) {
    const box = (await card.boundingBox())!;
    expect(box.y + box.height, `${await card.getAttribute('aria-label')}`).toBeLessThanOrEqual(bottom.y + bottom.height);
  }
});

test('the Scene menu stays inside the window at 1280 × 800', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await open(page);
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  const box = (await page.getByRole('menu', { name: 'Scene' }).boundingBox())!;
  expect(box.x).toBeGreaterThanOrEqual(0);
  expect(box.x + box.width).toBeLessThanOrEqual(1280);
  expect(box.y + box.height).toBeLessThanOrEqual(800);
});

test('view preferences survive a reload: the lattice checkbox, the node graph and the timeline height', async ({ page }) => {
  await open(page);
  const lattice = page.getByLabel('Show the selected object’s lattice');
  await expect(lattice).toBeChecked();
  await lattice.uncheck();
  await page.getByRole('button', { name: 'Node graph' }).click();
  // Drag the bar above the timeline up by 100 px: the timeline grows by as much.
  const timeline = page.getByRole('region', { name: 'Timeline' });
  const before = (await timeline.boundingBox())!.height;
  const splitter = page.getByRole('separator', { name: 'Timeline height' });
  const bar = (await splitter.boundingBox())!;
  await page.mouse.move(bar.x + bar.width / 2, bar.y + bar.height / 2);
  await page.mouse.down();
  await page.mouse.move(bar.x + bar.width / 2, bar.y + bar.height / 2 - 100, { steps: 5 });
  await page.mouse.up();
  const taller = (await timeline.boundingBox())!.height;
  expect(taller - before).toBeGreaterThan(90);
  // And by keyboard, a step at a time.
  await splitter.focus();
  await page.keyboard.press('ArrowDown');
  const stepped = (await timeline.boundingBox())!.height;
  expect(taller - stepped).toBeGreaterThan(20);

  await page.reload();
  await page.waitForFunction(() => performance.getEntriesByName('sway:scene-ready').length > 0);
  await expect(page.getByLabel('Show the selected object’s lattice')).not.toBeChecked();
  await expect(page.getByRole('button', { name: 'Node graph' })).toHaveAttribute('aria-pressed', 'true');
  expect(Math.abs((await page.getByRole('region', { name: 'Timeline' }).boundingBox())!.height - stepped)).toBeLessThan(2);
});

test('the viewport’s contact corner names the scene on screen: opening another scene rewrites it', async ({ page }) => {
  await open(page);
  // The ball's first floor contact: its marker moves the playhead there.
  await page.getByRole('button', { name: /^Contact with Floor at/ }).first().click();
  await expect(page.getByTestId('live-contacts')).toHaveText('Touching: Floor – Ball');
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: /Duck dash/ }).click();
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Duck dash/);
  // The same pair of object indices touches (the floor and the duck): the names are the new scene's.
  await expect(page.getByTestId('live-contacts')).toHaveText('Touching: Floor – Duck');
});
