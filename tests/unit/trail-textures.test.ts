// The staging trail's textures (paper §4.2.3), built in the page for the editor, the exports and
// the player alike: the same bytes every time, and seamless where the shader repeats them.
import { describe, expect, it } from 'vitest';
import { TRAIL_TEXTURE_SIZE, trailTexturePixels } from '../../src/render/trail-textures';

const N = TRAIL_TEXTURE_SIZE;
const at = (pixels: Uint8Array, x: number, y: number) => pixels[((y + N) % N) * N + ((x + N) % N)]!;

/** The largest step between neighbours inside the texture, and the largest across its wrap edges. */
function steps(pixels: Uint8Array, alongX: boolean): { inside: number; wrap: number } {
  let inside = 0;
  let wrap = 0;
  for (let i = 0; i < N; i++) {
    for (let j = 0; j < N; j++) {
      const step = alongX ? Math.abs(at(pixels, j + 1, i) - at(pixels, j, i)) : Math.abs(at(pixels, i, j + 1) - at(pixels, i, j));
      if (j === N - 1) wrap = Math.max(wrap, step);
      else inside = Math.max(inside, step);
    }
  }
  return { inside, wrap };
}

describe('trail textures', () => {
  it('are the same bytes every time they are built', () => {
    for (const name of ['streaks', 'dots', 'smoke'] as const) {
      const pixels = trailTexturePixels(name);
      expect(pixels.length).toBe(N * N);
      expect(trailTexturePixels(name)).toEqual(pixels);
    }
  });

  it('tile without a seam: no step across an edge is larger than the steps inside', () => {
    for (const name of ['streaks', 'dots', 'smoke'] as const) {
      const pixels = trailTexturePixels(name);
      for (const alongX of [true, false]) {
        const { inside, wrap } = steps(pixels, alongX);
        expect(wrap, `${name} across the ${alongX ? 'u' : 'v'} edge`).toBeLessThanOrEqual(inside);
      }
    }
  });

  it('are masks with their own character: streaks run along the trail, dots are soft discs, smoke is never clear', () => {
    const streaks = trailTexturePixels('streaks');
    // Constant along u (each row one level), varying across v.
    for (let y = 0; y < N; y++) for (let x = 1; x < N; x++) expect(at(streaks, x, y)).toBe(at(streaks, 0, y));
    expect(new Set(Array.from({ length: N }, (_, y) => at(streaks, 0, y))).size).toBeGreaterThan(8);
    const dots = trailTexturePixels('dots');
    expect(Math.min(...dots)).toBe(0);
    expect(Math.max(...dots)).toBe(255);
    const smoke = trailTexturePixels('smoke');
    expect(Math.min(...smoke)).toBeGreaterThanOrEqual(Math.round(255 * 0.3));
  });
});
