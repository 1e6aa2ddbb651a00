// How deep JSON text nests, found without recursion: readers that recurse (jsonc-parser, three's
// GLTFLoader) overflow the stack on text such as 100 KB of "[", so such text is measured first.

/** Deeper than any document Sway reads needs, shallow enough for a recursive reader's stack. */
export const MAX_JSON_TEXT_DEPTH = 512;

/**
 * The offset of the first "[" or "{" that opens level `limit + 1`, or -1 if the text never nests
 * that deep. Brackets inside strings do not count (escapes included); the text need not be valid.
 */
export function excessNestingOffset(text: string, limit = MAX_JSON_TEXT_DEPTH): number {
  let depth = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const char = text.charCodeAt(i);
    if (inString) {
      if (char === BACKSLASH) i++;
      else if (char === QUOTE) inString = false;
    } else if (char === QUOTE) {
      inString = true;
    } else if (char === OPEN_BRACKET || char === OPEN_BRACE) {
      if (++depth > limit) return i;
    } else if ((char === CLOSE_BRACKET || char === CLOSE_BRACE) && depth > 0) {
      depth--;
    }
  }
  return -1;
}

const QUOTE = 0x22, BACKSLASH = 0x5c, OPEN_BRACKET = 0x5b, CLOSE_BRACKET = 0x5d, OPEN_BRACE = 0x7b, CLOSE_BRACE = 0x7d;
