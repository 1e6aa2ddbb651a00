// The scene's JSON text, exactly JSON.stringify(doc), from cached pieces. Documents are immutable
// (an edit makes new objects along the path it changes and keeps the others, which is also how
// autosave knows a scene changed), so the text of each element of the document's lists (tracks,
// objects, paths, graphs, groups) and of the lists inside them (a track's clips, a graph's nodes)
// is kept until that element is replaced (issue 25: autosave's main-thread work per edit).
//
// scenePatch describes the same text for the storage worker, which keeps the pieces it was sent:
// literal fragments and runs of the inner lists' elements by id, with the text of only the pieces
// it does not hold yet. After an edit at the clip limit that is one clip's text, not 3 MB.
const pieces = new WeakMap<object, string>();
const pieceIds = new WeakMap<object, number>();
let nextPieceId = 0;

/** List elements this deep and shallower are cached: the document's lists (1) and those in their elements (2). */
const CACHED_DEPTH = 2;

export function sceneJson(doc: object): string {
  return objectJson(doc, 0);
}

// Each level is joined from an array, not concatenated with +=: a string built by thousands of +=
// is a rope, and flattening it (as IndexedDB and postMessage must) costs a hundred milliseconds.
function objectJson(value: object, depth: number): string {
  const members: string[] = [];
  for (const key of Object.keys(value)) {
    const text = valueJson((value as Record<string, unknown>)[key], depth);
    if (text !== undefined) members.push(`${JSON.stringify(key)}:${text}`); // undefined and functions are left out, as JSON.stringify does
  }
  return `{${members.join(',')}}`;
}

function valueJson(value: unknown, depth: number): string | undefined {
  if (!Array.isArray(value) || depth >= CACHED_DEPTH) return JSON.stringify(value);
  const items = new Array<string>(value.length);
  for (let i = 0; i < value.length; i++) items[i] = elementJson(value[i], depth + 1);
  return `[${items.join(',')}]`;
}

/** A plain object that is not a list, with no toJSON of its own: its text is its own, and cached. */
const isPiece = (item: unknown): item is object => item !== null && typeof item === 'object' && !Array.isArray(item) && !('toJSON' in item);

function elementJson(item: unknown, depth: number): string {
  if (!isPiece(item)) return JSON.stringify(item) ?? 'null';
  let text = pieces.get(item);
  if (text === undefined) {
    // Deepest cached pieces hold no cached lists: the native stringify writes them whole, and fast.
    text = depth >= CACHED_DEPTH ? JSON.stringify(item) : objectJson(item, depth);
    pieces.set(item, text);
  }
  return text;
}

/**
 * The text as parts: literal fragments (strings), and runs of pieces by id (an Int32Array of ids
 * stands for their texts joined by commas: a track's clips), with `define` giving the text of every
 * piece the receiver does not hold yet. The receiver keeps every piece it was sent; `reset` tells it
 * to forget them first (the sender starts over when the receiver holds far more than the scene uses).
 */
export interface ScenePatch {
  parts: (string | Int32Array)[];
  /** The new pieces: their ids, and their texts one after another in one string, each `lengths` long. */
  define: { ids: Int32Array; lengths: Int32Array; text: string };
  reset: boolean;
  /** The whole text's length, for the receiver to check what it assembled. */
  length: number;
}

/** The pieces a receiver holds, as the sender counts them. */
export interface HeldPieces {
  ids: Set<number>;
}

/** A list's run of piece ids, kept while the list is (a track's clips unchanged since the last write). */
const runs = new WeakMap<readonly unknown[], { ids: Int32Array; length: number }>();

export function scenePatch(doc: object, held: HeldPieces): ScenePatch {
  const parts: ScenePatch['parts'] = [];
  let length = 0;
  const defineIds: number[] = [];
  const defineTexts: string[] = [];
  let literal: string[] = [];
  let piecesInScene = 0;
  const text = (fragment: string) => {
    literal.push(fragment);
    length += fragment.length;
  };
  const run = (list: readonly object[]) => {
    let cached = runs.get(list);
    if (!cached) {
      const ids = new Int32Array(list.length);
      let runLength = Math.max(0, list.length - 1); // the commas
      for (let i = 0; i < list.length; i++) {
        const item = list[i]!;
        let id = pieceIds.get(item);
        if (id === undefined) pieceIds.set(item, (id = nextPieceId++));
        ids[i] = id;
        runLength += elementJson(item, CACHED_DEPTH).length;
      }
      runs.set(list, (cached = { ids, length: runLength }));
    }
    for (let i = 0; i < cached.ids.length; i++) {
      const id = cached.ids[i]!;
      if (held.ids.has(id)) continue;
      defineIds.push(id);
      defineTexts.push(elementJson(list[i], CACHED_DEPTH));
      held.ids.add(id);
    }
    if (literal.length > 0) parts.push(literal.join(''));
    literal = [];
    parts.push(cached.ids);
    length += cached.length;
    piecesInScene += cached.ids.length;
  };
  const object = (value: object, depth: number) => {
    text('{');
    let first = true;
    for (const key of Object.keys(value)) {
      const member = (value as Record<string, unknown>)[key];
      if (Array.isArray(member) && depth < CACHED_DEPTH) {
        text(`${first ? '' : ','}${JSON.stringify(key)}:[`);
        if (depth + 1 >= CACHED_DEPTH && member.length > 0 && member.every(isPiece)) run(member);
        else {
          member.forEach((item, i) => {
            if (i > 0) text(',');
            if (isPiece(item) && depth + 1 < CACHED_DEPTH) object(item, depth + 1);
            else text(elementJson(item, depth + 1));
          });
        }
        text(']');
      } else {
        const memberText = JSON.stringify(member);
        if (memberText === undefined) continue;
        text(`${first ? '' : ','}${JSON.stringify(key)}:${memberText}`);
      }
      first = false;
    }
    text('}');
  };
  object(doc, 0);
  if (literal.length > 0) parts.push(literal.join(''));
  // Pieces of documents long gone pile up in the receiver: start over when they outnumber the scene's.
  if (held.ids.size > 2 * piecesInScene + 1000) {
    held.ids.clear();
    return { ...scenePatch(doc, held), reset: true };
  }
  // One string and two number lists cross to the worker as three copies, not one per piece.
  const define = { ids: Int32Array.from(defineIds), lengths: Int32Array.from(defineTexts, (piece) => piece.length), text: defineTexts.join('') };
  return { parts, define, reset: false, length };
}

/** The receiver's side: adds the patch's pieces to `table` and assembles the text (null if a piece is missing or the length is wrong). */
export function applyScenePatch(patch: ScenePatch, table: Map<number, string>): string | null {
  if (patch.reset) table.clear();
  const { ids, lengths, text: defined } = patch.define;
  for (let i = 0, at = 0; i < ids.length; at += lengths[i]!, i++) table.set(ids[i]!, defined.slice(at, at + lengths[i]!));
  const texts = new Array<string>(patch.parts.length);
  for (let i = 0; i < patch.parts.length; i++) {
    const part = patch.parts[i]!;
    if (typeof part === 'string') {
      texts[i] = part;
      continue;
    }
    const items = new Array<string>(part.length);
    for (let j = 0; j < part.length; j++) {
      const pieceText = table.get(part[j]!);
      if (pieceText === undefined) return null;
      items[j] = pieceText;
    }
    texts[i] = items.join(',');
  }
  const text = texts.join('');
  return text.length === patch.length ? text : null;
}
