// Floyd–Steinberg error diffusion onto a palette (gifenc maps to its palette without dithering):
// each pixel takes its nearest palette colour and passes 7/16, 3/16, 5/16 and 1/16 of what it
// missed to the pixels right and below, so gradients read as gradients in 256 colours.
import { nearestColorIndex, type Palette } from 'gifenc';

/** The palette index of every pixel of `rgba` (alpha is left to the caller: a transparent pixel maps to `transparentIndex`). */
export function ditherToPalette(rgba: Uint8Array | Uint8ClampedArray, width: number, height: number, palette: Palette, transparentIndex = -1): Uint8Array {
  const index = new Uint8Array(width * height);
  const error = new Float32Array(width * height * 3);
  const cache = new Map<number, number>();
  const pixel = [0, 0, 0];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const p = y * width + x;
      if (transparentIndex >= 0 && rgba[p * 4 + 3]! < 128) {
        index[p] = transparentIndex;
        continue;
      }
      for (let c = 0; c < 3; c++) pixel[c] = Math.min(255, Math.max(0, Math.round(rgba[p * 4 + c]! + error[p * 3 + c]!)));
      const key = (pixel[0]! << 16) | (pixel[1]! << 8) | pixel[2]!;
      let chosen = cache.get(key);
      if (chosen === undefined) {
        chosen = nearestOpaque(palette, pixel, transparentIndex);
        cache.set(key, chosen);
      }
      index[p] = chosen;
      const colour = palette[chosen]!;
      for (let c = 0; c < 3; c++) {
        const miss = pixel[c]! - colour[c]!;
        if (x + 1 < width) error[(p + 1) * 3 + c]! += (miss * 7) / 16;
        if (y + 1 < height) {
          if (x > 0) error[(p + width - 1) * 3 + c]! += (miss * 3) / 16;
          error[(p + width) * 3 + c]! += (miss * 5) / 16;
          if (x + 1 < width) error[(p + width + 1) * 3 + c]! += miss / 16;
        }
      }
    }
  }
  return index;
}

function nearestOpaque(palette: Palette, pixel: number[], transparentIndex: number): number {
  if (transparentIndex < 0) return nearestColorIndex(palette, pixel);
  let best = 0;
  let bestDistance = Infinity;
  for (let i = 0; i < palette.length; i++) {
    if (i === transparentIndex) continue;
    const c = palette[i]!;
    const d = (c[0]! - pixel[0]!) ** 2 + (c[1]! - pixel[1]!) ** 2 + (c[2]! - pixel[2]!) ** 2;
    if (d < bestDistance) [best, bestDistance] = [i, d];
  }
  return best;
}
