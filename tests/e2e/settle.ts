// Waiting for something on the page to stop moving (React Flow frames a cluster when the
// selection moves to it, once it has measured the nodes: a box read at once may be the old one).
import type { Locator, Page } from '@playwright/test';

/** Where `locator` is once it has stayed put for two reads 150 ms apart. */
export async function settledBox(page: Page, locator: Locator): Promise<{ x: number; y: number; width: number; height: number }> {
  let last = await locator.boundingBox();
  let still = 0;
  for (let tries = 0; tries < 60; tries++) {
    await page.waitForTimeout(150);
    const box = await locator.boundingBox();
    still = box && last && box.x === last.x && box.y === last.y && box.width === last.width ? still + 1 : 0;
    if (still === 2) return box!;
    last = box;
  }
  throw new Error('it kept moving');
}
