// npm run gallery: renders one picture per principle preset into docs/presets/, each the same
// frame twice, side by side: with the preset's track muted (left) and playing (right). Drives the
// built app as a person does (Scene menu, the timeline's ruler, the track's Mute button). Run
// `npm run build` first (or set SWAY_DIST to another build folder). Uses Debian's Chromium like
// the e2e tests.
import { mkdirSync, writeFileSync } from 'node:fs';
import { withBuiltApp } from './built-app.mjs';

const port = Number(process.env.SWAY_GALLERY_PORT ?? 4392);
const FPS = 30;

/**
 * Each picture: the demo (or scene file) it opens, the frame, the track it mutes on the left, tracks muted in both
 * panels (so another preset does not hide this one), the object's colour class for the crop.
 */
const SHOTS = [
  { file: 'squash', title: 'Squash — the ball at a floor contact', demo: 'Bouncing ball', frame: 23, track: 'Squash & Stretch track of Ball', colour: 'red' },
  { file: 'stretch', title: 'Stretch — the ball falling', demo: 'Bouncing ball', frame: 18, track: 'Squash & Stretch track of Ball', colour: 'red' },
  { file: 'follow-through', title: 'Follow through — the duck dashing', demo: 'Duck dash', frame: 54, track: 'Follow Through track of Duck', alsoMuted: ['Staging track of Duck'], colour: 'yellow' },
  { file: 'arc', title: 'Arc — the fish bends along the valley it swims', scene: 'tests/e2e/fixtures/arc-fish.json', frame: 45, track: 'Arc track of Fish', colour: 'blue' },
  { file: 'staging', title: 'Staging — the duck’s motion trail', demo: 'Duck dash', frame: 54, track: 'Staging track of Duck', colour: 'yellow' },
  { file: 'anticipation', title: 'Anticipation — the duck pulls back before the dash', demo: 'Duck dash', frame: 33, track: 'Anticipation track of Duck', colour: 'yellow' },
];

await withBuiltApp(port, async (page, url) => {
  mkdirSync('docs/presets', { recursive: true });
  for (const shot of SHOTS) {
    await page.goto(url);
    await page.waitForFunction(() => document.querySelector('.viewport canvas') !== null);
    if (shot.scene) {
      const chooser = page.waitForEvent('filechooser');
      await page.getByRole('button', { name: 'Open…' }).click();
      await (await chooser).setFiles(shot.scene);
      await page.waitForTimeout(500);
    } else {
      await page.getByRole('button', { name: 'Scene ▾' }).click();
      await page.getByRole('menuitem', { name: new RegExp(shot.demo) }).first().click();
    }
    for (const track of shot.alsoMuted ?? []) await page.getByRole('button', { name: `Mute ${track}` }).click();
    await setFrame(page, shot.frame);
    await page.waitForTimeout(1500); // models and textures load on first use
    await setFrame(page, shot.frame);
    const active = await capture(page);
    await page.getByRole('button', { name: `Mute ${shot.track}` }).click();
    await frames(page, 3);
    const muted = await capture(page);
    const png = await page.evaluate(compose, { muted, active, colour: shot.colour, title: shot.title });
    writeFileSync(`docs/presets/${shot.file}.png`, Buffer.from(png.split(',')[1], 'base64'));
    console.log(`docs/presets/${shot.file}.png`);
  }
});

async function frames(page, count) {
  await page.evaluate((n) => new Promise((resolve) => {
    const step = (left) => (left === 0 ? resolve() : requestAnimationFrame(() => step(left - 1)));
    step(n);
  }), count);
}

/** Clicks the timeline's ruler at a frame, as a person scrubs. */
async function setFrame(page, frame) {
  const ruler = await page.getByRole('slider', { name: 'Time' }).boundingBox();
  const zoom = Number(await page.locator('.tl-body').getAttribute('data-zoom'));
  await page.mouse.click(ruler.x + 210 + (frame / FPS) * zoom, ruler.y + ruler.height / 2);
  await page.waitForFunction((t) => Math.abs(Number(document.querySelector('[role="slider"][aria-label="Time"]')?.getAttribute('aria-valuenow')) - t) < 1e-3, frame / FPS);
  await frames(page, 3);
}

/** The viewport canvas as a PNG data URL. */
function capture(page) {
  return page.evaluate(() => document.querySelector('.viewport canvas').toDataURL('image/png'));
}

/**
 * In the page: crops both frames to the object and what changed between them (with a margin),
 * and draws them side by side under a title. Returns a PNG data URL.
 */
async function compose({ muted, active, colour, title }) {
  const load = (src) => new Promise((resolve) => {
    const image = new Image();
    image.onload = () => resolve(image);
    image.src = src;
  });
  const [a, b] = await Promise.all([load(muted), load(active)]);
  const pixels = (image) => {
    const c = document.createElement('canvas');
    c.width = image.width;
    c.height = image.height;
    const g = c.getContext('2d');
    g.drawImage(image, 0, 0);
    return g.getImageData(0, 0, c.width, c.height).data;
  };
  const pa = pixels(a), pb = pixels(b);
  const w = a.width, h = a.height;
  const isObject = (d, i) => {
    const r = d[i], g = d[i + 1], bl = d[i + 2];
    return colour === 'red' ? r > 110 && r > 2 * g && r > 2 * bl
      : colour === 'blue' ? bl > 110 && bl > r + 50 && bl > g + 20
      : r > 90 && g > 0.72 * r && g < 1.05 * r && bl < 0.5 * g;
  };
  let minX = w, minY = h, maxX = 0, maxY = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = 4 * (y * w + x);
      const changed = Math.abs(pa[i] - pb[i]) + Math.abs(pa[i + 1] - pb[i + 1]) + Math.abs(pa[i + 2] - pb[i + 2]) > 30;
      if (!changed && !isObject(pa, i) && !isObject(pb, i)) continue;
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
    }
  }
  // A 4:3 crop around it, at least 240 px tall.
  const margin = 0.35 * Math.max(maxX - minX, maxY - minY) + 20;
  let cw = maxX - minX + 2 * margin, ch = maxY - minY + 2 * margin;
  if (cw < (4 / 3) * ch) cw = (4 / 3) * ch;
  else ch = (3 / 4) * cw;
  ch = Math.max(ch, 240);
  cw = Math.max(cw, 320);
  const cx = Math.min(Math.max((minX + maxX) / 2, cw / 2), w - cw / 2);
  const cy = Math.min(Math.max((minY + maxY) / 2, ch / 2), h - ch / 2);
  const sx = cx - cw / 2, sy = cy - ch / 2;
  const panel = 400, panelH = 300, head = 34, label = 22;
  const out = document.createElement('canvas');
  out.width = 2 * panel + 10;
  out.height = head + label + panelH;
  const g = out.getContext('2d');
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, out.width, out.height);
  g.fillStyle = '#1d2430';
  g.font = 'bold 17px sans-serif';
  g.fillText(title, 10, 23);
  g.font = '14px sans-serif';
  g.fillStyle = '#5b6472';
  g.fillText('track muted', 10, head + 15);
  g.fillText('preset playing', panel + 20, head + 15);
  g.drawImage(a, sx, sy, cw, ch, 0, head + label, panel, panelH);
  g.drawImage(b, sx, sy, cw, ch, panel + 10, head + label, panel, panelH);
  return out.toDataURL('image/png');
}
