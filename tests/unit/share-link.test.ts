import { describe, expect, it } from 'vitest';
import { zlibSync } from 'fflate';
import { compactScene } from '../../src/io/compact';
import { loadDemoScene } from '../../src/io/demo';
import {
  decodeSceneHash,
  encodeSceneHash,
  makeShareLink,
  MAX_SHARE_URL_CHARS,
  parseSceneHash,
  toBase64Url,
} from '../../src/io/share-link';
import { stressSceneInput } from '../fixtures/stress-scene';
import { restore } from './helpers/scene';

const BASE = 'http://127.0.0.1:5173/';
const demos = { demo: loadDemoScene(), 'stress 10': restore(stressSceneInput(10, 2)) };

const errorOf = (hash: string) => {
  const result = parseSceneHash(hash);
  if (result.ok) throw new Error('expected the link to be refused');
  return result.errors.join('\n');
};

describe('share links', () => {
  for (const [name, doc] of Object.entries(demos)) {
    it(`round trip equals the document: ${name}`, () => {
      const result = parseSceneHash(encodeSceneHash(doc));
      expect(result.ok && result.warnings).toEqual([]);
      expect(result.ok && result.doc).toEqual(doc);
    });
  }

  it('keeps the bundled demo under 1,500 characters of link', () => {
    const link = makeShareLink(demos.demo, BASE);
    expect(link.ok).toBe(true);
    if (link.ok) expect(link.url.length).toBeLessThan(1500);
    console.log(`demo link: ${link.ok ? link.url.length : '-'} characters (hash ${encodeSceneHash(demos.demo).length})`);
  });

  it('strips defaults and restores them exactly', () => {
    const compact = compactScene(demos.demo) as { objects: Record<string, unknown>[]; tracks: { graphId?: unknown; muted?: unknown; clips: Record<string, unknown>[] }[] };
    const floor = compact.objects[0]!;
    expect(floor).not.toHaveProperty('rotation');
    expect(floor).not.toHaveProperty('scale');
    expect(compact.tracks[0]).not.toHaveProperty('graphId');
    expect(compact.tracks[0]).not.toHaveProperty('muted');
    const fishPath = compact.tracks[2]!.clips[0]!;
    expect(fishPath).not.toHaveProperty('direction');
    expect(fishPath).not.toHaveProperty('easing');
    expect(fishPath.params).toEqual({ pathId: 'swim-path', rotateToPath: true });
    // what differs from a default stays
    expect(compact.tracks[0]!.clips[0]!.easing).toEqual({ mode: 'none' });
    expect(restore(compact)).toEqual(demos.demo);
  });

  it('refuses a truncated link', () => {
    const hash = encodeSceneHash(demos.demo);
    for (const cut of [hash.length - 1, hash.length - 7, Math.floor(hash.length / 2), 12]) {
      expect(errorOf(hash.slice(0, cut))).toMatch(/cut short|damaged/);
    }
    expect(errorOf(hash.slice(0, hash.length - 40))).toMatch(/cut short/);
  });

  it('refuses every single changed character (bit flips) with a message', () => {
    const hash = encodeSceneHash(demos.demo);
    const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
    for (let i = '#scene='.length; i < hash.length - 1; i += 7) {
      const c = hash[i]!;
      const flipped = alphabet[(alphabet.indexOf(c) ^ 1) % 64]!; // flips the lowest of its six bits
      const result = parseSceneHash(hash.slice(0, i) + flipped + hash.slice(i + 1));
      expect(result.ok, `position ${i}`).toBe(false);
      if (!result.ok) expect(result.errors[0]).toMatch(/^\(link\)|^\(document\)|^format|^objects|^tracks/);
    }
  });

  it('names a wrong prefix, foreign characters and data that is not a scene link', () => {
    const hash = encodeSceneHash(demos.demo);
    expect(errorOf(hash.replace('#scene=', '#scene:'))).toMatch(/expected the address to end in "#scene=…"/);
    expect(errorOf('#scene=')).toMatch(/empty/);
    expect(errorOf(hash.slice(0, 30) + '%20' + hash.slice(30))).toMatch(/character 24 .* is "%"/);
    expect(errorOf('#scene=' + toBase64Url(new TextEncoder().encode('{"format":"sway-scene"}')))).toMatch(/not zlib-compressed/);
    // well-formed link of something that is not a scene: the restore path names it
    expect(errorOf('#scene=' + toBase64Url(zlibSync(new TextEncoder().encode('[1,2]'))))).toMatch(/expected an object/);
  });

  it('refuses a decompression bomb, naming the limit (its time is a bench line: refuse bomb link)', () => {
    const zeros = new Uint8Array(24 * 1024 * 1024); // 24 MB of zeros deflate to ~24 KB
    const hash = '#scene=' + toBase64Url(zlibSync(zeros, { level: 6 }));
    expect(errorOf(hash)).toMatch(/inflates to more than the 8 MB/);
  }, 30_000);

  it('offers a file for a scene too big for a link', () => {
    const big = restore(stressSceneInput(100, 20));
    const link = makeShareLink(big, BASE);
    expect(link.ok).toBe(false);
    if (!link.ok) {
      expect(link.length).toBeGreaterThan(MAX_SHARE_URL_CHARS);
      expect(link.error).toMatch(/Save it as a file instead/);
    }
  });

  it('refuses an oversize link before decoding it', () => {
    // Not base64 at all: decoded first, it would be refused for that. (Its speed: the bench's "refuse bomb link".)
    expect(errorOf('#scene=' + '!'.repeat(3 * 1024 * 1024))).toMatch(/more than the 2048.0 KB a link may be/);
  });

  it('a decoded link is plain text for the restore path', () => {
    const decoded = decodeSceneHash(encodeSceneHash(demos.demo));
    expect(decoded.ok && JSON.parse(decoded.text).format).toBe('sway-scene');
  });
});
