// Issue 21: the paper's Figure-2 targets built from Scene ▾ → New scene with the real UI, as a
// newcomer would, counting the operations each takes. An operation is a drag, a click that
// changes something, or a field edit; opening a menu or a list is part of choosing from it.
// Each test prints `walkthrough <target>: N operations` and checks the result on the canvas.
import { expect, test, type Locator, type Page } from '@playwright/test';
import { findColour, laneGeometry, midlineSag, nextFrames, openApp, setTime, waitForColour } from './canvas';
import { trailBehindDuck } from './trail-probe';

/** Counts what a person does. */
class Operations {
  count = 0;
  constructor(private readonly page: Page) {}

  async click(locator: Locator): Promise<void> {
    await locator.click();
    this.count++;
  }

  /** Chooses a menu item: opening the menu and choosing is one operation. */
  async choose(menuButton: Locator, item: Locator): Promise<void> {
    await menuButton.click();
    await item.click();
    this.count++;
  }

  async select(field: Locator, label: string): Promise<void> {
    await field.selectOption({ label });
    this.count++;
  }

  async type(field: Locator, value: string): Promise<void> {
    await field.fill(value);
    await field.press('Enter');
    this.count++;
  }

  /** Drags from the middle of `from` to (x, y); `before` runs there, before the release. */
  async drag(from: Locator, to: { x: number; y: number }, before?: () => Promise<void>): Promise<void> {
    const box = (await from.boundingBox())!;
    await this.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await this.page.mouse.down();
    await this.page.mouse.move(to.x, to.y, { steps: 12 });
    await before?.();
    await this.page.mouse.up();
    this.count++;
  }
}

const objects = (page: Page) => page.getByRole('complementary', { name: 'Objects' });
const inspector = (page: Page) => page.getByRole('complementary', { name: 'Inspector' });
const rowOf = (page: Page, name: string) => page.locator('.object-row', { has: page.locator('.row-name', { hasText: new RegExp(`^${name}$`) }) });
/** An object's rows: its own and its tracks'. */
const groupOf = (page: Page, name: string) => page.locator('.tl-group.object-group', { has: page.locator('.row-name', { hasText: new RegExp(`^${name}$`) }) });
const preset = (page: Page, label: string) => page.getByRole('button', { name: new RegExp(`^${label}:`) });

async function newScene(page: Page): Promise<void> {
  await openApp(page);
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: /^New scene/ }).click();
  await expect(page.getByRole('button', { name: /^Floor/ })).toBeVisible();
}

/** Where on a row's lane a time is. */
async function onRow(page: Page, name: string, seconds: number): Promise<{ x: number; y: number }> {
  const { left, zoom } = await laneGeometry(page);
  const row = (await rowOf(page, name).boundingBox())!;
  return { x: left + seconds * zoom, y: row.y + row.height / 2 };
}

/** Contact times of an object's markers, from their names ("Contact with Floor at 0.77 s"). */
async function contactTimes(page: Page, name: string): Promise<number[]> {
  const labels = await rowOf(page, name).getByRole('button', { name: /^Contact with/ }).evaluateAll((buttons) => buttons.map((b) => b.getAttribute('aria-label') ?? ''));
  return labels.map((label) => Number(label.match(/at (\d+\.\d+) s/)![1]));
}

const aspect = (blob: { minX: number; maxX: number; minY: number; maxY: number }) => (blob.maxX - blob.minX) / (blob.maxY - blob.minY);

