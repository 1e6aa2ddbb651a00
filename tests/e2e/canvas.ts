// Reads what the viewport drew: the WebGL canvas is copied into a 2D canvas (the renderer keeps
// its drawing buffer) and pixels of a colour class are counted and located.
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';

/** red: the ball; blue: the fish; amber: the lattice cage of the selected object; yellow: the duck demo's duck; magenta: contact arrows. */
export type ColourClass = 'red' | 'blue' | 'amber' | 'yellow' | 'magenta';

export interface Blob2D {
  count: number;
  /** Centroid in CSS pixels relative to the canvas' top-left corner. */
  x: number;
  y: number;
  minY: number;
  maxY: number;
  minX: number;
  maxX: number;
}

/** What installPixelHelpers defines in the page. */
export interface PagePixelHelpers {
  /** The viewport's pixels now (RGBA rows), and device pixels per CSS pixel. */
  viewport(): { image: ImageData; data: Uint8ClampedArray; width: number; height: number; scale: number };
  /** Whether a pixel belongs to a colour class. */
  matches(colour: ColourClass, r: number, g: number, b: number): boolean;
}

declare global {
  interface Window {
    __swayPixels?: PagePixelHelpers;
  }
}

/**
 * Defines window.__swayPixels in the page (once per document), for the pixel-reading functions
 * passed to page.evaluate, which cannot import: the WebGL canvas is copied into a 2D canvas (the
 * renderer keeps its drawing buffer) and read there, and each colour class is told apart the same
 * way everywhere. Frames stay in the page: sending a whole canvas out to the test is slow.
 */
export async function installPixelHelpers(page: Page): Promise<void> {
  await page.evaluate(() => {
    window.__swayPixels ??= {
      viewport() {
        const canvas = document.querySelector('.viewport canvas') as HTMLCanvasElement;
        const copy = document.createElement('canvas');
        copy.width = canvas.width;
        copy.height = canvas.height;
        const context = copy.getContext('2d')!;
        context.drawImage(canvas, 0, 0);
        const image = context.getImageData(0, 0, copy.width, copy.height);
        return { image, data: image.data, width: copy.width, height: copy.height, scale: canvas.width / canvas.clientWidth };
      },
      matches(colour, r, g, b) {
        switch (colour) {
          case 'red': return r > 110 && r > 2 * g && r > 2 * b;
          case 'blue': return b > 110 && b > r + 50 && b > g + 20;
          case 'yellow': return r > 90 && g > 0.72 * r && g < 1.05 * r && b < 0.5 * g;
          case 'magenta': return r > 150 && b > 120 && g < 90;
          case 'amber': return r > 200 && g > 120 && g < 190 && b < 90;
        }
      },
    };
  });
}

export async function nextFrames(page: Page, frames = 2): Promise<void> {
  await page.evaluate(
    (n) => new Promise<void>((resolve) => {
      const step = (left: number) => (left === 0 ? resolve() : requestAnimationFrame(() => step(left - 1)));
      step(n);
    }),
    frames,
  );
}

export async function findColour(page: Page, colour: ColourClass): Promise<Blob2D> {
  await installPixelHelpers(page);
  return page.evaluate((wanted) => {
    const { data, width, height, scale } = window.__swayPixels!.viewport();
    const matches = window.__swayPixels!.matches;
    let count = 0, sx = 0, sy = 0, minY = Infinity, maxY = -Infinity, minX = Infinity, maxX = -Infinity;
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const i = 4 * (y * width + x);
        if (!matches(wanted, data[i]!, data[i + 1]!, data[i + 2]!)) continue;
        count++; sx += x; sy += y;
        if (y < minY) minY = y;
        if (y > maxY) maxY = y;
        if (x < minX) minX = x;
        if (x > maxX) maxX = x;
      }
    }
    return { count, x: sx / count / scale, y: sy / count / scale, minY: minY / scale, maxY: maxY / scale, minX: minX / scale, maxX: maxX / scale };
  }, colour);
}

