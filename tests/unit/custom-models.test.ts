import { beforeAll, describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { compileScene } from '../../src/engine/compile';
import { objectBox } from '../../src/engine/model-box';
import type { CustomModel } from '../../src/engine/schema';
import { customModelOf, MODEL_SIZE, parseModel } from '../../src/io/model-import';
import { missingModels, putModel, sha256Hex } from '../../src/io/model-store';
import { encodeSceneHash, parseSceneHash } from '../../src/io/share-link';
import { addCustomObject } from '../../src/store/model-edits';
import { object, rawScene, restore } from './helpers/scene';
import { parseScene } from '../../src/io/restore';

// Node has Blob but no FileReader; GLTFExporter's binary mode needs only readAsArrayBuffer.
beforeAll(() => {
  if (typeof globalThis.FileReader === 'undefined') {
    (globalThis as Record<string, unknown>).FileReader = class {
      result: ArrayBuffer | null = null;
      onloadend: (() => void) | null = null;
      readAsArrayBuffer(blob: Blob) {
        void blob.arrayBuffer().then((buffer) => {
          this.result = buffer;
          this.onloadend?.();
        });
      }
    };
  }
});

/** A two-part model, off-centre and large: a 4×2×1 box with a cone on top, moved to (10, 5, 0). */
async function sampleGlb(): Promise<ArrayBuffer> {
  const root = new THREE.Group();
  root.position.set(10, 5, 0);
  root.add(new THREE.Mesh(new THREE.BoxGeometry(4, 2, 1), new THREE.MeshStandardMaterial({ color: '#ff0000' })));
  const cone = new THREE.Mesh(new THREE.ConeGeometry(0.5, 1, 12), new THREE.MeshStandardMaterial({ color: '#00ff00' }));
  cone.position.y = 1.5;
  root.add(cone);
  return (await new GLTFExporter().parseAsync(root, { binary: true })) as ArrayBuffer;
}

const HASH_A = 'a'.repeat(64);
const HASH_B = 'b'.repeat(64);
const customOf = (hash: string): CustomModel => ({ hash, file: `${hash[0]}.glb`, min: [-0.6, -0.45, -0.15], max: [0.6, 0.45, 0.15] });

describe('custom models', () => {
  it('normalises a model: merged, centred, largest side MODEL_SIZE, one material per part; the same bytes give the same box', async () => {
    const bytes = await sampleGlb();
    const model = await parseModel(bytes, 'sample.glb');
    const again = await parseModel(bytes, 'sample.glb');
    expect(model.box).toEqual(again.box);
    expect(model.materials).toHaveLength(2);
    expect(model.geometry.groups).toHaveLength(2);
    const size = model.box.max.map((v, a) => v - model.box.min[a]!);
    expect(Math.max(...size)).toBeCloseTo(MODEL_SIZE, 3);
    // 4 wide, 3 tall (box 2 + cone 1), 1 deep → scaled by 1.2 / 4
    expect(size[1]).toBeCloseTo(3 * (MODEL_SIZE / 4), 3);
    for (let a = 0; a < 3; a++) expect(model.box.min[a]! + model.box.max[a]!).toBeCloseTo(0, 3);
  });

  it('refuses broken and foreign files with a message', async () => {
    await expect(parseModel(new TextEncoder().encode('hello world').buffer, 'notes.glb')).rejects.toThrow(/neither a binary glTF/);
    const bytes = await sampleGlb();
    await expect(parseModel(bytes.slice(0, 200), 'cut.glb')).rejects.toThrow(/could not be read as glTF/);
    const external = JSON.stringify({ asset: { version: '2.0' }, buffers: [{ uri: 'mesh.bin', byteLength: 36 }], bufferViews: [{ buffer: 0, byteLength: 36 }], accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }], meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }], nodes: [{ mesh: 0 }], scenes: [{ nodes: [0] }], scene: 0 });
    await expect(parseModel(new TextEncoder().encode(external).buffer, 'split.gltf')).rejects.toThrow('(model): “split.gltf” refers to files beside it (buffers[0] “mesh.bin”); export it as .glb, or as .gltf with embedded data');
  });

  it('hashes content with SHA-256', async () => {
    expect(await sha256Hex(new TextEncoder().encode('abc'))).toBe('ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad');
    const bytes = await sampleGlb();
    expect(await sha256Hex(bytes)).toBe(await sha256Hex(bytes.slice(0)));
  });

  it('a custom object stands on the floor, its lattice sized to its box, and travels in links', async () => {
    const model = await parseModel(await sampleGlb(), 'sample.glb');
    const custom = customModelOf(HASH_A, 'sample.glb', model);
    const { doc, objectId } = addCustomObject(restore(rawScene({ objects: [object('floor', 'floor')] })), custom, 'Sample');
    const added = doc.objects.find((o) => o.id === objectId)!;
    expect(added.position[1]).toBeCloseTo(-custom.min[1], 6);
    expect(objectBox(added)).toEqual({ min: custom.min, max: custom.max });
    expect(compileScene(doc).objects[1]!.box).toEqual({ min: custom.min, max: custom.max });
    const linked = parseSceneHash(encodeSceneHash(doc));
    expect(linked.ok && linked.doc).toEqual(restore(doc));
  });

  it('the restore path checks a custom model reference, dropping an object whose reference is broken', () => {
    const bad = (extra: Record<string, unknown>) => {
      const result = parseScene(rawScene({ objects: [object('m', 'custom', extra)] }));
      if (!result.ok) throw new Error(result.errors.join('\n'));
      return result.warnings;
    };
    expect(bad({})).toEqual(['objects[0].custom: a custom model needs its hash, file name and box; dropped object "m"']);
    expect(bad({ custom: { ...customOf(HASH_A), hash: 'xyz' } })[0]).toMatch(/^objects\[0\]\.custom\.hash: expected a SHA-256 in hex.*; dropped object "m"$/);
    expect(bad({ custom: { ...customOf(HASH_A), max: [0.6, -1, 0.15] } })).toEqual(['objects[0].custom.max[1]: expected the box to be larger than its min; dropped object "m"']);
    expect(bad({ custom: customOf(HASH_A) })).toEqual([]);
  });

  it('names the models this browser lacks, once per model; placeholders keep the box', async () => {
    await putModel({ hash: HASH_A, file: 'a.glb', bytes: new ArrayBuffer(4) }).catch(() => undefined); // no IndexedDB in Node: kept in memory
    const doc = restore(rawScene({
      objects: [object('one', 'custom', { custom: customOf(HASH_A) }), object('two', 'custom', { custom: customOf(HASH_B) }), object('three', 'custom', { custom: customOf(HASH_B) })],
    }));
    expect(await missingModels(doc)).toEqual([{ index: 1, file: 'b.glb', hash: HASH_B }]);
    // The engine never needs the file: a placeholder object evaluates with the stored box.
    expect(compileScene(doc).objects[2]!.box).toEqual({ min: customOf(HASH_B).min, max: customOf(HASH_B).max });
  });
});
