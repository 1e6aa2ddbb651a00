// Motion paths as a person uses them (issue 8): create a path from the inspector, see it on the
// canvas, scrub and watch the ball follow it, edit its vertices with the mouse and keyboard, undo.
import { expect, test, type Page } from '@playwright/test';
import { findColour, installPixelHelpers, nextFrames, openApp, setTime, type Blob2D } from './canvas';

const inspector = (page: Page) => page.getByRole('complementary', { name: 'Inspector' });

async function selectBallPathClip(page: Page) {
  await page.getByRole('button', { name: /^Motion Path »/ }).first().click();
  await expect(page.getByRole('heading', { name: 'Motion Path — Ball' })).toBeVisible();
}

async function typeInto(page: Page, label: string, value: string) {
  const field = inspector(page).getByLabel(label, { exact: true });
  await field.fill(value);
  await field.press('Enter');
  await nextFrames(page, 3);
}

interface GreenPixels {
  count: number;
  minX: number;
  maxX: number;
  /** Mean y of the green pixels in the leftmost and rightmost 6-pixel columns. */
  leftY: number;
  rightY: number;
  /** A bitmap of the green pixels, to compare two pictures of the line. */
  mask: string;
}

/** The highlighted path's green (line and handles) on the canvas, in CSS pixels. */
async function findPath(page: Page): Promise<GreenPixels> {
  await installPixelHelpers(page);
  return page.evaluate(() => {
    const { data, width, height, scale } = window.__swayPixels!.viewport();
    const xs: number[] = [], ys: number[] = [];
    const bits = new Uint8Array(Math.ceil((width * height) / 8));
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const i = 4 * (y * width + x);
        const r = data[i]!, g = data[i + 1]!, b = data[i + 2]!;
        if (!(g > 140 && r < 90 && g > b + 25 && b > 80)) continue;
        xs.push(x / scale);
        ys.push(y / scale);
        const bit = y * width + x;
        bits[bit >> 3]! |= 1 << (bit & 7);
      }
    }
    const minX = Math.min(...xs), maxX = Math.max(...xs);
    const meanY = (near: (x: number) => boolean) => {
      const picked = ys.filter((_, k) => near(xs[k]!));
      return picked.reduce((a, b) => a + b, 0) / picked.length;
    };
    let mask = '';
    for (let k = 0; k < bits.length; k++) mask += String.fromCharCode(65 + (bits[k]! & 15), 65 + (bits[k]! >> 4));
    return { count: xs.length, minX, maxX, leftY: meanY((x) => x < minX + 6), rightY: meanY((x) => x > maxX - 6), mask };
  });
}

function maskDifference(a: string, b: string): number {
  let differing = 0;
  for (let k = 0; k < a.length; k++) if (a[k] !== b[k]) differing++;
  return differing;
}

test('a helix path made in the inspector is drawn, and the ball follows it when scrubbed', async ({ page }) => {
  await openApp(page);
  await selectBallPathClip(page);
  await inspector(page).getByLabel('New Path Shape', { exact: true }).selectOption({ label: 'Helix' });
  await inspector(page).getByRole('button', { name: 'Create path' }).click();
  await expect(inspector(page).getByTestId('path-shape')).toContainText('Helix');
  // The clip now runs the new path: the Path list names it.
  await expect(inspector(page).getByLabel('Path', { exact: true })).toHaveValue('path-1');
  // Parameters reshape it: a helix of radius 1, 3 turns, 2 high, standing at the centre of the floor.
  await typeInto(page, 'Height', '2');
  await typeInto(page, 'Path Position X', '0');
  await typeInto(page, 'Path Position Y', '0.6');
  await typeInto(page, 'Path Position Z', '0');
  await expect(inspector(page).getByTestId('path-shape')).toContainText('Helix, 49 vertices');

  await setTime(page, 0);
  const path = await findPath(page);
  expect(path.count).toBeGreaterThan(300);

  // The demo's ball clip runs 0–3.5 s at constant speed: one turn is 35 frames. After each whole turn
  // the ball is back above where it started, a third of the height higher; half a turn on, across.
  const turns: Blob2D[] = [];
  for (const frame of [0, 35, 70, 105]) {
    await setTime(page, frame / 30);
    turns.push(await findColour(page, 'red'));
  }
  for (const ball of turns) expect(ball.count).toBeGreaterThan(300);
  for (let k = 1; k < turns.length; k++) {
    expect(Math.abs(turns[k]!.x - turns[0]!.x)).toBeLessThan(6);
    // Rising: drawn higher on the screen each turn, by about the same amount.
    expect(turns[k - 1]!.y - turns[k]!.y).toBeGreaterThan(20);
  }
  const rises = turns.slice(1).map((ball, k) => turns[k]!.y - ball.y);
  expect(Math.max(...rises) / Math.min(...rises)).toBeLessThan(1.4);
  await setTime(page, 18 / 30);
  const across = await findColour(page, 'red');
  // Half a turn: two radii across, on the other side of the helix.
  expect(Math.abs(across.x - turns[0]!.x)).toBeGreaterThan(60);
});

