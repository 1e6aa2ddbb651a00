// Checks on a model's glTF JSON before three's GLTFLoader sees it, for what the loader would do
// badly: fetch a relative uri from Sway's own server (and read the HTML it gets back as vertex
// data), recurse through a deep node hierarchy until the stack overflows, or allocate what an
// accessor asks for. Pure functions over bytes and plain JSON, so they are tested in Node.
import { excessNestingOffset, MAX_JSON_TEXT_DEPTH } from './json-depth';
import { describeJsonError, lineAndColumn } from './json-error';

/** Far deeper than any exported character rig (a few dozen levels), far below a stack's reach. */
export const MAX_NODE_DEPTH = 256;
/** What all accessors together may ask for (decoded, a 32 MB file rarely needs a tenth of this). */
export const MAX_ACCESSOR_BYTES = 256 * 1024 * 1024;

export type GltfJson = { ok: true; json: Record<string, unknown> } | { ok: false; problem: string };

const GLB_MAGIC = 0x46546c67; // "glTF", little-endian
const GLB_JSON_CHUNK = 0x4e4f534a; // "JSON"
const GLB_HEADER_BYTES = 12;

export const isGlb = (bytes: ArrayBuffer): boolean => bytes.byteLength >= 4 && new DataView(bytes).getUint32(0, true) === GLB_MAGIC;