/** Opens the app and waits until the models are loaded and the ball is on screen. */
export async function openApp(page: Page, path = '/'): Promise<void> {
  await page.goto(path);
  await page.waitForFunction(() => document.querySelector('.viewport canvas') !== null);
  await waitForColour(page, 'red');
}

export async function waitForColour(page: Page, colour: ColourClass, minimum = 200): Promise<Blob2D> {
  const deadline = Date.now() + 20_000;
  for (;;) {
    await nextFrames(page);
    const blob = await findColour(page, colour);
    if (blob.count >= minimum) return blob;
    if (Date.now() > deadline) throw new Error(`no ${colour} object appeared on the canvas (${blob.count} pixels)`);
    await page.waitForTimeout(200);
  }
}

/** The timeline lane's left edge (time 0) in page pixels and its zoom (pixels per second). */
export async function laneGeometry(page: Page): Promise<{ left: number; zoom: number }> {
  // The ruler scrolls with the lanes (only its corner stays), so its left edge is time 0's less the header.
  const ruler = (await page.getByRole('slider', { name: 'Time' }).boundingBox())!;
  const zoom = Number(await page.locator('.tl-body').getAttribute('data-zoom'));
  return { left: ruler.x + 210, zoom };
}

/** Scrubs to `seconds` (a whole frame at `fps`) by clicking the timeline's ruler there, as a person does. */
export async function setTime(page: Page, seconds: number, fps = 30): Promise<void> {
  if (Math.abs(seconds * fps - Math.round(seconds * fps)) > 1e-6) throw new Error(`${seconds} s is not a whole frame at ${fps} fps`);
  const { left, zoom } = await laneGeometry(page);
  const ruler = (await page.getByRole('slider', { name: 'Time' }).boundingBox())!;
  await page.mouse.click(left + seconds * zoom, ruler.y + ruler.height / 2);
  await page.waitForFunction(
    (t) => Math.abs(Number(document.querySelector('[role="slider"][aria-label="Time"]')?.getAttribute('aria-valuenow')) - t) < 1e-3,
    seconds,
  );
  await nextFrames(page, 3);
}

/** Opens a scene file through the Open… button and the file chooser, as a person does. */
export async function openFile(page: Page, name: string, contents: string): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open…' }).click();
  await (await chooser).setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(contents) });
}

/**
 * Opens the app on the first bundled demo (a rolling ball with a motion path and a rotate clip,
 * a fish with a motion path and two bends: tests/e2e/fixtures/first-demo.json). The timeline
 * tests written for it measure drags and snaps against its few clip edges, which the current
 * demo's squash clips would add to.
 */
export async function openFirstDemo(page: Page): Promise<void> {
  await openApp(page);
  await openFile(page, 'first-demo.sway.json', readFileSync(new URL('./fixtures/first-demo.json', import.meta.url), 'utf8'));
  await page.waitForFunction(() => (document.querySelector('input[aria-label="Scene name"]') as HTMLInputElement | null)?.value === 'First demo');
  await nextFrames(page, 3);
}

/**
 * Keeps the pixels the viewport shows now in the page under `name`, for changedRegion (frames
 * stay in the page: sending a whole canvas out to the test is slow).
 */
export async function captureFrame(page: Page, name: string): Promise<void> {
  await installPixelHelpers(page);
  await page.evaluate((key) => {
    const store = ((window as unknown as { __swayFrames?: Record<string, ImageData> }).__swayFrames ??= {});
    store[key] = window.__swayPixels!.viewport().image;
  }, name);
}

/** Pixels that differ between two captured frames, and what they look like in the second. */
export interface ChangedRegion {
  count: number;
  /** The rows they span, CSS pixels. */
  minY: number;
  maxY: number;
  /** Their mean colour in the second frame. */
  r: number;
  g: number;
  b: number;
}

/**
 * The pixels that differ (by more than `tolerance` summed over RGB) between captured frames `a`
 * and `b`, within the columns [fromX, toX) given in CSS pixels.
 */