test('ball: falls, squashes on landing, stretches on the rebound, bounces twice more, lower each time', async ({ page }) => {
  await newScene(page);
  const ops = new Operations(page);
  await ops.choose(objects(page).getByRole('button', { name: 'Add ▾' }), page.getByRole('menuitem', { name: 'Ball', exact: true }));
  await waitForColour(page, 'red');
  await ops.drag(preset(page, 'Motion Path'), await onRow(page, 'Ball', 0));
  await ops.select(inspector(page).getByLabel('New Path Shape', { exact: true }), 'Bounce');
  await ops.click(inspector(page).getByRole('button', { name: 'Create path' }));
  await expect(inspector(page).getByLabel('Easing', { exact: true })).toHaveValue('physical');
  // It leaves the floor where it stands, and lands three times.
  await expect(rowOf(page, 'Ball').getByRole('button', { name: /^Contact with Floor/ })).toHaveCount(4);
  await ops.choose(page.getByRole('button', { name: 'Add clip to Ball' }), page.getByRole('menuitem', { name: /^Add squash at every contact/ }));
  console.log(`walkthrough ball: ${ops.count} operations`);
  expect(ops.count).toBeLessThanOrEqual(12);

  await expect(page.locator('.tl-status')).toHaveText(/Added a squash at 4 contacts/);
  const [launch, ...contacts] = await contactTimes(page, 'Ball');
  expect(launch).toBe(0);
  expect(contacts).toHaveLength(3);
  // Lower each time: each hop is shorter than the one before (a hop of height h lasts 2√(2h/g)).
  const hops = [contacts[0]!, contacts[1]! - contacts[0]!, contacts[2]! - contacts[1]!];
  expect(hops[1]).toBeLessThan(hops[0]!);
  expect(hops[2]).toBeLessThan(hops[1]!);
  // Round in the air: at the top of the first hop (a stretch never starts before a top).
  await setTime(page, Math.round((contacts[0]! / 2) * 30) / 30);
  const apex = await findColour(page, 'red');
  const restAspect = aspect(apex);
  // Round: nothing red beside it (the gizmo, whose X arrow is red, hides while the path moves the ball).
  expect(restAspect).toBeGreaterThan(0.8);
  expect(restAspect).toBeLessThan(1.25);
  // Squashed at each contact: wider than tall, at the middle of each squash clip.
  const squashes = await groupOf(page, 'Ball').getByRole('button', { name: 'Squash »' }).evaluateAll((clips) => clips.map((c) => c.getAttribute('title') ?? ''));
  expect(squashes).toHaveLength(4);
  for (const title of squashes) {
    const [from, to] = title.match(/(\d+\.\d+)–(\d+\.\d+) s/)!.slice(1).map(Number);
    await setTime(page, Math.round(((from! + to!) / 2) * 30) / 30);
    expect(aspect(await findColour(page, 'red')), `squash ${title}`).toBeGreaterThan(1.15 * restAspect);
  }
  // Stretched on the rebound, a few frames after the first landing: taller than wide.
  await setTime(page, (Math.round(contacts[0]! * 30) + 6) / 30);
  expect(aspect(await findColour(page, 'red'))).toBeLessThan(0.9 * restAspect);
  // Round again at the top of the second hop, lower than the first's.
  await setTime(page, Math.round(((contacts[0]! + contacts[1]!) / 2) * 30) / 30);
  const top = await findColour(page, 'red');
  expect(Math.abs(aspect(top) / restAspect - 1)).toBeLessThan(0.1);
  expect(top.minY).toBeGreaterThan(apex.minY + 10);
});

test('fish: swims a curved path, turned and bent along it', async ({ page }) => {
  await newScene(page);
  const ops = new Operations(page);
  await ops.choose(objects(page).getByRole('button', { name: 'Add ▾' }), page.getByRole('menuitem', { name: 'Fish', exact: true }));
  await waitForColour(page, 'blue');
  await ops.drag(preset(page, 'Motion Path'), await onRow(page, 'Fish', 0));
  await ops.click(inspector(page).getByLabel('Is Rotate To Path', { exact: true }));
  await ops.drag(preset(page, 'Arc'), await onRow(page, 'Fish', 1));
  console.log(`walkthrough fish: ${ops.count} operations`);
  expect(ops.count).toBeLessThanOrEqual(8);

  // The arc took the motion path clip's span.
  await expect(groupOf(page, 'Fish').getByRole('button', { name: 'Arc »' })).toHaveAttribute('title', /0\.00–4\.00 s/);
  // Along its path: over the hump from left to right, highest in the middle.
  const positions = [];
  for (const t of [0.5, 2, 3.5]) {
    await setTime(page, t);
    positions.push(await findColour(page, 'blue'));
  }
  expect(positions[1]!.x).toBeGreaterThan(positions[0]!.x + 40);
  expect(positions[2]!.x).toBeGreaterThan(positions[1]!.x + 40);
  expect(positions[1]!.y).toBeLessThan(Math.min(positions[0]!.y, positions[2]!.y) - 10);
  // Turned along it: climbing at the start, its nose (right end) is higher than its tail.
  await setTime(page, 0.5);
  const climbing = await noseAboveTail(page);
  expect(climbing).toBeGreaterThan(3);
  // Bent along it: at the top of the hump its body curves like the path (∩: the middle above the ends), and not without the arc.
  await setTime(page, 2);
  const bent = await midlineSag(page, 'blue');
  await page.getByRole('button', { name: 'Mute Arc track of Fish' }).click();
  await nextFrames(page, 3);
  const straight = await midlineSag(page, 'blue');
  expect(bent).toBeLessThan(straight - 2);
});

