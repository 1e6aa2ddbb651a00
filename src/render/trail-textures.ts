// paper §4.2.3 Trail Texture: the staging trail's bundled textures, small grey-scale masks the
// trail shader multiplies its opacity by (u along the trail, v across it). They are built here, in
// the page, rather than shipped as images: the editor, the exports and the player draw the same
// pixels from the first frame, with nothing to fetch or wait for.
import { DataTexture, LinearFilter, LinearMipmapLinearFilter, RedFormat, RepeatWrapping } from 'three';
import type { TrailTexture } from '../engine/pose';

export const TRAIL_TEXTURE_SIZE = 64;

type Shade = (u: number, v: number) => number;

/** A deterministic generator in [0, 1) (mulberry32), so every build draws the same textures. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), a | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const smooth = (f: number) => f * f * (3 - 2 * f);

/** Streaks: bands across the trail of random brightness, running its length (tileable in v). */
function streaks(): Shade {
  const next = random(3);
  const bands = Array.from({ length: 8 }, () => 0.25 + 0.75 * next());
  return (_u, v) => {
    const x = v * bands.length;
    const i = Math.floor(x);
    const s = smooth(x - i);
    return bands[i]! * (1 - s) + bands[(i + 1) % bands.length]! * s;
  };
}

/** Dots: a grid of soft round dots, every other row shifted by half a cell. */
function dots(): Shade {
  const cells = 4;
  return (u, v) => {
    const row = Math.floor(v * cells);
    const r = Math.hypot(((u * cells + (row % 2) * 0.5) % 1) - 0.5, ((v * cells) % 1) - 0.5);
    return 1 - Math.min(1, Math.max(0, (r - 0.22) / 0.1));
  };
}

/** Smoke: tileable value noise over three octaves. */
function smoke(): Shade {
  const next = random(11);
  const lattice = Array.from({ length: 16 * 16 }, () => next());
  const noise = (u: number, v: number, cells: number) => {
    const x = u * cells;
    const y = v * cells;
    const i = Math.floor(x);
    const j = Math.floor(y);
    const at = (a: number, b: number) => lattice[((j + b) % cells) * 16 + ((i + a) % cells)]!;
    const sx = smooth(x - i);
    const sy = smooth(y - j);
    return (at(0, 0) * (1 - sx) + at(1, 0) * sx) * (1 - sy) + (at(0, 1) * (1 - sx) + at(1, 1) * sx) * sy;
  };
  return (u, v) => 0.3 + 0.9 * (0.5 * noise(u, v, 2) + 0.3 * noise(u, v, 4) + 0.2 * noise(u, v, 8)) ** 1.3;
}

const SHADES: Record<Exclude<TrailTexture, 'none'>, () => Shade> = { streaks, dots, smoke };

/**
 * The texture's grey levels, one byte a texel, rows from v = 1 down to v = 0 as three uploads data
 * (the images these replaced were drawn from v = 0 at the top and flipped on upload).
 */
export function trailTexturePixels(name: Exclude<TrailTexture, 'none'>): Uint8Array {
  const shade = SHADES[name]();
  const size = TRAIL_TEXTURE_SIZE;
  const pixels = new Uint8Array(size * size);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) pixels[(size - 1 - y) * size + x] = Math.round(255 * Math.min(1, Math.max(0, shade(x / size, y / size))));
  }
  return pixels;
}

/** The texture as the trail shader samples it: its red channel, tiled, filtered and mipmapped like an image. */
export function createTrailTexture(name: Exclude<TrailTexture, 'none'>): DataTexture {
  const texture = new DataTexture(trailTexturePixels(name), TRAIL_TEXTURE_SIZE, TRAIL_TEXTURE_SIZE, RedFormat);
  texture.wrapS = texture.wrapT = RepeatWrapping;
  texture.magFilter = LinearFilter;
  texture.minFilter = LinearMipmapLinearFilter;
  texture.generateMipmaps = true;
  texture.needsUpdate = true;
  return texture;
}
