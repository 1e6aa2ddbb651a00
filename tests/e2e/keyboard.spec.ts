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

test('a curve point in the node graph moves with the arrow keys, one undo step each', async ({ page }) => {
  await open(page);
  await page.getByRole('button', { name: /^Bend », Fish/ }).first().focus();
  await page.keyboard.press('Enter');
  await page.getByRole('button', { name: 'Node graph' }).focus();
  await page.keyboard.press('Enter');
  const editor = page.getByRole('img', { name: 'Animation curve editor' }).first();
  await expect(editor).toBeVisible();
  // A preset's end points are held at (0, 0) and (1, 1); a custom curve's end takes the keys.
  const effect = page.locator('.react-flow__node').filter({ has: page.locator('[data-node-kind="effect"]') }).first();
  await effect.getByLabel('Stylization Type').focus();
  await effect.getByLabel('Stylization Type').selectOption({ label: 'Custom' });
  const end = () => editor.getByRole('button', { name: /^Curve point 2 of 2/ });
  await end().focus();
  await expect(end()).toHaveAccessibleName('Curve point 2 of 2: time 1.00, value 1.00');
  await page.keyboard.press('Shift+ArrowDown');
  await expect(end()).toHaveAccessibleName('Curve point 2 of 2: time 1.00, value 0.90');
  await page.keyboard.press('ArrowDown');
  await expect(end()).toHaveAccessibleName('Curve point 2 of 2: time 1.00, value 0.89');
  // One Ctrl+Z undoes one key.
  await page.keyboard.press('Control+z');
  await expect(end()).toHaveAccessibleName('Curve point 2 of 2: time 1.00, value 0.90');
});

test('two nodes connected without dragging: an output’s Connect… lists the inputs it may feed; one undo step', async ({ page }) => {
  await open(page);
  await page.getByRole('button', { name: 'Scene ▾' }).focus();
  await page.keyboard.press('Enter');
  await page.getByRole('menuitem', { name: /Duck dash/ }).focus();
  await page.keyboard.press('Enter');
  await page.getByRole('button', { name: /^Anticipation », Duck/ }).focus();
  await page.keyboard.press('Enter');
  await page.getByRole('button', { name: 'Node graph' }).focus();
  await page.keyboard.press('Enter');
  const graph = page.getByRole('region', { name: 'Node graph' });
  const header = graph.locator('.cluster-header[data-track-id="duck-anticipation"]');
  await header.getByRole('button', { name: '+ Action node' }).focus();
  await page.keyboard.press('Enter');
  await header.getByRole('menuitem', { name: 'Rotate' }).focus();
  await page.keyboard.press('Enter');
  const node = (kind: string, action?: string) => graph.locator(`.react-flow__node[data-id^="duck-anticipation|"]`).filter({ has: page.locator(`[data-node-kind="${kind}"]${action ? `[data-action="${action}"]` : ''}`) });
  const rotate = node('action', 'rotate');
  await expect(rotate).toContainText('Not running');

  // Rotate's action output → the Effect (it replaces Bend's edge), then the Animation's progress → Rotate.
  await rotate.getByRole('button', { name: 'Connect action…' }).focus();
  await page.keyboard.press('Enter');
  await rotate.getByRole('menuitem', { name: 'Anticipation Effect · action' }).focus();
  await page.keyboard.press('Enter');
  await expect(node('effect')).toContainText('Incomplete: no Animation node is connected to the Action node');
  const animation = node('animation');
  await animation.getByRole('button', { name: 'Connect progress…' }).focus();
  await page.keyboard.press('Enter');
  // Only the inputs it may feed: not the Effect's action input, nor Bend's progress, which it feeds already.
  await expect(animation.getByRole('menuitem')).toHaveText(['Rotate Action · progress']);
  await animation.getByRole('menuitem', { name: 'Rotate Action · progress' }).focus();
  await page.keyboard.press('Enter');
  await expect(node('effect')).not.toContainText('Incomplete');
  await expect(page.getByRole('complementary', { name: 'Inspector' }).getByText('Anticipation (Rotate) parameters')).toBeVisible();
  // One Ctrl+Z undoes the last connection: incomplete again.
  await page.keyboard.press('Control+z');
  await expect(node('effect')).toContainText('Incomplete');
});

test('a node in the node graph moves with the arrow keys, and the move is stored and undone', async ({ page }) => {
  await open(page);
  await page.getByRole('button', { name: /^Bend », Fish/ }).first().focus();
  await page.keyboard.press('Enter');
  await page.getByRole('button', { name: 'Node graph' }).focus();
  await page.keyboard.press('Enter');
  const graph = page.getByRole('region', { name: 'Node graph' });
  const action = graph.locator('.react-flow__node').filter({ has: page.locator('[data-node-kind="action"]') }).first();
  await expect(action).toBeVisible();
  await action.focus();
  await page.keyboard.press('Enter'); // selects the focused node
  const x = async () => (await action.boundingBox())!.x;
  const before = await x();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect.poll(x).toBeGreaterThan(before + 5);
  await page.keyboard.press('Control+z');
  await expect(page.getByText('Undo: move node')).toBeVisible();
  await page.keyboard.press('Control+z');
  await expect.poll(async () => Math.abs((await x()) - before)).toBeLessThan(1);
});
