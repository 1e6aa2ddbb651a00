// Broken JSON that nests too deep for jsonc-parser's recursion still gets a message with its
// position (io/json-error.ts, io/json-depth.ts), in files and in links alike.
import { describe, expect, it } from 'vitest';
import { zlibSync } from 'fflate';
import { excessNestingOffset, MAX_JSON_TEXT_DEPTH } from '../../src/io/json-depth';
import { describeJsonError } from '../../src/io/json-error';
import { parseScene } from '../../src/io/restore';
import { parseSceneHash, toBase64Url } from '../../src/io/share-link';

const brackets = '['.repeat(100 * 1024);
const errorsOf = (text: string) => {
  const result = parseScene(text);
  if (result.ok) throw new Error('expected the document to be refused');
  return result.errors;
};

describe('deeply nested broken JSON', () => {
  it('100 KB of "[" gets the depth and where it passes the limit, without throwing', () => {
    expect(MAX_JSON_TEXT_DEPTH).toBe(512);
    expect(() => describeJsonError(brackets, 'Unexpected end of JSON input')).not.toThrow();
    expect(describeJsonError(brackets, 'Unexpected end of JSON input')).toBe('nested more than 512 levels deep at line 1, column 513');
    expect(errorsOf(brackets)).toEqual(['(document): is not valid JSON: nested more than 512 levels deep at line 1, column 513']);
  });

  it('counts lines and columns to the bracket that goes too deep', () => {
    const text = '{"format": "sway-scene",\n  "objects": ' + '[{"a":'.repeat(300);
    // The top object is level 1, then each '[{"a":' (from column 14) opens two: level 513 is the 256th "{".
    expect(describeJsonError(text, 'x')).toBe(`nested more than 512 levels deep at line 2, column ${14 + 6 * 255 + 1}`);
  });

  it('brackets inside strings do not count, escaped quotes included', () => {
    const inString = `["${'['.repeat(2000)}\\"${'{'.repeat(2000)}", 1`;
    expect(excessNestingOffset(inString)).toBe(-1);
    expect(describeJsonError(inString, 'x')).toBe('a closing ] was expected at line 1, column 4009');
    // An escaped backslash ends its escape: the quote after it closes the string.
    expect(excessNestingOffset(`["\\\\"${'['.repeat(600)}`)).toBe(5 + 511);
  });

  it('an error before the depth limit is reported as itself', () => {
    const text = '{"format": "sway-scene", "version": NaN, "objects": ' + brackets;
    expect(errorsOf(text)).toEqual(['(document): is not valid JSON: unexpected "NaN" at line 1, column 37 (JSON has no NaN or Infinity: write a number)']);
  });

  it('nesting within the limit reads as before', () => {
    expect(describeJsonError('['.repeat(100), 'x')).toBe('a closing ] was expected at line 1, column 101');
  });

  it('a link carrying 100 KB of "[" gets the same message', () => {
    const hash = '#scene=' + toBase64Url(zlibSync(new TextEncoder().encode(brackets)));
    const result = parseSceneHash(hash);
    expect(result.ok).toBe(false);
    expect(!result.ok && result.errors).toEqual(['(document): is not valid JSON: nested more than 512 levels deep at line 1, column 513']);
  });
});
