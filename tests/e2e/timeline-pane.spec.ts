// The timeline scrolls and zooms inside its own pane; clips past the scene's end; tiny clips; the
// timeline's keyboard shortcuts. As a person: mouse, keyboard and what is on screen.
import { expect, test, type Page } from '@playwright/test';
import { laneGeometry, nextFrames, openApp, openFirstDemo } from './canvas';

const readout = (page: Page) => page.getByRole('status', { name: 'Current time' });
const body = (page: Page) => page.locator('.tl-body');

async function ctrlWheel(page: Page, x: number, y: number, deltaY: number, times = 1) {
  await page.mouse.move(x, y);
  await page.keyboard.down('Control');
  for (let i = 0; i < times; i++) await page.mouse.wheel(0, deltaY);
  await page.keyboard.up('Control');
  await nextFrames(page, 2);
}

async function inViewport(page: Page, name: string) {
  const box = (await page.getByRole('button', { name, exact: true }).boundingBox())!;
  const width = page.viewportSize()!.width;
  expect(box.x, `${name} is on screen`).toBeGreaterThanOrEqual(0);
  expect(box.x + box.width, `${name} is on screen`).toBeLessThanOrEqual(width);
}

async function expectNoPageScroll(page: Page) {
  const { scrollWidth, innerWidth, scrollX } = await page.evaluate(() => ({ scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth, scrollX: window.scrollX }));
  expect(scrollWidth).toBeLessThanOrEqual(innerWidth);
  expect(scrollX).toBe(0);
}

