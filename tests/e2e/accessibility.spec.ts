// Issue 24: axe-core (the engine Excalidraw and tldraw test with) over the demo in the states a
// person meets: as it opens, with the node graph open, with a clip and with an object selected,
// with the load report and the Scene menu open. No rule is disabled, and the experimental
// label-in-name rule is turned on.
import AxeBuilder from '@axe-core/playwright';
import { expect, test, type Page } from '@playwright/test';
import demo from '../../src/io/demo-scene.json' with { type: 'json' };
import { openFile } from './canvas';

async function open(page: Page): Promise<void> {
  await page.goto('/');
  await page.waitForFunction(() => performance.getEntriesByName('sway:scene-ready').length > 0);
}

async function violations(page: Page): Promise<string[]> {
  // With the experimental rule that a control's name includes its visible label (WCAG 2.5.3) on too.
  const results = await new AxeBuilder({ page }).options({ rules: { 'label-content-name-mismatch': { enabled: true } } }).analyze();
  return results.violations.map((v) => `${v.id} (${v.nodes.length}): ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')}`);
}

test('the demo, the node graph, a selected clip and object, the load report and the Scene menu have no axe violations', async ({ page }) => {
  await open(page);
  expect(await violations(page), 'as it opens').toEqual([]);
  // The canvas's text alternative names what it shows.
  await expect(page.getByRole('region', { name: 'Viewport' })).toHaveAccessibleDescription(/^The 3D view of the scene: Floor, Ball and Fish\./);
  await page.getByRole('button', { name: /^Squash », Ball/ }).first().click();
  expect(await violations(page), 'a clip selected').toEqual([]);
  await page.getByRole('button', { name: 'Node graph' }).click();
  await expect(page.getByRole('region', { name: 'Node graph' })).toBeVisible();
  expect(await violations(page), 'the node graph open').toEqual([]);
  await page.getByRole('complementary', { name: 'Objects' }).getByRole('button', { name: /^Fish/ }).click();
  expect(await violations(page), 'an object selected').toEqual([]);
  const broken = structuredClone(demo) as Record<string, any>;
  broken.tracks[0].clips[0].duration = -3;
  await openFile(page, 'broken.json', JSON.stringify(broken));
  await expect(page.getByRole('status').filter({ hasText: 'Opened' })).toContainText('with 1 repair');
  expect(await violations(page), 'the load report open').toEqual([]);
  await page.getByRole('button', { name: 'Scene ▾' }).click();
  expect(await violations(page), 'the Scene menu open').toEqual([]);
});

test('the Export menu and its dialogs (video with a problem shown, glTF after its bake, embed with its player) have no axe violations', async ({ page }) => {
  await open(page);
  await page.getByRole('button', { name: 'Export ▾' }).click();
  expect(await violations(page), 'the Export menu open').toEqual([]);
  await page.getByRole('menuitem', { name: /^Video/ }).click();
  const video = page.getByRole('dialog', { name: 'Export video' });
  await video.getByLabel('Size').selectOption('custom');
  await video.getByLabel('Width').fill('641');
  await expect(video.getByRole('alert')).toHaveText('Width must be even for video');
  expect(await violations(page), 'the video dialog, a field refused').toEqual([]);
  await video.getByRole('button', { name: 'Close', exact: true }).click();
  await page.getByRole('button', { name: 'Export ▾' }).click();
  await page.getByRole('menuitem', { name: /^glTF/ }).click();
  await expect(page.getByRole('dialog', { name: 'Export glTF (.glb)' }).getByRole('status')).toContainText('morph targets');
  expect(await violations(page), 'the glTF dialog, baked').toEqual([]);
  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Export ▾' }).click();
  await page.getByRole('menuitem', { name: /^Embed/ }).click();
  const embed = page.getByRole('dialog', { name: 'Embed in a web page' });
  expect(await embed.getByTestId('embed-preview').locator('sway-player').evaluate((element: HTMLElement & { ready: Promise<boolean> }) => element.ready)).toBe(true);
  expect(await violations(page), 'the embed dialog with its player').toEqual([]);
});
