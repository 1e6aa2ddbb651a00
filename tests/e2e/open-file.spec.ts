import { expect, test } from '@playwright/test';
import { findColour, nextFrames, openApp, openFile, setTime, waitForColour } from './canvas';
import demo from '../../src/io/demo-scene.json' with { type: 'json' };

test('a file with a broken clip loads the rest, names what was dropped, and undo brings the old scene back', async ({ page }) => {
  await openApp(page);
  await setTime(page, 1);
  const before = await findColour(page, 'red');

  const broken = structuredClone(demo) as Record<string, any>;
  broken.name = 'Broken';
  broken.tracks[0].clips[0].duration = -3; // the ball's motion path clip
  await openFile(page, 'broken.json', JSON.stringify(broken));
  const report = page.getByRole('status').filter({ hasText: 'Opened' });
  await expect(report).toContainText('Opened “broken.json” with 1 repair.');
  await expect(report).toContainText('tracks[0].clips[0].duration: expected a number ≥ 0.001, got -3; dropped clip "ball-path-1"');
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Broken');
  // Without its motion path the ball stays where it stands: far from where the demo had it at 1 s.
  const withoutPath = await findColour(page, 'red');
  expect(Math.abs(withoutPath.x - before.x)).toBeGreaterThan(20);

  // A partial load is one undo step.
  await page.getByRole('button', { name: 'Dismiss' }).click();
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);
  await setTime(page, 1);
  const back = await findColour(page, 'red');
  expect(Math.abs(back.x - before.x)).toBeLessThan(2);
});

test('text that is not a scene is refused whole and leaves the scene untouched', async ({ page }) => {
  await openApp(page);
  await openFile(page, 'notes.json', '{"format": "sway-scene", "version": 1, "objects": [ oops');
  await expect(page.getByRole('alert')).toContainText('Could not open “notes.json”. Your scene was not changed.');
  await expect(page.getByRole('alert')).toContainText('is not valid JSON');
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);
  await page.getByRole('button', { name: 'Dismiss' }).click();
  await expect(page.getByRole('alert')).toHaveCount(0);
});

test('a valid file replaces the scene, and undo brings the old one back', async ({ page }) => {
  await openApp(page);
  const moved = structuredClone(demo) as Record<string, any>;
  moved.name = 'Ball only';
  moved.objects = moved.objects.filter((o: { id: string }) => o.id !== 'fish');
  moved.tracks = moved.tracks.filter((t: { target: { id: string } }) => t.target.id !== 'fish');
  await openFile(page, 'ball-only.json', JSON.stringify(moved));
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Ball only/);
  await expect(page.getByRole('complementary', { name: 'Objects' }).getByRole('button', { name: /^Fish/ })).toHaveCount(0);

  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue(/Bouncing ball/);
  await expect(page.getByRole('complementary', { name: 'Objects' }).getByRole('button', { name: /^Fish/ })).toHaveCount(1);
});

test('a huge file is refused before it is read; objects with an unknown model or a wrong type are dropped by path', async ({ page }) => {
  await openApp(page);
  await openFile(page, 'huge.json', ' '.repeat(9 * 1024 * 1024));
  await expect(page.getByRole('alert')).toContainText('(file): is 9.0 MB, more than the 8 MB a scene may be');
  await page.getByRole('button', { name: 'Dismiss' }).click();

  const bad = structuredClone(demo) as Record<string, any>;
  bad.objects[1].model = 'teapot';
  bad.objects[2].position = [0, 'high', 0];
  await openFile(page, 'bad-objects.json', JSON.stringify(bad));
  const report = page.getByRole('status').filter({ hasText: 'Opened' });
  await expect(report).toContainText('objects[1].model: expected "ball" or "duck" or "fish" or "floor" or "box" or "cylinder" or "cone" or "torus" or "capsule" or "custom", got "teapot"; dropped object "ball"');
  await expect(report).toContainText('objects[2].position[1]: expected a number, got "high"; dropped object "fish"');
  await expect(report).toContainText('tracks[0].target.id: no object "ball" in this scene; dropped track "ball-path"');
  const objects = page.getByRole('complementary', { name: 'Objects' });
  await expect(objects.getByRole('button', { name: /^Floor/ })).toHaveCount(1);
  await expect(objects.getByRole('button', { name: /^(Ball|Fish)/ })).toHaveCount(0);
});

