// The built app (dist/, or SWAY_DIST) served by `vite preview` and opened in Debian's Chromium with
// the flags the e2e tests use, for the scripts that drive it: screenshot, gallery, bench:browser.
import { spawn } from 'node:child_process';
import { chromium } from '@playwright/test';

// As playwright.config.ts: WebGL through SwiftShader, the page composited in software.
export const CHROMIUM_ARGS = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--no-sandbox', '--disable-gpu-compositing'];

/** Serves the build on `port`, launches Chromium and runs `use(page, url)`; stops both after, whatever happens. */
export async function withBuiltApp(port, use) {
  const dist = process.env.SWAY_DIST ?? 'dist';
  const server = spawn('node_modules/.bin/vite', ['preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock', '--outDir', dist], { stdio: ['ignore', 'ignore', 'inherit'] });
  const url = `http://127.0.0.1:${port}/`;
  let browser;
  try {
    browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium', args: CHROMIUM_ARGS });
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    // The server takes a moment to listen (longer on a busy machine).
    for (let tries = 0; ; tries++) {
      try {
        await page.goto(url);
        break;
      } catch (error) {
        if (tries > 300) throw error;
        await new Promise((resolve) => setTimeout(resolve, 200));
      }
    }
    await use(page, url);
  } finally {
    await browser?.close();
    server.kill();
  }
}
