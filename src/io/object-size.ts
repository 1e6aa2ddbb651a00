// Byte sizes for the document limits. The size limit for a document that arrives already parsed (an object, not text: a paste, a
// future API), counted the way the text limit is: the UTF-8 bytes its JSON would take. Counted
// without building the JSON, iteratively (no stack to overflow), stopping once past the limit.

export type ObjectSize = { bytes: number } | { tooDeep: true; path: string };

/** Bytes of `JSON.stringify(value)` (escapes not counted), or the first path nested deeper than `maxDepth` (a cycle is). */
export function jsonByteLength(value: unknown, limit: number, maxDepth: number): ObjectSize {
  let bytes = 0;
  const stack: { value: unknown; depth: number; path: string }[] = [{ value, depth: 0, path: '' }];
  while (stack.length > 0 && bytes <= limit) {
    const { value: item, depth, path } = stack.pop()!;
    if (typeof item === 'string') bytes += utf8Length(item, limit) + 2;
    else if (typeof item === 'number') bytes += String(item).length;
    else if (typeof item === 'boolean') bytes += item ? 4 : 5;
    else if (item === null) bytes += 4;
    else if (typeof item === 'object') {
      if (depth >= maxDepth) return { tooDeep: true, path: path || '(document)' };
      if (Array.isArray(item)) {
        bytes += 2 + Math.max(0, item.length - 1);
        for (let i = item.length - 1; i >= 0; i--) stack.push({ value: item[i], depth: depth + 1, path: `${path}[${i}]` });
      } else {
        const keys = Object.keys(item);
        bytes += 2 + Math.max(0, keys.length - 1);
        for (const key of keys) {
          bytes += utf8Length(key, limit) + 3;
          stack.push({ value: (item as Record<string, unknown>)[key], depth: depth + 1, path: path ? `${path}.${key}` : key });
        }
      }
    }
  }
  return { bytes };
}

/** UTF-8 byte length of `text`; past `cap` characters it is over any limit of `cap` bytes anyway, and its length is returned. */
export function utf8Length(text: string, cap: number): number {
  if (text.length > cap) return text.length;
  let bytes = 0;
  for (let i = 0; i < text.length; i++) {
    const code = text.charCodeAt(i);
    if (code < 0x80) bytes += 1;
    else if (code < 0x800) bytes += 2;
    else if (code >= 0xd800 && code < 0xdc00) {
      bytes += 4; // a surrogate pair: one four-byte character
      i++;
    } else bytes += 3;
  }
  return bytes;
}
