// Writes the staging trail's bundled Trail Textures (paper §4.2.3) to public/textures/: small
// grey-scale masks the trail shader multiplies its opacity by, u running along the trail and v
// across it. Deterministic: `node scripts/generate-trail-textures.mjs` rewrites the same bytes.
import { mkdirSync, writeFileSync } from 'node:fs';
import { deflateSync } from 'node:zlib';

const SIZE = 64;

function crc32(bytes) {
  let c = ~0;
  for (const b of bytes) {
    c ^= b;
    for (let k = 0; k < 8; k++) c = (c >>> 1) ^ (0xedb88320 & -(c & 1));
  }
  return ~c >>> 0;
}

function chunk(type, data) {
  const out = Buffer.alloc(12 + data.length);
  out.writeUInt32BE(data.length, 0);
  out.write(type, 4, 'ascii');
  data.copy(out, 8);
  out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)), 8 + data.length);
  return out;
}

/** An 8-bit grey-scale PNG of `shade(u, v)` ∈ [0, 1], u and v in [0, 1) over the square. */
function png(shade) {
  const rows = Buffer.alloc(SIZE * (SIZE + 1));
  for (let y = 0; y < SIZE; y++) {
    rows[y * (SIZE + 1)] = 0; // filter: none
    for (let x = 0; x < SIZE; x++) rows[y * (SIZE + 1) + 1 + x] = Math.round(255 * Math.min(1, Math.max(0, shade(x / SIZE, y / SIZE))));
  }
  const header = Buffer.alloc(13);
  header.writeUInt32BE(SIZE, 0);
  header.writeUInt32BE(SIZE, 4);
  header.set([8, 0, 0, 0, 0], 8); // 8 bits, grey, deflate, adaptive filters, no interlace
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', header), chunk('IDAT', deflateSync(rows, { level: 9 })), chunk('IEND', Buffer.alloc(0))]);
}

function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), a | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// Streaks: bands across the trail of random brightness, running its length (tileable in v).
const bandRandom = random(3);
const bands = Array.from({ length: 8 }, () => 0.25 + 0.75 * bandRandom());
const streaks = (u, v) => {
  const x = v * bands.length;
  const i = Math.floor(x), f = x - i;
  const s = f * f * (3 - 2 * f);
  return bands[i] * (1 - s) + bands[(i + 1) % bands.length] * s;
};

// Dots: a grid of soft round dots, every other row shifted by half a cell.
const dots = (u, v) => {
  const cells = 4;
  const row = Math.floor(v * cells);
  const cu = (u * cells + (row % 2) * 0.5) % 1 - 0.5, cv = (v * cells) % 1 - 0.5;
  const r = Math.hypot(cu, cv);
  return 1 - Math.min(1, Math.max(0, (r - 0.22) / 0.1));
};

// Smoke: tileable value noise over four octaves.
const latticeRandom = random(11);
const lattice = Array.from({ length: 16 * 16 }, () => latticeRandom());
const valueNoise = (u, v, cells) => {
  const x = u * cells, y = v * cells;
  const i = Math.floor(x), j = Math.floor(y), fx = x - i, fy = y - j;
  const at = (a, b) => lattice[((j + b) % cells) * 16 + ((i + a) % cells)];
  const sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  return (at(0, 0) * (1 - sx) + at(1, 0) * sx) * (1 - sy) + (at(0, 1) * (1 - sx) + at(1, 1) * sx) * sy;
};
const smoke = (u, v) => 0.3 + 0.9 * (0.5 * valueNoise(u, v, 2) + 0.3 * valueNoise(u, v, 4) + 0.2 * valueNoise(u, v, 8)) ** 1.3;

mkdirSync('public/textures', { recursive: true });
for (const [name, shade] of Object.entries({ streaks, dots, smoke })) writeFileSync(`public/textures/trail-${name}.png`, png(shade));
console.log('wrote public/textures/trail-{streaks,dots,smoke}.png');