test('a freeform path: click the line to add a vertex, Delete removes it, drag a vertex and the ball moves, undo restores it', async ({ page }) => {
  await openApp(page);
  await selectBallPathClip(page);
  await inspector(page).getByRole('button', { name: 'Create path' }).click();
  const shape = inspector(page).getByTestId('path-shape');
  await expect(shape).toContainText('Freeform, 2 vertices');
  await setTime(page, 1);
  const canvas = (await page.locator('.viewport canvas').boundingBox())!;
  // The freeform path starts as a line from the ball 2 units along +X: its handles are the ends of the green.
  const line = await findPath(page);
  const start = { x: line.minX + 5, y: line.leftY };
  const end = { x: line.maxX - 5, y: line.rightY };
  expect(end.x - start.x).toBeGreaterThan(100);

  // A click on the line, between the handles, adds a vertex there.
  await page.mouse.click(canvas.x + (start.x + end.x) / 2, canvas.y + (start.y + end.y) / 2);
  await expect(shape).toContainText('Freeform, 3 vertices');
  await expect(inspector(page).getByText('Vertex 2 of 3')).toBeVisible();
  // Delete removes the selected vertex (not the selected clip).
  await page.keyboard.press('Delete');
  await expect(shape).toContainText('Freeform, 2 vertices');
  await expect(page.getByRole('button', { name: /^Motion Path »/ }).first()).toBeVisible();

  // Drag the end vertex towards the camera on the ground plane: the ball, at 1 s on its way there, moves.
  await nextFrames(page, 3);
  const before = await findColour(page, 'red');
  await page.mouse.move(canvas.x + end.x, canvas.y + end.y);
  await page.mouse.down();
  await page.mouse.move(canvas.x + end.x + 10, canvas.y + end.y + 60, { steps: 8 });
  await page.mouse.move(canvas.x + end.x + 20, canvas.y + end.y + 120, { steps: 8 });
  await page.mouse.up();
  await nextFrames(page, 3);
  const after = await findColour(page, 'red');
  expect(Math.hypot(after.x - before.x, after.y - before.y)).toBeGreaterThan(8);
  await expect(shape).toContainText('Freeform, 2 vertices');

  // One undo step for the whole drag: the ball is back.
  await page.keyboard.press('Control+z');
  await nextFrames(page, 3);
  const undone = await findColour(page, 'red');
  expect(Math.abs(undone.x - before.x)).toBeLessThan(2);
  expect(Math.abs(undone.y - before.y)).toBeLessThan(2);
});

test('Delete acts on what was selected last: a clip clicked after a vertex goes, and Undo names each step', async ({ page }) => {
  await openApp(page);
  await selectBallPathClip(page);
  await inspector(page).getByRole('button', { name: 'Create path' }).click();
  const shape = inspector(page).getByTestId('path-shape');
  await setTime(page, 1);
  const canvas = (await page.locator('.viewport canvas').boundingBox())!;
  const line = await findPath(page);
  await page.mouse.click(canvas.x + (line.minX + line.maxX) / 2, canvas.y + (line.leftY + line.rightY) / 2);
  await expect(shape).toContainText('Freeform, 3 vertices');
  await expect(inspector(page).getByText('Vertex 2 of 3')).toBeVisible();

  // The clip clicked in the timeline after the vertex is what Delete removes.
  const pathClips = page.getByRole('button', { name: /^Motion Path »/ });
  const before = await pathClips.count();
  await pathClips.first().click();
  await page.keyboard.press('Delete');
  await expect(pathClips).toHaveCount(before - 1);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByText('Undo: delete clip')).toBeVisible();
  await expect(pathClips).toHaveCount(before);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByText('Undo: add path vertex')).toBeVisible();

  // A click on the empty timeline below the tracks clears the selection: Delete then removes nothing.
  await pathClips.first().click();
  // Collapse the fish's rows, so there is room below the last track.
  await page.getByRole('button', { name: 'Collapse Fish' }).click();
  const body = (await page.locator('.tl-body').boundingBox())!;
  const lastRow = (await page.locator('.tl-row').last().boundingBox())!;
  expect(lastRow.y + lastRow.height + 12).toBeLessThan(body.y + body.height);
  const shown = await pathClips.count();
  await page.mouse.click(body.x + 400, lastRow.y + lastRow.height + 8);
  await expect(page.getByRole('heading', { name: 'Motion Path — Ball' })).toHaveCount(0);
  await page.keyboard.press('Delete');
  await nextFrames(page, 2);
  await expect(pathClips).toHaveCount(shown);
  await expect(page.getByRole('complementary', { name: 'Objects' }).getByRole('button', { name: /^Ball/ })).toHaveCount(1);
});

test('Smoothness changes the line; editing a shape’s vertex makes it freeform and undo brings the shape back', async ({ page }) => {
  await openApp(page);
  await selectBallPathClip(page);
  await setTime(page, 0);
  // The demo's bounce path, highlighted with its clip.
  const smooth = await findPath(page);
  expect(smooth.count).toBeGreaterThan(300);
  await typeInto(page, 'Smoothness', '0');
  const straight = await findPath(page);
  expect(maskDifference(smooth.mask, straight.mask)).toBeGreaterThan(50);
  await typeInto(page, 'Smoothness', '1');
  expect(maskDifference(straight.mask, (await findPath(page)).mask)).toBeGreaterThan(50);

  // A line shape; shift-click on the ground plane adds a vertex after the last, which makes it freeform.
  await inspector(page).getByLabel('New Path Shape', { exact: true }).selectOption({ label: 'Line' });
  await inspector(page).getByRole('button', { name: 'Create path' }).click();
  const shape = inspector(page).getByTestId('path-shape');
  await expect(shape).toContainText('Line, 2 vertices');
  await nextFrames(page, 3);
  const line = await findPath(page);
  const canvas = (await page.locator('.viewport canvas').boundingBox())!;
  await page.keyboard.down('Shift');
  await page.mouse.click(canvas.x + line.maxX + 80, canvas.y + line.rightY + 40);
  await page.keyboard.up('Shift');
  await expect(shape).toContainText('Freeform, 3 vertices');
  await expect(page.getByRole('heading', { name: 'Motion Path — Ball' })).toBeVisible();
  await page.keyboard.press('Control+z');
  await expect(shape).toContainText('Line, 2 vertices');
  await page.keyboard.press('Control+Shift+z');
  await expect(shape).toContainText('Freeform, 3 vertices');
});