/** The glTF JSON of a .gltf, or of a .glb's JSON chunk, parsed; or why it cannot be. */
export function readGltfJson(bytes: ArrayBuffer, file: string): GltfJson {
  const unreadable = (reason: string): GltfJson => ({ ok: false, problem: `(model): “${file}” could not be read as glTF: ${reason}` });
  let text: string;
  if (isGlb(bytes)) {
    const chunk = glbJsonChunk(bytes);
    if (typeof chunk !== 'string' || chunk === '') return unreadable(chunk === '' ? 'its binary container holds no JSON chunk' : chunk.problem);
    text = chunk;
  } else {
    text = new TextDecoder().decode(bytes);
    if (!/^\s*\{/.test(text.slice(0, 64))) return { ok: false, problem: `(model): “${file}” is neither a binary glTF (.glb) nor a glTF JSON (.gltf) file` };
  }
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch {
    return unreadable(`it is not valid JSON: ${describeJsonError(text, 'its text is damaged')}`);
  }
  const tooDeep = excessNestingOffset(text);
  if (tooDeep !== -1) {
    const { line, column } = lineAndColumn(text, tooDeep);
    return unreadable(`its JSON is nested more than ${MAX_JSON_TEXT_DEPTH} levels deep at line ${line}, column ${column}`);
  }
  if (!isRecord(json)) return unreadable('its JSON is not an object');
  return { ok: true, json };
}

/**
 * The JSON chunk's text, read as three's GLTFLoader reads it (the last JSON chunk counts; '' when
 * there is none), or why the container is broken.
 */
function glbJsonChunk(bytes: ArrayBuffer): string | { problem: string } {
  if (bytes.byteLength < GLB_HEADER_BYTES) return { problem: 'it is cut short (its binary header is incomplete)' };
  const view = new DataView(bytes);
  const version = view.getUint32(4, true);
  if (version < 2) return { problem: 'it is glTF 1.0 or older; Sway reads glTF 2.0' };
  const length = view.getUint32(8, true);
  if (length > bytes.byteLength) {
    return { problem: `it is cut short (it says it has ${length.toLocaleString('en-US')} bytes, the file has ${bytes.byteLength.toLocaleString('en-US')})` };
  }
  let text = '';
  for (let at = GLB_HEADER_BYTES; at < length; ) {
    if (at + 8 > length) return { problem: 'its binary container is damaged (a chunk header is cut short)' };
    const chunkLength = view.getUint32(at, true);
    const chunkType = view.getUint32(at + 4, true);
    at += 8;
    if (at + chunkLength > length) return { problem: 'its binary container is damaged (a chunk runs past the end of the file)' };
    if (chunkType === GLB_JSON_CHUNK) text = new TextDecoder().decode(new Uint8Array(bytes, at, chunkLength));
    at += chunkLength;
  }
  return text;
}

/** Why Sway will not hand this glTF JSON to the loader, or null when it may. */
export function gltfProblem(json: Record<string, unknown>, file: string): string | null {
  const named = `(model): “${file}”`;
  const version = isRecord(json.asset) ? json.asset.version : undefined;
  if (typeof version !== 'string') return `${named} could not be read as glTF: it does not say which glTF version it is`;
  if (!(Number.parseInt(version, 10) >= 2)) return `${named} could not be read as glTF: it is glTF ${version.slice(0, 12)}; Sway reads glTF 2.0`;

  const outside = externalReferences(json);
  if (outside.length) {
    const shown = outside.slice(0, 3).join(', ') + (outside.length > 3 ? ` and ${outside.length - 3} more` : '');
    return `${named} refers to files beside it (${shown}); export it as .glb, or as .gltf with embedded data`;
  }
  const nesting = nodeNesting(json.nodes);
  if (nesting === 'cycle') return `${named} could not be read as glTF: one of its nodes contains itself`;
  if (nesting > MAX_NODE_DEPTH) return `${named} nests its nodes more than ${MAX_NODE_DEPTH} levels deep`;
  const bytes = accessorBytes(json.accessors);
  if (bytes > MAX_ACCESSOR_BYTES) {
    return `${named} could not be read as glTF: its accessors ask for more memory than a model may use (${formatBytes(bytes)}, at most ${formatBytes(MAX_ACCESSOR_BYTES)})`;
  }
  return null;
}

// three's LoaderUtils.resolveURL keeps exactly these as they are; every other uri (a relative path,
// http(s), blob:, even '' or a number) is fetched, relative ones from the page's own server.
export const isDataUri = (uri: string): boolean => /^data:.*,.*$/i.test(uri);

/** Every buffer and image uri that is not a data: URI, as `buffers[0] “cube.bin”`. A .glb's BIN chunk has no uri. */
export function externalReferences(json: Record<string, unknown>): string[] {
  const found: string[] = [];
  for (const list of ['buffers', 'images'] as const) {
    const entries = json[list];
    if (!Array.isArray(entries)) continue;
    entries.forEach((entry, index) => {
      const uri = isRecord(entry) ? entry.uri : undefined;
      if (uri === undefined || (typeof uri === 'string' && isDataUri(uri))) return;
      const shown = typeof uri === 'string' ? uri.slice(0, 80) + (uri.length > 80 ? '…' : '') : String(uri);
      found.push(`${list}[${index}] “${shown}”`);
    });
  }
  return found;
}

/**
 * How many levels the deepest chain of nodes has (children within children), or 'cycle'. Walked
 * with an explicit stack; children that name no node are left to the loader to refuse.
 */
export function nodeNesting(nodes: unknown): number | 'cycle' {
  if (!Array.isArray(nodes)) return 0;
  const childrenOf = (index: number): unknown[] => {
    const node: unknown = nodes[index];
    return isRecord(node) && Array.isArray(node.children) ? node.children : [];
  };
  const isNode = (child: unknown): child is number => Number.isInteger(child) && (child as number) >= 0 && (child as number) < nodes.length;
  const OPEN = 1, DONE = 2;
  const state = new Uint8Array(nodes.length);
  /** Levels below and including each finished node. */
  const height = new Uint32Array(nodes.length);
  let deepest = 0;
  for (let root = 0; root < nodes.length; root++) {
    if (state[root]) continue;
    const path = [root];
    const cursor = [0];
    state[root] = OPEN;
    height[root] = 1;
    while (path.length) {
      const top = path.length - 1;
      const node = path[top]!;
      const children = childrenOf(node);
      if (cursor[top]! < children.length) {
        const child = children[cursor[top]!++];
        if (!isNode(child)) continue;
        if (state[child] === OPEN) return 'cycle';
        if (state[child] === DONE) {
          height[node] = Math.max(height[node]!, height[child]! + 1);
          deepest = Math.max(deepest, path.length + height[child]!);
        } else {
          state[child] = OPEN;
          height[child] = 1;
          path.push(child);
          cursor.push(0);
          deepest = Math.max(deepest, path.length);
        }
        if (deepest > MAX_NODE_DEPTH) return deepest;
        continue;
      }
      state[node] = DONE;
      path.pop();
      cursor.pop();
      const parent = path[path.length - 1];
      if (parent !== undefined) height[parent] = Math.max(height[parent]!, height[node]! + 1);
    }
    deepest = Math.max(deepest, height[root]!);
  }
  return deepest;
}

const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_COMPONENTS: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

/** The bytes all accessors ask for once decoded (one without a bufferView is allocated zeroed). */
export function accessorBytes(accessors: unknown): number {
  if (!Array.isArray(accessors)) return 0;
  let total = 0;
  for (const accessor of accessors) {
    if (!isRecord(accessor) || typeof accessor.count !== 'number' || !(accessor.count > 0)) continue;
    const size = (COMPONENT_BYTES[accessor.componentType as number] ?? 4) * (TYPE_COMPONENTS[accessor.type as string] ?? 1);
    total += accessor.count * size;
  }
  return total;
}

const formatBytes = (bytes: number): string =>
  bytes >= 1024 ** 3 ? `${(bytes / 1024 ** 3).toFixed(1)} GB` : `${Math.round(bytes / 1024 ** 2)} MB`;

const isRecord = (value: unknown): value is Record<string, unknown> => typeof value === 'object' && value !== null && !Array.isArray(value);
