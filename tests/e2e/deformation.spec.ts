import { expect, test, type Page } from '@playwright/test';
import { findColour, openApp, openFile, setTime } from './canvas';

// A ball resting on the floor, stretched to twice its height from its bottom by a Scale clip:
// the stretch goes through the lattice uniforms and the vertex shader, not the object transform.
const stretchScene = {
  format: 'sway-scene',
  version: 1,
  name: 'Stretch',
  settings: { fps: 30, duration: 2 },
  objects: [
    { id: 'floor', name: 'Floor', model: 'floor', color: '#d9d4c7' },
    { id: 'ball', name: 'Ball', model: 'ball', position: [0, 0.5, 0], color: '#e8412c' },
  ],
  tracks: [
    {
      id: 'stretch',
      target: { kind: 'object', id: 'ball' },
      stylization: 'scale',
      clips: [{ id: 'c1', start: 0, duration: 1, params: { startScale: [1, 1, 1], endScale: [1, 2, 1], scaleCenter: 'bottomCenter' } }],
    },
  ],
};

test('a scale clip deforms the ball on screen through the lattice, keeping its bottom on the floor', async ({ page }) => {
  await openApp(page);
  await openFile(page, 'stretch.json', JSON.stringify(stretchScene));
  await expect(page.getByRole('textbox', { name: 'Scene name' })).toHaveValue('Stretch');

  await setTime(page, 0);
  const rest = await findColour(page, 'red');
  await setTime(page, 1.5);
  const stretched = await findColour(page, 'red');

  const restHeight = rest.maxY - rest.minY;
  const stretchedHeight = stretched.maxY - stretched.minY;
  // Perspective makes it not exactly 2×, but clearly taller, and grown upwards from the bottom.
  expect(stretchedHeight / restHeight).toBeGreaterThan(1.7);
  expect(Math.abs(stretched.maxY - rest.maxY)).toBeLessThan(restHeight * 0.15);
  expect(stretched.count).toBeGreaterThan(rest.count * 1.5);
});

/** The lattice cage's amber pixels: how many, and how tall the cage is drawn. */
async function amberPixels(page: Page) {
  const cage = await findColour(page, 'amber');
  return { count: cage.count, height: cage.maxY - cage.minY };
}

test('the selected object shows its 4×4×4 lattice, which follows the deformation', async ({ page }) => {
  await openApp(page);
  await openFile(page, 'stretch.json', JSON.stringify(stretchScene));
  await setTime(page, 0);
  expect((await amberPixels(page)).count).toBe(0);
  await page.getByRole('complementary', { name: 'Objects' }).getByRole('button', { name: /^Ball/ }).click();
  await setTime(page, 0);
  const rest = await amberPixels(page);
  expect(rest.count).toBeGreaterThan(100);
  await setTime(page, 1.5);
  const stretched = await amberPixels(page);
  expect(stretched.height / rest.height).toBeGreaterThan(1.7);
  await page.getByLabel('Show the selected object’s lattice').uncheck();
  await setTime(page, 1);
  expect((await amberPixels(page)).count).toBe(0);
});
