// The pure parts of Export ▾, in Node: which frames an export draws and when (export/frames.ts),
// the rules the dialog's fields must meet (ui/export/export-settings.ts), and the GIF's
// Floyd–Steinberg dither onto a palette (export/dither.ts).
import { describe, expect, it } from 'vitest';
import { applyPalette, type Palette } from 'gifenc';
import demoScene from '../../src/io/demo-scene.json';
import { ditherToPalette } from '../../src/export/dither';
import { frameCount, frameTime, gifDelayMs, timeLeft } from '../../src/export/frames';
import { MAX_FPS, MAX_SIDE, MIN_SIDE, backgroundOf, defaultFrameSettings, formatBytes, frameProblems, rangeOf, type ExportKind, type FrameSettings } from '../../src/ui/export/export-settings';
import { restore } from './helpers/scene';

const doc = restore(demoScene);
const KINDS: ExportKind[] = ['video', 'gif', 'png', 'gltf'];

describe('the frames an export draws', () => {
  it('counts the frames that fill a range, and never 0', () => {
    expect(frameCount({ start: 0, end: 4, fps: 30 })).toBe(120);
    expect(frameCount({ start: 0.5, end: 1.5, fps: 30 })).toBe(30);
    expect(frameCount({ start: 0, end: 4, fps: 15 })).toBe(60);
    expect(frameCount({ start: 0.1, end: 0.3, fps: 30 })).toBe(6); // 5.9999… frames in floating point
    expect(frameCount({ start: 2, end: 2, fps: 30 })).toBe(1);
    expect(frameCount({ start: 2, end: 2.001, fps: 30 })).toBe(1);
  });

  it('draws frame n at start + n / fps: the first at the start, the last one frame before the end', () => {
    const range = { start: 0.5, end: 1.5, fps: 30 };
    expect(frameTime(range, 0)).toBe(0.5);
    expect(frameTime(range, 15)).toBeCloseTo(1, 12);
    const last = frameTime(range, frameCount(range) - 1);
    expect(last).toBeCloseTo(1.5 - 1 / 30, 12);
    expect(frameTime({ start: 0, end: 4, fps: 30 }, 119)).toBeCloseTo(3.9667, 4);
  });
});

describe('GIF delays', () => {
  it('are whole hundredths of a second whose running total never drifts from the scene’s time (every fps 1–60)', () => {
    for (let fps = 1; fps <= 60; fps++) {
      let total = 0;
      for (let k = 1; k <= 4 * fps + 7; k++) {
        const delay = gifDelayMs(k - 1, fps);
        expect(delay % 10, `${fps} fps, frame ${k - 1}: ${delay} ms`).toBe(0);
        expect(delay, `${fps} fps, frame ${k - 1}`).toBeGreaterThan(0);
        total += delay;
        expect(Math.abs(total - (k / fps) * 1000), `${fps} fps, first ${k} frames: ${total} ms`).toBeLessThanOrEqual(5 + 1e-9);
      }
    }
  });

  it('at 15 fps repeat 70, 60, 70 ms (one of 70, 70, 60 in turn) and add up to the scene’s 4 s over 60 frames', () => {
    const delays = Array.from({ length: 60 }, (_, n) => gifDelayMs(n, 15));
    expect(delays.slice(0, 6)).toEqual([70, 60, 70, 70, 60, 70]);
    for (let n = 0; n < 60; n++) expect(delays[n]).toBe(delays[n % 3]);
    expect(delays.reduce((a, b) => a + b, 0)).toBe(4000);
  });

  it('are exact where the frame is a whole number of hundredths', () => {
    for (const [fps, ms] of [[10, 100], [20, 50], [25, 40], [50, 20]] as const) {
      for (let n = 0; n < 10; n++) expect(gifDelayMs(n, fps)).toBe(ms);
    }
  });
});

describe('the time an export has left', () => {
  it('says nothing until two frames are done, nor once all are', () => {
    expect(timeLeft({ done: 0, total: 120, elapsedMs: 0 })).toBeNull();
    expect(timeLeft({ done: 1, total: 120, elapsedMs: 500 })).toBeNull();
    expect(timeLeft({ done: 120, total: 120, elapsedMs: 60_000 })).toBeNull();
  });

  it('goes by the rate so far, in seconds (rounded up) under a minute and a half, then in minutes', () => {
    expect(timeLeft({ done: 10, total: 120, elapsedMs: 1000 })).toBe('about 11 s left');
    expect(timeLeft({ done: 10, total: 120, elapsedMs: 950 })).toBe('about 11 s left'); // 10.45 s
    expect(timeLeft({ done: 2, total: 100, elapsedMs: 1800 })).toBe('about 89 s left'); // 88.2 s
    expect(timeLeft({ done: 2, total: 100, elapsedMs: 4000 })).toBe('about 4 min left'); // 196 s
    expect(timeLeft({ done: 50, total: 60, elapsedMs: 1000 })).toBe('under a second left');
  });
});