/** How much higher (in CSS px) the right fifth of the blue blob sits than its left fifth. */
async function noseAboveTail(page: Page): Promise<number> {
  const blob = await findColour(page, 'blue');
  return page.evaluate((blob) => {
    const { data, width, height, scale } = window.__swayPixels!.viewport();
    const band = (from: number, to: number) => {
      let n = 0, sum = 0;
      for (let x = Math.round((blob.minX + from * (blob.maxX - blob.minX)) * scale); x < (blob.minX + to * (blob.maxX - blob.minX)) * scale; x++) {
        for (let y = 0; y < height; y++) {
          const i = 4 * (y * width + x);
          if (window.__swayPixels!.matches('blue', data[i]!, data[i + 1]!, data[i + 2]!)) { n++; sum += y; }
        }
      }
      return sum / n / scale;
    };
    return band(0, 0.2) - band(0.8, 1);
  }, blob);
}

test('duck dash: anticipates, dashes, follows through, leaves a trail', async ({ page }) => {
  await newScene(page);
  const ops = new Operations(page);
  await ops.choose(objects(page).getByRole('button', { name: 'Add ▾' }), page.getByRole('menuitem', { name: 'Duck', exact: true }));
  await waitForColour(page, 'yellow');
  await ops.drag(preset(page, 'Anticipation'), await onRow(page, 'Duck', 0));
  await ops.drag(preset(page, 'Motion Path'), await onRow(page, 'Duck', 1));
  await ops.select(inspector(page).getByLabel('Easing', { exact: true }), 'Slow-out');
  await ops.type(inspector(page).getByLabel('Start Speed', { exact: true }), '4');
  // While it is dragged, a ghost clip shows where it will land: over the motion path clip.
  await ops.drag(preset(page, 'Follow Through'), await onRow(page, 'Duck', 2), () => expect(page.getByTestId('drop-preview')).toHaveText('Follow Through 1.00 s–4.00 s'));
  await expect(page.getByTestId('drop-preview')).toHaveCount(0);
  await ops.drag(preset(page, 'Staging'), await onRow(page, 'Duck', 2));
  console.log(`walkthrough dash: ${ops.count} operations`);
  expect(ops.count).toBeLessThanOrEqual(10);

  const row = groupOf(page, 'Duck');
  await expect(row.getByRole('button', { name: 'Anticipation »' })).toHaveAttribute('title', /0\.00–1\.00 s/);
  await expect(row.getByRole('button', { name: 'Motion Path »' })).toHaveAttribute('title', /1\.00–4\.00 s/);
  await expect(row.getByRole('button', { name: 'Follow Through »' })).toHaveAttribute('title', /1\.00–4\.00 s/);
  await expect(row.getByRole('button', { name: 'Staging »' })).toHaveAttribute('title', /1\.00–4\.00 s/);
  // Anticipates: at 0.8 s it leans back (its top behind its base), still where it stands.
  await setTime(page, 0);
  const still = await findColour(page, 'yellow');
  await setTime(page, 0.8);
  const wound = await findColour(page, 'yellow');
  expect(Math.abs(wound.maxY - still.maxY)).toBeLessThan(3);
  // Dashes: fast from the start (Slow-out with a high Start Speed), more than a third of the way by 1.5 s.
  await setTime(page, 1.5);
  const early = await findColour(page, 'yellow');
  await setTime(page, 4);
  const end = await findColour(page, 'yellow');
  expect(early.x - still.x).toBeGreaterThan((end.x - still.x) / 3);
  // Leaves a trail behind it.
  const trail = await trailBehindDuck(page, 1.6);
  expect((await trail()).count).toBeGreaterThan(150);
});