export async function changedRegion(page: Page, a: string, b: string, fromX: number, toX: number, tolerance = 30): Promise<ChangedRegion> {
  return page.evaluate(({ a, b, fromX, toX, tolerance }) => {
    const store = (window as unknown as { __swayFrames: Record<string, ImageData> }).__swayFrames;
    const first = store[a]!, second = store[b]!;
    const canvas = document.querySelector('.viewport canvas') as HTMLCanvasElement;
    const scale = canvas.width / canvas.clientWidth;
    const p = first.data, q = second.data;
    let count = 0, minY = Infinity, maxY = -Infinity, r = 0, g = 0, bl = 0;
    const x0 = Math.max(0, Math.floor(fromX * scale)), x1 = Math.min(first.width, Math.ceil(toX * scale));
    for (let y = 0; y < first.height; y++) {
      for (let x = x0; x < x1; x++) {
        const i = 4 * (y * first.width + x);
        if (Math.abs(p[i]! - q[i]!) + Math.abs(p[i + 1]! - q[i + 1]!) + Math.abs(p[i + 2]! - q[i + 2]!) <= tolerance) continue;
        count++;
        r += q[i]!; g += q[i + 1]!; bl += q[i + 2]!;
        if (y < minY) minY = y;
        if (y > maxY) maxY = y;
      }
    }
    return { count, minY: minY / scale, maxY: maxY / scale, r: r / count, g: g / count, b: bl / count };
  }, { a, b, fromX, toX, tolerance });
}

/**
 * The midline of a colour's blob: for each column, the mean y of its pixels (CSS pixels). Sag is
 * how far the middle fifth of the columns sits below the outer fifths (screen y grows down), so a
 * body bent like a U has a positive sag and one bent like an ∩ a negative one.
 */
export async function midlineSag(page: Page, colour: ColourClass): Promise<number> {
  const blob = await findColour(page, colour);
  return page.evaluate(({ wanted, blob }) => {
    const { data, width, height, scale } = window.__swayPixels!.viewport();
    const matches = window.__swayPixels!.matches;
    const x0 = Math.round(blob.minX * scale), x1 = Math.round(blob.maxX * scale);
    const columnMean = (x: number) => {
      let n = 0, sum = 0;
      for (let y = 0; y < height; y++) {
        const i = 4 * (y * width + x);
        if (matches(wanted, data[i]!, data[i + 1]!, data[i + 2]!)) { n++; sum += y; }
      }
      return n ? sum / n : NaN;
    };
    const band = (from: number, to: number) => {
      let n = 0, sum = 0;
      for (let x = Math.round(x0 + from * (x1 - x0)); x < x0 + to * (x1 - x0); x++) {
        const m = columnMean(x);
        if (!Number.isNaN(m)) { n++; sum += m; }
      }
      return sum / n;
    };
    return (band(0.4, 0.6) - (band(0.1, 0.3) + band(0.7, 0.9)) / 2) / scale;
  }, { wanted: colour, blob });
}

/**
 * The mean x (CSS pixels) of a colour's pixels in the top `fraction` of its blob's height: where
 * the object's top is, across the screen.
 */
export async function topCentreX(page: Page, colour: ColourClass, fraction = 0.3): Promise<number> {
  const blob = await findColour(page, colour);
  return page.evaluate(({ wanted, blob, fraction }) => {
    const { data, width, scale } = window.__swayPixels!.viewport();
    const matches = window.__swayPixels!.matches;
    let n = 0, sum = 0;
    for (let y = Math.round(blob.minY * scale); y <= (blob.minY + fraction * (blob.maxY - blob.minY)) * scale; y++) {
      for (let x = 0; x < width; x++) {
        const i = 4 * (y * width + x);
        if (matches(wanted, data[i]!, data[i + 1]!, data[i + 2]!)) { n++; sum += x; }
      }
    }
    return sum / n / scale;
  }, { wanted: colour, blob, fraction });
}
