// The checks on a model's glTF JSON before three's GLTFLoader sees it (io/gltf-checks.ts): no uri
// that would be fetched, no hierarchy deep enough to overflow the loader's recursion, no accessor
// asking for more memory than a model may use, and a .glb's container read as the loader reads it.
import { describe, expect, it } from 'vitest';
import { accessorBytes, gltfProblem, MAX_NODE_DEPTH, nodeNesting, readGltfJson } from '../../src/io/gltf-checks';
import { describeModelFailure, ModelError } from '../../src/io/model-errors';
import { parseModel } from '../../src/io/model-import';

const TRIANGLE = `data:application/octet-stream;base64,${Buffer.from(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer).toString('base64')}`;

/** A one-triangle glTF whose buffer is `uri` (null: a .glb's BIN chunk), with its nodes in a chain `depth` long. */
function gltf(uri: string | null = TRIANGLE, depth = 1, extra: Record<string, unknown> = {}): Record<string, unknown> {
  return {
    asset: { version: '2.0' },
    buffers: [uri === null ? { byteLength: 36 } : { uri, byteLength: 36 }],
    bufferViews: [{ buffer: 0, byteLength: 36 }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
    nodes: Array.from({ length: depth }, (_, i) => (i < depth - 1 ? { children: [i + 1] } : { mesh: 0 })),
    scenes: [{ nodes: [0] }],
    scene: 0,
    ...extra,
  };
}

const utf8 = (text: string) => new TextEncoder().encode(text).buffer as ArrayBuffer;

/** A .glb: header, JSON chunk (space-padded) and an optional BIN chunk. */
function glb(json: unknown, bin?: Uint8Array, claimedLength?: number): ArrayBuffer {
  const text = JSON.stringify(json);
  const jsonBytes = new TextEncoder().encode(text + ' '.repeat((4 - (text.length % 4)) % 4));
  const binLength = bin ? 8 + Math.ceil(bin.length / 4) * 4 : 0;
  const length = 12 + 8 + jsonBytes.length + binLength;
  const out = new Uint8Array(length);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, claimedLength ?? length, true);
  view.setUint32(12, jsonBytes.length, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(jsonBytes, 20);
  if (bin) {
    view.setUint32(20 + jsonBytes.length, Math.ceil(bin.length / 4) * 4, true);
    view.setUint32(24 + jsonBytes.length, 0x004e4942, true);
    out.set(bin, 28 + jsonBytes.length);
  }
  return out.buffer;
}

describe('glTF checks before loading', () => {
  it('refuses a buffer or image uri that is not a data: URI, naming the file and each uri', () => {
    expect(gltfProblem(gltf('cube.bin'), 'scene.gltf')).toBe(
      '(model): “scene.gltf” refers to files beside it (buffers[0] “cube.bin”); export it as .glb, or as .gltf with embedded data',
    );
    const many = gltf('https://example.com/cube.bin', 1, { images: [{ uri: 'tex.png' }, { bufferView: 0, mimeType: 'image/png' }, { uri: 'blob:http://127.0.0.1/x' }, { uri: '' }, { uri: 7 }] });
    expect(gltfProblem(many, 'many.gltf')).toBe(
      '(model): “many.gltf” refers to files beside it (buffers[0] “https://example.com/cube.bin”, images[0] “tex.png”, images[2] “blob:http://127.0.0.1/x” and 2 more); export it as .glb, or as .gltf with embedded data',
    );
    // three resolves " data:…" (leading space) as a relative path: it is refused too.
    expect(gltfProblem(gltf(` ${TRIANGLE}`), 'space.gltf')).toMatch(/refers to files beside it \(buffers\[0\] “ data:/);
  });

  it('accepts data: URIs, an image in a bufferView, and a .glb buffer without uri', () => {
    expect(gltfProblem(gltf(TRIANGLE, 1, { images: [{ uri: 'data:image/png;base64,iVBORw0KGgo=' }, { bufferView: 0, mimeType: 'image/png' }] }), 'inline.gltf')).toBeNull();
    const read = readGltfJson(glb(gltf(null), new Uint8Array(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer)), 'binary.glb');
    expect(read.ok).toBe(true);
    expect(read.ok && gltfProblem(read.json, 'binary.glb')).toBeNull();
  });

  it('reads the JSON chunk of a .glb, so its uris are checked too', () => {
    const read = readGltfJson(glb(gltf('cube.bin')), 'outside.glb');
    expect(read.ok && gltfProblem(read.json, 'outside.glb')).toMatch(/^\(model\): “outside\.glb” refers to files beside it \(buffers\[0\] “cube\.bin”\)/);
  });

  it('refuses a hierarchy deeper than the limit, walked without recursion, and a node inside itself', () => {
    expect(MAX_NODE_DEPTH).toBe(256);
    expect(nodeNesting(gltf(TRIANGLE, 256).nodes)).toBe(256);
    expect(gltfProblem(gltf(TRIANGLE, 256), 'ok.gltf')).toBeNull();
    expect(gltfProblem(gltf(TRIANGLE, 257), 'deep.gltf')).toBe('(model): “deep.gltf” nests its nodes more than 256 levels deep');
    expect(() => nodeNesting(gltf(TRIANGLE, 100_000).nodes)).not.toThrow();
    expect(gltfProblem(gltf(TRIANGLE, 10_000), 'deep.gltf')).toBe('(model): “deep.gltf” nests its nodes more than 256 levels deep');
    // Children listed before their parents, and a node reached twice: the deepest chain counts.
    const shuffled = [{ children: [] }, { children: [0] }, { children: [1, 0] }, { children: [2] }];
    expect(nodeNesting(shuffled)).toBe(4);
    expect(nodeNesting([{ children: [1] }, { children: [2] }, { children: [0] }])).toBe('cycle');
    expect(gltfProblem(gltf(TRIANGLE, 1, { nodes: [{ children: [0] }] }), 'loop.gltf')).toBe('(model): “loop.gltf” could not be read as glTF: one of its nodes contains itself');
    expect(nodeNesting([{ children: [5, -1, 'x', 1.5] }])).toBe(1);
  });

  it('refuses accessors that ask for more memory than a model may use', () => {
    const huge = gltf(TRIANGLE, 1, { accessors: [{ componentType: 5126, count: 536_870_912, type: 'VEC3' }] });
    expect(accessorBytes(huge.accessors)).toBe(6 * 1024 ** 3);
    expect(gltfProblem(huge, 'huge.gltf')).toBe('(model): “huge.gltf” could not be read as glTF: its accessors ask for more memory than a model may use (6.0 GB, at most 256 MB)');
  });

  it('says in words why JSON or a container cannot be read', () => {
    expect(readGltfJson(utf8('{"asset": {"version": "2.0"},\n "nodes": [1, 2,]}'), 'comma.gltf')).toEqual({
      ok: false,
      problem: '(model): “comma.gltf” could not be read as glTF: it is not valid JSON: a value was expected at line 2, column 17',
    });
    expect(readGltfJson(utf8(`{"asset": ${'['.repeat(100_000)}`), 'brackets.gltf')).toEqual({
      ok: false,
      problem: '(model): “brackets.gltf” could not be read as glTF: it is not valid JSON: nested more than 512 levels deep at line 1, column 522',
    });
    const valid = `{"asset": {"version": "2.0"}, "extras": ${'['.repeat(600)}${']'.repeat(600)}}`;
    expect(readGltfJson(utf8(valid), 'extras.gltf')).toMatchObject({ ok: false, problem: expect.stringContaining('its JSON is nested more than 512 levels deep at line 1, column 552') });
    const whole = glb(gltf(null));
    expect(readGltfJson(whole.slice(0, 40), 'half.glb')).toEqual({
      ok: false,
      problem: `(model): “half.glb” could not be read as glTF: it is cut short (it says it has ${whole.byteLength} bytes, the file has 40)`,
    });
    expect(readGltfJson(glb(gltf(null), undefined, 4000).slice(0, 24), 'x.glb')).toMatchObject({ ok: false, problem: expect.stringContaining('it is cut short') });
    expect(readGltfJson(utf8('hello'), 'notes.gltf')).toEqual({ ok: false, problem: '(model): “notes.gltf” is neither a binary glTF (.glb) nor a glTF JSON (.gltf) file' });
    expect(gltfProblem({ asset: { version: '1.0' } }, 'old.gltf')).toBe('(model): “old.gltf” could not be read as glTF: it is glTF 1.0; Sway reads glTF 2.0');
    expect(gltfProblem({ nodes: [] }, 'bare.gltf')).toBe('(model): “bare.gltf” could not be read as glTF: it does not say which glTF version it is');
  });
});

describe('model failures in words', () => {
  it('maps low-level errors to sentences that keep the file name, never the engine text alone', () => {
    const say = (error: unknown) => describeModelFailure(error, 'm.glb');
    expect(say(new RangeError('Invalid typed array length: 6442450944'))).toBe('(model): “m.glb” could not be read as glTF: its accessors ask for more memory than a model may use');
    expect(say(new RangeError('Array buffer allocation failed'))).toMatch(/more memory than a model may use$/);
    // The same engine text for a small length means a view that runs past its buffer.
    expect(say(new RangeError('Invalid typed array length: 9000'))).toMatch(/do not fit inside their buffers$/);
    expect(say(new RangeError('Maximum call stack size exceeded'))).toBe('(model): “m.glb” could not be read as glTF: it nests its parts too deep to read');
    expect(say(new RangeError('Offset is outside the bounds of the DataView'))).toMatch(/do not fit inside their buffers$/);
    expect(say(new TypeError("Cannot read properties of undefined (reading 'count')"))).toMatch(/it refers to parts it does not have, or has parts of the wrong kind$/);
    expect(say(new SyntaxError('Unexpected token } in JSON at position 3'))).toMatch(/it is not valid JSON$/);
    expect(say(new Error('THREE.GLTFLoader: No DRACOLoader instance provided.'))).toMatch(/Draco compression, which Sway does not read$/);
    expect(say(new Error('something odd'))).toBe('(model): “m.glb” could not be read as glTF: Sway hit a problem it does not know (something odd)');
    expect(say('a string')).toBe('(model): “m.glb” could not be read as glTF: Sway hit a problem it does not know (a string)');
    expect(say(new ModelError('(model): “m.glb” holds no mesh'))).toBe('(model): “m.glb” holds no mesh');
  });

  it('parseModel refuses before loading, with a ModelError in words', async () => {
    const bytes = (json: unknown) => utf8(JSON.stringify(json));
    await expect(parseModel(bytes(gltf('cube.bin')), 'scene.gltf')).rejects.toThrow(new ModelError('(model): “scene.gltf” refers to files beside it (buffers[0] “cube.bin”); export it as .glb, or as .gltf with embedded data'));
    await expect(parseModel(bytes(gltf(TRIANGLE, 10_000)), 'deep.gltf')).rejects.toThrow('(model): “deep.gltf” nests its nodes more than 256 levels deep');
    // An accessor past the end of its buffer: the loader's RangeError, in words. (A .glb: in Node,
    // three's FileLoader, which a data: URI goes through, fails on ProgressEvent.)
    const triangle = new Uint8Array(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer);
    const past = gltf(null, 1, { accessors: [{ bufferView: 0, componentType: 5126, count: 3000, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }] });
    const error = await parseModel(glb(past, triangle), 'past.glb').catch((e: unknown) => e);
    expect(error).toBeInstanceOf(ModelError);
    expect((error as Error).message).toBe('(model): “past.glb” could not be read as glTF: its accessors or buffer views do not fit inside their buffers');
    expect((error as Error).message).not.toMatch(/RangeError|Invalid typed array|bounds/);
  });
});