test('zooming keeps the page in place: the timeline scrolls in its pane, headers and ruler stay, the time under the pointer stays', async ({ page }) => {
  const messages: string[] = [];
  page.on('console', (message) => messages.push(message.text()));
  await openApp(page);
  const tl = (await body(page).boundingBox())!;
  const ballHeader = page.locator('.row-header', { hasText: 'Ball' });
  const headerX = (await ballHeader.boundingBox())!.x;

  // The time under the pointer, read from the ruler's geometry before and after each zoom.
  const pointerX = tl.x + 520;
  const timeAt = async () => {
    const { left, zoom } = await laneGeometry(page);
    return (pointerX - left) / zoom;
  };
  const before = await timeAt();
  await ctrlWheel(page, pointerX, tl.y + 80, -250, 6);
  const { zoom } = await laneGeometry(page);
  expect(zoom).toBeGreaterThan(400);
  expect(Math.abs((await timeAt()) - before)).toBeLessThan(0.02);
  expect(await body(page).evaluate((el) => el.scrollLeft)).toBeGreaterThan(100);

  // The page itself never widens or scrolls; the top bar, the inspector and the zoom slider stay on screen.
  await expectNoPageScroll(page);
  for (const name of ['Undo', 'Redo', 'Open…', 'Save']) await inViewport(page, name);
  const inspector = (await page.getByRole('complementary', { name: 'Inspector' }).boundingBox())!;
  expect(inspector.x + inspector.width).toBeLessThanOrEqual(page.viewportSize()!.width);
  const slider = (await page.getByRole('slider', { name: 'Zoom' }).boundingBox())!;
  expect(slider.x + slider.width).toBeLessThanOrEqual(page.viewportSize()!.width);
  // Row headers and the ruler stay where they were while the lanes scrolled.
  expect((await ballHeader.boundingBox())!.x).toBeCloseTo(headerX, 0);
  expect((await page.locator('.ruler-corner').boundingBox())!.x).toBeCloseTo(headerX, 0);

  // The Zoom slider all the way: still no page scroll. Scrolling the pane sideways keeps the headers.
  await page.getByRole('slider', { name: 'Zoom' }).focus();
  await page.keyboard.press('End');
  await expectNoPageScroll(page);
  await body(page).evaluate((el) => el.scrollBy(300, 0));
  expect((await ballHeader.boundingBox())!.x).toBeCloseTo(headerX, 0);

  // F fits the scene again: its end is in view.
  await page.keyboard.press('Escape');
  await page.locator('.tl-body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('f');
  const end = (await page.locator('.scene-end').boundingBox())!;
  expect(end.x).toBeLessThan(tl.x + tl.width);
  expect(end.x).toBeGreaterThan(tl.x + 210);

  // Ctrl+wheel never met a passive listener.
  expect(messages.filter((m) => /passive event listener/i.test(m))).toEqual([]);
});

test('a clip dragged past the scene’s end is drawn outside and the scene can be extended to it', async ({ page }) => {
  await openApp(page);
  // The region after the end is drawn as outside the scene.
  const end = (await page.locator('.scene-end').boundingBox())!;
  const after = (await page.locator('.after-end').boundingBox())!;
  expect(after.x).toBeCloseTo(end.x, 0);
  expect(after.width).toBeGreaterThan(50);

  // Drag the second Bend clip (1.5–2.5 s) a second and a half later: it now ends at 4 s... then 1.2 s more.
  const { zoom } = await laneGeometry(page);
  const clip = page.getByRole('button', { name: 'Bend «' });
  const box = (await clip.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 2.7 * zoom, box.y + box.height / 2, { steps: 12 });
  await page.mouse.up();
  await expect(page.getByText(/A clip runs past the scene’s end \(4 s\)/)).toBeVisible();
  // The clip reaches into the outside region.
  expect((await clip.boundingBox())!.x + (await clip.boundingBox())!.width).toBeGreaterThan(end.x + 10);

  await page.getByRole('button', { name: 'Extend scene to 5.2 s' }).click();
  await expect(page.getByLabel('Scene duration')).toHaveValue('5.2');
  await expect(readout(page)).toContainText('/ 5.20 s');
  // End jumps to the new end; one undo takes the extension back, the next the move.
  await page.locator('.tl-body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('End');
  await expect(readout(page)).toContainText('5.20 s · frame 156');
  await page.keyboard.press('Control+z');
  await expect(page.getByText('Undo: extend scene')).toBeVisible();
  await expect(page.getByLabel('Scene duration')).toHaveValue('4');
  await page.keyboard.press('Control+z');
  await expect(page.getByText('Undo: move clip')).toBeVisible();
});

test('a tiny clip keeps grabbable edges, names itself in a tooltip, and a double-click zooms to it', async ({ page }) => {
  await openFirstDemo(page);
  // Trim the first Bend clip (0.5–1.5 s) to 0.1 s by typing its duration.
  await page.getByRole('button', { name: 'Bend »' }).click();
  const duration = page.getByLabel('Duration', { exact: true });
  await duration.fill('0.1');
  await duration.press('Enter');
  const clip = page.getByRole('button', { name: 'Bend »' });
  await expect(clip).toHaveAttribute('title', /^Bend » · 0\.50–0\.60 s/);
  const box = (await clip.boundingBox())!;
  expect(box.width).toBeLessThan(16);

  // Its right edge is grabbable just outside it: drag it 0.4 s later.
  const { zoom } = await laneGeometry(page);
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width + 3, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width + 3 + 0.4 * zoom, y, { steps: 8 });
  await page.mouse.up();
  await expect(duration).toHaveValue('0.5');
  // And its left edge: back to 0.1 s by trimming the start.
  await duration.fill('0.1');
  await duration.press('Enter');
  const small = (await clip.boundingBox())!;
  await page.mouse.move(small.x - 3, y);
  await page.mouse.down();
  await page.mouse.move(small.x - 3 - 0.2 * zoom, y, { steps: 8 });
  await page.mouse.up();
  // 0.3 s snaps to the fish's Motion Path clip, which starts at 0.25 s.
  await expect(page.getByLabel('Start', { exact: true })).toHaveValue('0.25');
  await expect(duration).toHaveValue('0.35');

  // A double-click zooms the timeline so the clip fills the view.
  await clip.dblclick();
  await expect.poll(async () => (await clip.boundingBox())!.width).toBeGreaterThan(500);
  const lanes = (await body(page).boundingBox())!;
  const fitted = (await clip.boundingBox())!;
  expect(fitted.x).toBeGreaterThan(lanes.x + 210);
  expect(fitted.x + fitted.width).toBeLessThan(lanes.x + lanes.width);
});

test('Home, End, comma and period move the playhead; ? lists the shortcuts', async ({ page }) => {
  await openApp(page);
  await page.locator('.tl-body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('End');
  await expect(readout(page)).toContainText('4.00 s · frame 120');
  await page.keyboard.press(',');
  await page.keyboard.press(',');
  await expect(readout(page)).toContainText('frame 118');
  await page.keyboard.press('.');
  await expect(readout(page)).toContainText('frame 119');
  await page.keyboard.press('Home');
  await expect(readout(page)).toContainText('0.00 s · frame 0');

  await page.keyboard.press('?');
  const panel = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(panel).toBeVisible();
  await expect(panel).toContainText('Fit the scene in the timeline');
  await expect(panel).toContainText('Step back / forward one frame');
  await page.keyboard.press('Escape');
  await expect(panel).toHaveCount(0);
  await page.getByRole('button', { name: 'Keyboard shortcuts' }).click();
  await expect(panel).toBeVisible();
  await panel.getByRole('button', { name: 'Close keyboard shortcuts' }).click();
  await expect(panel).toHaveCount(0);
});
