// Share links: the document, defaults left out, zlib-compressed (fflate) and base64url-encoded into
// the URL's hash fragment (`#scene=…`), so no server ever sees it. Reading a link inflates it as a
// stream with a hard output bound (a decompression bomb is refused after at most one chunk past the
// bound), checks the zlib checksum, then hands the text to parseScene like any file.
import { Unzlib, zlibSync, strToU8 } from 'fflate';
import type { SceneDoc } from '../engine/schema';
import { compactScene } from './compact';
import { MAX_DOCUMENT_BYTES, parseScene, type ParseResult } from './restore';

export const LINK_PREFIX = '#scene=';
/** Past this many characters of URL a link is uncomfortable to paste or send: offer a file. */
export const MAX_SHARE_URL_CHARS = 32 * 1024;
/** Links read from the address bar may be longer than we make them, up to Chromium's URL limit. */
export const MAX_READ_LINK_CHARS = 2 * 1024 * 1024;
/** The inflated document may be no larger than a scene file may be. */
export const MAX_INFLATED_BYTES = MAX_DOCUMENT_BYTES;
const INPUT_CHUNK = 1024;

export type EncodeResult =
  | { ok: true; hash: string; url: string }
  | { ok: false; length: number; error: string };

/** The `#scene=…` fragment for a document. */
export function encodeSceneHash(doc: SceneDoc): string {
  const json = JSON.stringify(compactScene(doc));
  return LINK_PREFIX + toBase64Url(zlibSync(strToU8(json), { level: 9, mem: 8 }));
}

/** A full link for the document on top of `base` (the page's address without its fragment). */
export function makeShareLink(doc: SceneDoc, base: string): EncodeResult {
  const hash = encodeSceneHash(doc);
  const url = base.replace(/#.*$/, '') + hash;
  if (url.length > MAX_SHARE_URL_CHARS) {
    return {
      ok: false,
      length: url.length,
      error: `This scene makes a link of ${formatChars(url.length)}, more than the ${formatChars(MAX_SHARE_URL_CHARS)} a link can comfortably carry. Save it as a file instead.`,
    };
  }
  return { ok: true, hash, url };
}

export const formatChars = (n: number) => (n < 10_000 ? `${n.toLocaleString('en-US')} characters` : `${(n / 1024).toFixed(1)} KB`);

export type DecodeResult = { ok: true; text: string } | { ok: false; error: string };

/** Whether a URL fragment is meant to carry a scene (so a bad one is reported rather than ignored). */
export const isSceneHash = (hash: string) => /^#scene[=:]?/i.test(hash);

/** The document text in a `#scene=…` fragment, or what is wrong with it. Never throws. */
export function decodeSceneHash(hash: string): DecodeResult {
  if (!hash.startsWith(LINK_PREFIX)) {
    return fail(`(link): expected the address to end in "${LINK_PREFIX}…", got "${clip(hash)}"`);
  }
  const payload = hash.slice(LINK_PREFIX.length);
  if (payload.length === 0) return fail('(link): the scene after "#scene=" is empty');
  if (payload.length > MAX_READ_LINK_CHARS) {
    return fail(`(link): is ${formatChars(payload.length)} long, more than the ${formatChars(MAX_READ_LINK_CHARS)} a link may be`);
  }
  const bad = /[^A-Za-z0-9_-]/.exec(payload);
  if (bad) {
    return fail(`(link): character ${bad.index + 1} of the scene is "${bad[0]}", which a Sway link never contains (A–Z, a–z, 0–9, "-" and "_"); was the link changed?`);
  }
  if (payload.length % 4 === 1) return fail(truncated());
  const bytes = fromBase64Url(payload);
  if (bytes.length < 6 || (bytes[0]! & 0x0f) !== 8 || ((bytes[0]! << 8) | bytes[1]!) % 31 !== 0) {
    return fail('(link): does not start like a Sway scene link (its data is not zlib-compressed); was it made by Sway?');
  }
  return inflateBounded(bytes, MAX_INFLATED_BYTES);
}

/** Decodes a fragment and reads it through the one restore path. */
export function parseSceneHash(hash: string): ParseResult {
  const decoded = decodeSceneHash(hash);
  return decoded.ok ? parseScene(decoded.text) : { ok: false, errors: [decoded.error] };
}

/** Inflates zlib data in small input chunks, stopping as soon as the output passes `limit`. */
export function inflateBounded(bytes: Uint8Array, limit: number): DecodeResult {
  const chunks: Uint8Array[] = [];
  let total = 0;
  let tooBig = false;
  let a = 1;
  let b = 0;
  const stream = new Unzlib((chunk) => {
    if (tooBig) return;
    total += chunk.length;
    if (total > limit) {
      tooBig = true;
      return;
    }
    chunks.push(chunk);
    // Adler-32 of the output (fflate does not check the zlib trailer): catches a changed character.
    for (let i = 0; i < chunk.length; ) {
      const end = Math.min(chunk.length, i + 3800);
      for (; i < end; i++) {
        a += chunk[i]!;
        b += a;
      }
      a %= 65521;
      b %= 65521;
    }
  });
  try {
    for (let offset = 0; offset < bytes.length && !tooBig; offset += INPUT_CHUNK) {
      const end = Math.min(bytes.length, offset + INPUT_CHUNK);
      stream.push(bytes.subarray(offset, end), end === bytes.length);
    }
  } catch (error) {
    const message = (error as Error).message;
    if (/unexpected EOF/i.test(message)) return fail(truncated());
    return fail(`(link): is damaged (${message}); was a character of it changed?`);
  }
  if (tooBig) {
    return fail(`(link): inflates to more than the ${(limit / 1048576).toFixed(0)} MB a scene may be (a ${formatChars(bytes.length)} link); refused unread`);
  }
  const n = bytes.length;
  const expected = ((bytes[n - 4]! << 24) | (bytes[n - 3]! << 16) | (bytes[n - 2]! << 8) | bytes[n - 1]!) >>> 0;
  const actual = ((b << 16) | a) >>> 0;
  if (expected !== actual) return fail('(link): is damaged: its checksum does not match its contents; was a character of it changed?');
  const out = new Uint8Array(total);
  let at = 0;
  for (const chunk of chunks) {
    out.set(chunk, at);
    at += chunk.length;
  }
  try {
    return { ok: true, text: new TextDecoder('utf-8', { fatal: true }).decode(out) };
  } catch {
    return fail('(link): its scene is not valid UTF-8 text');
  }
}

const fail = (error: string): DecodeResult => ({ ok: false, error });
const truncated = () => '(link): is cut short: the scene ends before its data does; was only part of the link copied?';
const clip = (s: string) => (s.length > 24 ? `${s.slice(0, 24)}…` : s);

export function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

export function fromBase64Url(text: string): Uint8Array {
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}
