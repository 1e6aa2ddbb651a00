import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { captureFrame, changedRegion, findColour, midlineSag, openApp, openFile, setTime, topCentreX, waitForColour } from './canvas';
import { trailBehindDuck } from './trail-probe';

// The principle presets as a person meets them: in the library, on the bundled demos, and in the
// inspector; each checked on the canvas.

const ratio = (blob: { minX: number; maxX: number; minY: number; maxY: number }) => (blob.maxX - blob.minX) / (blob.maxY - blob.minY);

test('the demo ball squashes at a floor contact and stretches as it falls; muting the track undoes both', async ({ page }) => {
  await openApp(page);
  for (const label of ['Squash & Stretch', 'Follow Through', 'Arc', 'Anticipation']) {
    await expect(page.getByRole('complementary', { name: 'Preset library' }).getByText(label, { exact: true }).first()).toBeVisible();
  }
  await setTime(page, 23 / 30); // the first contact (paper Figure 2g)
  const squashed = await findColour(page, 'red');
  await setTime(page, 0.6); // falling, stretched along Y
  const stretched = await findColour(page, 'red');

  await page.getByRole('button', { name: 'Mute Squash & Stretch track of Ball' }).click();
  await setTime(page, 23 / 30);
  const plain = await findColour(page, 'red');
  await setTime(page, 0.6);
  const plainFalling = await findColour(page, 'red');

  expect(ratio(squashed) / ratio(plain)).toBeGreaterThan(1.4); // wider than tall
  expect(ratio(stretched) / ratio(plainFalling)).toBeLessThan(0.9); // taller than wide
});

test('squash clips pause the motion path: the ball stays put across a squash, and the curve plot shows it', async ({ page }) => {
  await openApp(page);
  await setTime(page, 22 / 30);
  const early = await findColour(page, 'red');
  await setTime(page, 25 / 30);
  const late = await findColour(page, 'red');
  // The squash clip runs 0.693–0.853 s: the ball's centre does not travel across it.
  expect(Math.abs((early.minX + early.maxX) / 2 - (late.minX + late.maxX) / 2)).toBeLessThan(3);

  await page.getByRole('button', { name: 'Motion Path »' }).first().click();
  await expect(page.getByRole('heading', { name: 'Motion Path — Ball' })).toBeVisible();
  // The ball's motion path curve has a flat segment (two points of one value) per contact.
  const path = await page.getByTestId('curve-path').getAttribute('d');
  const ys = path!.split(/[ML]/).filter(Boolean).map((pair) => Number(pair.trim().split(' ')[1]));
  let flatRuns = 0;
  for (let i = 2; i < ys.length; i++) if (ys[i] === ys[i - 1] && ys[i - 1] === ys[i - 2] && ys[i - 2] !== ys[i - 3]) flatRuns++;
  expect(flatRuns).toBeGreaterThanOrEqual(3);
});

test('the duck demo: anticipation bends it back before the dash, follow through makes it lag while it moves', async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: /Duck dash/ }).click();
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Duck dash (paper Figure 2 a–d)');
  await setTime(page, 0);
  await waitForColour(page, 'yellow'); // the duck's model loads when the scene first needs it
  const rest = await findColour(page, 'yellow');
  await setTime(page, 1.1); // anticipation held, before the dash
  const pulled = await findColour(page, 'yellow');
  await setTime(page, 1.6); // dashing
  const dashing = await findColour(page, 'yellow');
  // Bent backwards (towards −X, screen left) from its bottom: the duck's mass shifts left, its feet stay.
  expect(pulled.x).toBeLessThan(rest.x - 2);
  expect(Math.abs(pulled.maxY - rest.maxY)).toBeLessThan(3);
  expect(dashing.minX).toBeGreaterThan(rest.minX + 20); // it has left
});