describe('the export dialog’s fields', () => {
  const video = defaultFrameSettings(doc, 'video');
  const span = (start: number, end: number, fps = 30): FrameSettings => ({ ...video, fps, wholeScene: false, start, end });

  it('start from a preset, the scene’s frame rate (GIF: 20 fps) and the whole scene, with no problem for any kind', () => {
    expect(doc.settings).toMatchObject({ fps: 30, duration: 4 });
    expect(video).toMatchObject({ size: '720p', width: 1280, height: 720, fps: 30, wholeScene: true, start: 0, end: 4, background: 'stage' });
    expect(defaultFrameSettings(doc, 'gif')).toMatchObject({ size: '480 px', width: 480, height: 270, fps: 20 });
    for (const kind of KINDS) expect(frameProblems(defaultFrameSettings(doc, kind), doc, kind), kind).toEqual({});
  });

  it('refuse an odd width or height for video (whole 2×2 blocks), and allow it for a GIF or PNGs', () => {
    const odd = { ...video, size: 'custom', width: 1281, height: 721 };
    const problems = frameProblems(odd, doc, 'video');
    expect(problems.width).toMatch(/^Width must be even for video/);
    expect(problems.height).toMatch(/^Height must be even for video/);
    expect(frameProblems({ ...video, width: 1281 }, doc, 'video')).toEqual({ width: expect.stringMatching(/even/) });
    expect(frameProblems(odd, doc, 'gif')).toEqual({});
    expect(frameProblems(odd, doc, 'png')).toEqual({});
  });

  it('refuse a size that is no number, not whole, or outside 16–3840 px', () => {
    for (const kind of ['video', 'gif'] as const) {
      expect(frameProblems({ ...video, width: NaN }, doc, kind).width).toMatch(/whole number/);
      expect(frameProblems({ ...video, height: 720.5 }, doc, kind).height).toMatch(/whole number/);
      expect(frameProblems({ ...video, width: Infinity }, doc, kind).width).toMatch(/whole number/);
      for (const bad of [0, -2, MIN_SIDE - 2, MAX_SIDE + 2, 100_000]) {
        expect(frameProblems({ ...video, width: bad }, doc, kind).width, `${kind} width ${bad}`).toBe(`Width must be ${MIN_SIDE}–${MAX_SIDE} px`);
        expect(frameProblems({ ...video, height: bad }, doc, kind).height, `${kind} height ${bad}`).toBe(`Height must be ${MIN_SIDE}–${MAX_SIDE} px`);
      }
      expect(frameProblems({ ...video, width: MIN_SIDE, height: MAX_SIDE }, doc, kind)).toEqual({});
    }
  });

  it('refuse a frame rate outside 1–60 fps', () => {
    for (const fps of [0, 0.5, -30, MAX_FPS + 1, 120, NaN, Infinity]) {
      expect(frameProblems({ ...video, fps }, doc, 'video').fps, `${fps} fps`).toBe(`Frame rate must be 1–${MAX_FPS} fps`);
    }
    for (const fps of [1, 24, 29.97, MAX_FPS]) expect(frameProblems({ ...video, fps }, doc, 'video'), `${fps} fps`).toEqual({});
  });

  it('take a span within the scene, at least one frame long', () => {
    expect(frameProblems(span(0.5, 1.5), doc, 'video')).toEqual({});
    expect(frameProblems(span(0, 4), doc, 'video')).toEqual({});
    expect(frameProblems(span(3.9, 4), doc, 'video')).toEqual({});
    // From at or after To.
    expect(frameProblems(span(2, 1), doc, 'video')).toEqual({ end: 'To must be at least one frame after From' });
    expect(frameProblems(span(2, 2), doc, 'video')).toEqual({ end: 'To must be at least one frame after From' });
    // Shorter than one frame (1 / 30 s).
    expect(frameProblems(span(1, 1.02), doc, 'video')).toEqual({ end: 'To must be at least one frame after From' });
    expect(frameProblems(span(1, 1.02, 60), doc, 'video')).toEqual({});
    // Outside the scene's 4 s.
    expect(frameProblems(span(4, 4.5), doc, 'video')).toMatchObject({ start: expect.stringMatching(/^From must be 0 – 4 s/) });
    expect(frameProblems(span(-0.5, 1), doc, 'video')).toEqual({ start: expect.stringMatching(/^From must be 0 – 4 s/) });
    expect(frameProblems(span(1, 4.5), doc, 'video')).toEqual({ end: "To must be at most the scene's end, 4 s" });
    expect(frameProblems(span(NaN, 1), doc, 'video')).toHaveProperty('start');
    expect(frameProblems(span(1, NaN), doc, 'video')).toHaveProperty('end');
  });

  it('ignore the span’s fields when the whole scene is chosen', () => {
    expect(frameProblems({ ...video, wholeScene: true, start: 9, end: NaN }, doc, 'video')).toEqual({});
  });

  it('give the range of the whole scene or of the span, at the chosen frame rate', () => {
    expect(rangeOf({ ...video, fps: 24, start: 1, end: 2 }, doc)).toEqual({ start: 0, end: 4, fps: 24 });
    expect(rangeOf(span(0.5, 1.5, 25), doc)).toEqual({ start: 0.5, end: 1.5, fps: 25 });
    expect(frameCount(rangeOf(video, doc))).toBe(120);
  });

  it('give the background to draw', () => {
    expect(backgroundOf({ ...video, background: 'stage', color: '#123456' })).toEqual({ kind: 'stage' });
    expect(backgroundOf({ ...video, background: 'transparent' })).toEqual({ kind: 'transparent' });
    expect(backgroundOf({ ...video, background: 'color', color: '#123456' })).toEqual({ kind: 'color', color: '#123456' });
  });

  it('write a file’s size in KB under a MB (at least 1 KB), then in MB to one decimal', () => {
    expect(formatBytes(0)).toBe('1 KB');
    expect(formatBytes(300)).toBe('1 KB');
    expect(formatBytes(820 * 1024)).toBe('820 KB');
    expect(formatBytes(820 * 1024 + 600)).toBe('821 KB');
    expect(formatBytes(1024 * 1024)).toBe('1.0 MB');
    expect(formatBytes(1.4 * 1024 * 1024)).toBe('1.4 MB');
    expect(formatBytes(1.44 * 1024 * 1024)).toBe('1.4 MB');
    expect(formatBytes(250 * 1024 * 1024)).toBe('250.0 MB');
  });
});

