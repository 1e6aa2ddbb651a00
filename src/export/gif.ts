// Export ▾ → GIF: the offscreen frames quantised to 256 colours (gifenc), one palette for the
// whole animation or one per frame, optionally dithered, with delays that keep the scene's timing.
import { GIFEncoder, applyPalette, quantize, type Palette } from 'gifenc';
import type { SceneDoc } from '../engine/schema';
import { CanvasPixels } from './canvas-pixels';
import { ditherToPalette } from './dither';
import { drawFrames, type ExportHooks, type FrameExportOptions } from './frame-loop';
import { frameCount, gifDelayMs } from './frames';

export interface GifOptions extends FrameExportOptions {
  palette: 'global' | 'per-frame';
  dither: boolean;
  loop: boolean;
}

/** Frames sampled for the global palette: enough to meet every colour the animation shows. */
const PALETTE_SAMPLES = 8;

export async function exportGif(doc: SceneDoc, options: GifOptions, hooks: ExportHooks = {}): Promise<Blob> {
  const { width, height } = options;
  const transparent = options.background.kind === 'transparent';
  const pixels = new CanvasPixels(width, height);
  const global = options.palette === 'global' ? await globalPalette(doc, options, pixels, transparent, hooks.signal) : null;
  const gif = GIFEncoder();
  await drawFrames(doc, options, hooks, (n, canvas) => {
    const rgba = pixels.read(canvas);
    const palette = global ?? paletteOf(rgba, transparent);
    const clear = transparent ? transparentIndex(palette) : -1;
    const index = options.dither ? ditherToPalette(rgba, width, height, palette, clear) : applyPalette(rgba, palette, transparent ? 'rgba4444' : 'rgb565');
    gif.writeFrame(index, width, height, {
      // The first frame's palette is the global one; per-frame palettes go with every frame.
      palette: n === 0 || !global ? palette : undefined,
      delay: gifDelayMs(n, options.range.fps),
      repeat: options.loop ? 0 : -1,
      transparent,
      transparentIndex: Math.max(0, clear),
      // Each frame replaces the last (a transparent pixel must not show the frame before).
      dispose: transparent ? 2 : -1,
    });
  });
  gif.finish();
  return new Blob([gif.bytes() as Uint8Array<ArrayBuffer>], { type: 'image/gif' });
}

async function globalPalette(doc: SceneDoc, options: GifOptions, pixels: CanvasPixels, transparent: boolean, signal?: AbortSignal): Promise<Palette> {
  const step = Math.max(1, Math.ceil(frameCount(options.range) / PALETTE_SAMPLES));
  const samples: Uint8ClampedArray[] = [];
  const range = { ...options.range, fps: options.range.fps / step };
  await drawFrames(doc, { ...options, range }, { signal }, (_, canvas) => void samples.push(pixels.read(canvas).slice()));
  const all = new Uint8ClampedArray(samples.reduce((n, s) => n + s.length, 0));
  samples.reduce((offset, s) => (all.set(s, offset), offset + s.length), 0);
  return paletteOf(all, transparent);
}

function paletteOf(rgba: Uint8ClampedArray, transparent: boolean): Palette {
  if (!transparent) return quantize(rgba, 256);
  const palette = quantize(rgba, 255, { format: 'rgba4444', oneBitAlpha: true });
  if (transparentIndex(palette) < 0) palette.push([0, 0, 0, 0]);
  return palette;
}

function transparentIndex(palette: Palette): number {
  return palette.findIndex((c) => c[3] === 0);
}