test('anticipation’s Action switches to Scale in the inspector; its clip keeps its timing and the duck crouches', async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: /Duck dash/ }).click();
  await page.getByRole('button', { name: 'Anticipation »' }).click();
  const inspector = page.getByRole('complementary', { name: 'Inspector' });
  await expect(inspector.getByText('Anticipation parameters')).toBeVisible();
  await inspector.getByLabel('Action', { exact: true }).selectOption({ label: 'Scale' });
  await expect(inspector.getByText('Anticipation (Scale) parameters')).toBeVisible();
  await expect(inspector.getByLabel('Start', { exact: true })).toHaveValue('0.2');
  await expect(inspector.getByLabel('Duration', { exact: true })).toHaveValue('1.1');
  await expect(inspector.getByLabel('End Scale Y')).toHaveValue('0.75');

  await setTime(page, 0);
  await waitForColour(page, 'yellow');
  const rest = await findColour(page, 'yellow');
  await setTime(page, 1.1);
  // Crouched: lower and wider, its feet where they were.
  const crouched = await findColour(page, 'yellow');
  expect(crouched.maxY - crouched.minY).toBeLessThan(0.85 * (rest.maxY - rest.minY));
  expect(crouched.maxX - crouched.minX).toBeGreaterThan(1.05 * (rest.maxX - rest.minX));
  expect(Math.abs(crouched.maxY - rest.maxY)).toBeLessThan(4);

  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(inspector.getByText('Anticipation parameters')).toBeVisible();
});

test('an arc clip with no motion path under it is drawn inactive, and the inspector says why', async ({ page }) => {
  await openApp(page);
  const scene = {
    format: 'sway-scene', version: 1, name: 'Lonely arc',
    objects: [{ id: 'fish', name: 'Fish', model: 'fish', position: [0, 1, 0], color: '#3d8fd6' }],
    tracks: [{ id: 'a', target: { kind: 'object', id: 'fish' }, stylization: 'arc', clips: [{ id: 'a1', start: 0, duration: 1, params: {} }] }],
  };
  await openFile(page, 'lonely.json', JSON.stringify(scene));
  const clip = page.getByRole('button', { name: 'Arc »' });
  await expect(clip).toHaveClass(/inactive/);
  await clip.click();
  await expect(page.getByRole('note')).toContainText('No motion path clip of this object runs during this clip');
});

async function openDuckDemo(page: Page): Promise<void> {
  await openApp(page);
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  await page.getByRole('menuitem', { name: /Duck dash/ }).first().click();
  await setTime(page, 0);
  await waitForColour(page, 'yellow');
}

test('staging: the duck’s trail adds pixels behind it as it dashes, none ahead; muting the track takes it away', async ({ page }) => {
  await openDuckDemo(page);
  await setTime(page, 1.8); // mid-dash, moving +X (screen right)
  await captureFrame(page, 'trailed');
  await page.getByRole('button', { name: 'Mute Staging track of Duck' }).click();
  await setTime(page, 1.8);
  await captureFrame(page, 'plain');
  const duck = await findColour(page, 'yellow');
  const width = duck.maxX - duck.minX;
  const behind = (await changedRegion(page, 'plain', 'trailed', duck.minX - 2 * width, duck.minX)).count;
  const ahead = (await changedRegion(page, 'plain', 'trailed', duck.maxX + 2, duck.maxX + 2 * width)).count;
  expect(behind).toBeGreaterThan(1500);
  expect(ahead).toBeLessThan(behind / 20);
});

test('staging: Trail Color and Trail Transparency set in the inspector change the trail on the canvas', async ({ page }) => {
  await openDuckDemo(page);
  const behind = await trailBehindDuck(page, 1.8);
  await page.getByRole('button', { name: 'Staging »' }).click();
  const inspector = page.getByRole('complementary', { name: 'Inspector' });
  const orange = await behind();
  expect(orange.r - orange.g).toBeGreaterThan(20);

  await inspector.getByLabel('Trail Color').fill('#00c040');
  const green = await behind();
  expect(green.count).toBeGreaterThan(1000);
  expect(green.g - green.r).toBeGreaterThan(20);

  const transparency = inspector.getByLabel('Trail Transparency', { exact: true });
  await transparency.fill('1');
  await transparency.press('Enter');
  expect((await behind()).count).toBeLessThan(50); // fully transparent: no trail to see
});