test('a file with 2,000 repairs lists the first 20, counts the rest, and Dismiss is in reach without scrolling', async ({ page }) => {
  await openApp(page);
  const clips = Array.from({ length: 2000 }, (_, i) => ({ id: `c${i}`, start: i * 0.5, duration: 0.4, params: { bendFactor: 50 } }));
  const scene = {
    format: 'sway-scene', version: 1, name: 'Many repairs', settings: { fps: 30, duration: 1000 },
    objects: [{ id: 'duck', name: 'Duck', model: 'duck' }],
    tracks: [{ id: 't', target: { kind: 'object', id: 'duck' }, stylization: 'bend', clips }],
  };
  await openFile(page, 'many.json', JSON.stringify(scene));
  const report = page.getByRole('status').filter({ hasText: 'Opened' });
  await expect(report).toContainText('Opened “many.json” with 2000 repairs.');
  await expect(report.locator('li')).toHaveCount(20);
  await expect(report).toContainText('… and 1980 more');
  const dismiss = report.getByRole('button', { name: 'Dismiss' });
  await expect(dismiss).toBeInViewport();
  await dismiss.click();
  await expect(report).toHaveCount(0);
});

test('a scene at the clip limit opens, and Play answers within a second', async ({ page }) => {
  await openApp(page);
  const tracks = Array.from({ length: 8 }, (_, t) => ({
    id: `t${t}`, target: { kind: 'object', id: 'duck' }, stylization: 'bend',
    clips: Array.from({ length: 2000 }, (_, c) => ({ id: `c${t}-${c}`, start: c * 0.5, duration: 0.4, params: { bendFactor: 0.3 } })),
  }));
  const scene = { format: 'sway-scene', version: 1, name: 'At the limit', settings: { fps: 30, duration: 1000 }, objects: [{ id: 'duck', name: 'Duck', model: 'duck' }], tracks };
  await openFile(page, 'limit.json', JSON.stringify(scene));
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('At the limit', { timeout: 30_000 });
  // The timeline draws the clips near the view, not all 16,000.
  const drawn = await page.locator('[data-clip-id]').count();
  expect(drawn).toBeGreaterThan(10);
  expect(drawn).toBeLessThan(2000);
  await nextFrames(page, 3);
  const readout = page.getByRole('status', { name: 'Current time' });
  const before = await readout.textContent();
  await page.getByRole('button', { name: 'Play' }).click();
  await expect(readout).not.toHaveText(before ?? '', { timeout: 1000 });
  await page.getByRole('button', { name: 'Pause' }).click();
});

test('a scene of other models opens on the shader programs the viewport already has', async ({ page }) => {
  // Compiling a program is the slowest part of a first frame on a software renderer: every object
  // shares the FFD programs, and the shadow pass's program is the same before and after an open.
  await page.addInitScript(() => ((window as { __swayShaderPrograms?: number }).__swayShaderPrograms = 0));
  await openApp(page);
  await nextFrames(page, 3);
  const programs = () => page.evaluate(() => (window as { __swayShaderPrograms?: number }).__swayShaderPrograms);
  const before = await programs();
  expect(before).toBeGreaterThan(0);
  const ducks = {
    format: 'sway-scene', version: 1, name: 'Ducks and a ring', settings: { fps: 30, duration: 4 },
    objects: [
      { id: 'duck-1', name: 'Duck', model: 'duck', color: '#e8412c', position: [0, 0.5, 0] },
      { id: 'ring-1', name: 'Ring', model: 'torus', color: '#3d8fd6', position: [2, 0.5, 0] },
    ],
    tracks: [{ id: 'bend-1', target: { kind: 'object', id: 'duck-1' }, stylization: 'bend', clips: [{ id: 'b1', start: 0, duration: 2, params: { bendFactor: 0.4 } }] }],
  };
  await openFile(page, 'ducks.json', JSON.stringify(ducks));
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Ducks and a ring');
  // Drawn: the red duck and the blue ring, shadows and all, with no program compiled for them.
  await waitForColour(page, 'red');
  await waitForColour(page, 'blue');
  await setTime(page, 1);
  expect(await programs()).toBe(before);
});