describe('the GIF’s dither', () => {
  const BLACK_WHITE: Palette = [[0, 0, 0], [255, 255, 255]];
  const WIDTH = 256;
  const HEIGHT = 64;
  /** A grey ramp, 0 at the left to 255 at the right, the same in every row. */
  const ramp = new Uint8ClampedArray(WIDTH * HEIGHT * 4);
  for (let y = 0; y < HEIGHT; y++) {
    for (let x = 0; x < WIDTH; x++) ramp.set([x, x, x, 255], (y * WIDTH + x) * 4);
  }
  /** Mean grey of columns [x0, x0 + 32), all rows, the pixels given as palette indices or as grey. */
  const blockMean = (grey: (p: number) => number, x0: number) => {
    let sum = 0;
    for (let y = 0; y < HEIGHT; y++) for (let x = x0; x < x0 + 32; x++) sum += grey(y * WIDTH + x);
    return sum / (HEIGHT * 32);
  };

  it('keeps each block’s brightness (error diffusion), where plain nearest-colour mapping does not', () => {
    const dithered = ditherToPalette(ramp, WIDTH, HEIGHT, BLACK_WHITE);
    const nearest = applyPalette(ramp, BLACK_WHITE, 'rgb565');
    expect(new Set(dithered)).toEqual(new Set([0, 1]));
    let nearestWorst = 0;
    for (let x0 = 0; x0 < WIDTH; x0 += 32) {
      const input = blockMean((p) => ramp[p * 4]!, x0);
      const output = blockMean((p) => BLACK_WHITE[dithered[p]!]![0]!, x0);
      expect(Math.abs(output - input), `columns ${x0}–${x0 + 31}: ramp ${input}, dithered ${output}`).toBeLessThan(0.03 * 255);
      nearestWorst = Math.max(nearestWorst, Math.abs(blockMean((p) => BLACK_WHITE[nearest[p]!]![0]!, x0) - input));
    }
    // Nearest colour turns the dark half black and the light half white: a block is off by its own grey.
    expect(nearestWorst).toBeGreaterThan(0.15 * 255);
  });

  it('maps transparent pixels (alpha under 128) to the transparent index, and no opaque pixel to it', () => {
    // The transparent entry comes first and is black, so the nearest colour to a black pixel would be it.
    const palette: Palette = [[0, 0, 0, 0], [0, 0, 0, 255], [255, 255, 255, 255]];
    const rgba = new Uint8ClampedArray(ramp);
    for (let p = 0; p < WIDTH * HEIGHT; p++) rgba[p * 4 + 3] = [0, 127, 128, 255][(p + Math.floor(p / WIDTH)) % 4]!;
    const index = ditherToPalette(rgba, WIDTH, HEIGHT, palette, 0);
    let opaqueBlack = 0;
    for (let p = 0; p < WIDTH * HEIGHT; p++) {
      const transparent = rgba[p * 4 + 3]! < 128;
      expect(index[p] === 0, `pixel ${p}, alpha ${rgba[p * 4 + 3]}`).toBe(transparent);
      if (index[p] === 1) opaqueBlack++;
    }
    expect(opaqueBlack).toBeGreaterThan(WIDTH * HEIGHT * 0.1);
  });
});