test('staging: the trail deforms with the lattice — under a squashing Scale clip it is as flat as the ball', async ({ page }) => {
  await openApp(page);
  const scene = {
    format: 'sway-scene', version: 1, name: 'Flat trail', settings: { fps: 30, duration: 2 },
    objects: [{ id: 'ball', name: 'Ball', model: 'ball', position: [-3, 1.5, 0], color: '#e8412c' }],
    paths: [{ id: 'p', name: 'Line', points: [[-3, 1.5, 0], [3, 1.5, 0]], smoothness: 0 }],
    tracks: [
      { id: 'm', target: { kind: 'object', id: 'ball' }, stylization: 'motionPath', clips: [{ id: 'm1', start: 0, duration: 2, params: { pathId: 'p' } }] },
      { id: 's', target: { kind: 'object', id: 'ball' }, stylization: 'staging', clips: [{ id: 's1', start: 0, duration: 2, params: { stagingFactor: 1.5, trailTransparency: 0.2 } }] },
      { id: 'f', target: { kind: 'object', id: 'ball' }, stylization: 'scale', clips: [{ id: 'f1', start: 0, duration: 2, params: { startScale: [1, 0.35, 1], endScale: [1, 0.35, 1] } }] },
    ],
  };
  await openFile(page, 'flat-trail.json', JSON.stringify(scene));
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Flat trail');
  const trailExtent = async () => {
    await setTime(page, 1);
    await captureFrame(page, 'trailed');
    await page.getByRole('button', { name: 'Mute Staging track of Ball' }).click();
    await setTime(page, 1);
    await captureFrame(page, 'plain');
    await page.getByRole('button', { name: 'Mute Staging track of Ball' }).click(); // a toggle: back on
    const ball = await findColour(page, 'red');
    const region = await changedRegion(page, 'plain', 'trailed', ball.minX - 3 * (ball.maxX - ball.minX), ball.minX);
    return { height: region.maxY - region.minY, count: region.count };
  };
  const flat = await trailExtent();
  await page.getByRole('button', { name: 'Mute Scale track of Ball' }).click();
  const round = await trailExtent();
  expect(flat.count).toBeGreaterThan(500);
  expect(flat.height).toBeLessThan(0.6 * round.height);
});

test('a staging clip with no motion path under it is drawn inactive, and the inspector says why', async ({ page }) => {
  await openApp(page);
  const scene = {
    format: 'sway-scene', version: 1, name: 'Lonely trail',
    objects: [{ id: 'duck', name: 'Duck', model: 'duck', position: [0, 0.43, 0], color: '#f2c230' }],
    tracks: [{ id: 's', target: { kind: 'object', id: 'duck' }, stylization: 'staging', clips: [{ id: 's1', start: 0, duration: 1, params: {} }] }],
  };
  await openFile(page, 'lonely-trail.json', JSON.stringify(scene));
  const clip = page.getByRole('button', { name: 'Staging »' });
  await expect(clip).toHaveClass(/inactive/);
  await clip.click();
  await expect(page.getByRole('note')).toContainText('No motion path clip of this object runs during this clip');
  const inspector = page.getByRole('complementary', { name: 'Inspector' });
  await expect(inspector.getByLabel('Staging Factor', { exact: true })).toHaveValue('1');
  await expect(inspector.getByLabel('Trail Color')).toHaveValue('#ff6a3d');
  await expect(inspector.getByLabel('Trail Texture')).toHaveValue('none');
});

test('follow through: while the duck dashes right its top lags to the left; muting the track straightens it', async ({ page }) => {
  await openDuckDemo(page);
  await page.getByRole('button', { name: 'Mute Staging track of Duck' }).click();
  await setTime(page, 1.8);
  const bent = await topCentreX(page, 'yellow');
  const bentBody = await findColour(page, 'yellow');
  await page.getByRole('button', { name: 'Mute Follow Through track of Duck' }).click();
  await setTime(page, 1.8);
  const upright = await topCentreX(page, 'yellow');
  const uprightBody = await findColour(page, 'yellow');
  expect(bent).toBeLessThan(upright - 15); // against the motion
  expect(Math.abs(bentBody.maxY - uprightBody.maxY)).toBeLessThan(4); // bent from its bottom: the feet stay
});

test('arc: the fish bends along the valley it swims through; muting the track leaves it straight', async ({ page }) => {
  await openApp(page);
  await openFile(page, 'arc-fish.sway.json', readFileSync(new URL('./fixtures/arc-fish.json', import.meta.url), 'utf8'));
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Arc fish');
  await setTime(page, 1.5); // at the bottom of the valley, the path curving up at both ends
  await waitForColour(page, 'blue');
  const curved = await midlineSag(page, 'blue');
  await captureFrame(page, 'curved');
  await page.getByRole('button', { name: 'Mute Arc track of Fish' }).click();
  await setTime(page, 1.5);
  const straight = await midlineSag(page, 'blue');
  await captureFrame(page, 'straight');
  const fish = await findColour(page, 'blue');
  // Bent like a U: its middle sits lower than its ends, relative to the straight fish.
  expect(curved - straight).toBeGreaterThan(4);
  expect((await changedRegion(page, 'straight', 'curved', fish.minX - 20, fish.maxX + 20)).count).toBeGreaterThan(800);
});
