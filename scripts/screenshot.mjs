// npm run screenshot: rebuilds docs/screenshot.png (the README's picture) from the built app.
// Run `npm run build` first. Uses Debian's Chromium like the e2e tests.
import { spawn } from 'node:child_process';
import { chromium } from '@playwright/test';

const port = 4391;
const server = spawn('node_modules/.bin/vite', ['preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'], { stdio: 'ignore' });
try {
  await new Promise((resolve) => setTimeout(resolve, 2500));
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--no-sandbox'],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.goto(`http://127.0.0.1:${port}/`);
  await page.waitForTimeout(3000);
  const ruler = await page.getByRole('slider', { name: 'Time' }).boundingBox();
  const zoom = Number(await page.locator('.tl-body').getAttribute('data-zoom'));
  // The ruler's lane starts after the 210 px row headers.
  await page.mouse.click(ruler.x + 210 + Number(process.env.SHOT_TIME ?? 23 / 30) * zoom, ruler.y + ruler.height / 2);
  await page.getByRole('button', { name: 'Squash »' }).first().click();
  await page.waitForTimeout(1000);
  await page.screenshot({ path: 'docs/screenshot.png' });
  await browser.close();
} finally {
  server.kill();
}
