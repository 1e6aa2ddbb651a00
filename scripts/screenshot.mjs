// npm run screenshot: rebuilds docs/screenshot.png (the README's picture) from the built app, and
// docs/demo.gif, the demo as the app itself exports it (Export ▾ → GIF…, 320 px, 15 fps).
// Run `npm run build` first. Uses Debian's Chromium like the e2e tests.
import { copyFile } from 'node:fs/promises';
import { withBuiltApp } from './built-app.mjs';

const port = 4391;
await withBuiltApp(port, async (page) => {
  await page.waitForTimeout(3000);
  const ruler = await page.getByRole('slider', { name: 'Time' }).boundingBox();
  const zoom = Number(await page.locator('.tl-body').getAttribute('data-zoom'));
  // The ruler's lane starts after the 210 px row headers.
  await page.mouse.click(ruler.x + 210 + Number(process.env.SHOT_TIME ?? 23 / 30) * zoom, ruler.y + ruler.height / 2);
  await page.getByRole('button', { name: 'Squash »' }).first().click();
  await page.waitForTimeout(1000);
  await page.screenshot({ path: 'docs/screenshot.png' });

  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Export ▾' }).click();
  await page.getByRole('menuitem', { name: /^GIF/ }).click();
  const dialog = page.getByRole('dialog', { name: 'Export GIF' });
  await dialog.getByLabel('Size').selectOption('320 px');
  await dialog.getByLabel('Frame rate').selectOption('15');
  const download = page.waitForEvent('download', { timeout: 120_000 });
  await dialog.getByRole('button', { name: 'Export', exact: true }).click();
  await copyFile(await (await download).path(), 'docs/demo.gif');
});
