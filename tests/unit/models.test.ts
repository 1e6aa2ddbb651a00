// Checks the generated models in public/models against src/engine/model-catalog.json.
// Regenerate with `npm run models` (scripts/generate-models.ts, from src/render/model-recipes.ts).
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import catalog from '../../src/engine/model-catalog.json';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));

type Entry = { file: string; min: number[]; max: number[] };

function loadGlb(file: string): Promise<THREE.Group> {
  const bytes = readFileSync(`${ROOT}public/${file}`);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer, '', (gltf) => resolve(gltf.scene), reject);
  });
}

describe('model catalog', () => {
  it('lists exactly the bundled models and the Add menu primitives', () => {
    expect(Object.keys(catalog)).toEqual(['ball', 'duck', 'fish', 'floor', 'box', 'cylinder', 'cone', 'torus', 'capsule']);
  });
});

describe.each(Object.entries(catalog as Record<string, Entry>))('%s.glb', (name, entry) => {
  it('holds one mesh named after the model with position/normal/color', async () => {
    const scene = await loadGlb(entry.file);
    const meshes: THREE.Mesh[] = [];
    scene.traverse((o) => {
      if ((o as THREE.Mesh).isMesh) meshes.push(o as THREE.Mesh);
    });
    expect(meshes).toHaveLength(1);
    const mesh = meshes[0]!;
    expect(mesh.name).toBe(name);

    const geometry = mesh.geometry;
    expect(geometry.index).not.toBeNull();
    for (const attr of ['position', 'normal', 'color']) {
      expect(geometry.getAttribute(attr), attr).toBeDefined();
    }
    expect(geometry.getAttribute('color').itemSize).toBe(3);
    expect((mesh.material as THREE.MeshStandardMaterial).vertexColors).toBe(true);

    geometry.computeBoundingBox();
    const box = geometry.boundingBox!;
    box.min.toArray().forEach((v, i) => expect(Math.abs(v - entry.min[i]!)).toBeLessThan(1e-5));
    box.max.toArray().forEach((v, i) => expect(Math.abs(v - entry.max[i]!)).toBeLessThan(1e-5));

    const normal = geometry.getAttribute('normal');
    const n = new THREE.Vector3();
    let worst = 0;
    for (let i = 0; i < normal.count; i++) {
      worst = Math.max(worst, Math.abs(n.fromBufferAttribute(normal, i).length() - 1));
    }
    expect(worst).toBeLessThan(1e-4);
  });
});

// The player builds the bundled models from their recipes instead of fetching the GLBs: the same
// floats, attribute by attribute, or it would draw another scene than the editor.
describe.each(Object.entries(catalog as Record<string, Entry>))('%s built from its recipe', (name, entry) => {
  it('is the GLB geometry exactly: positions, normals, colours and triangles', async () => {
    const { buildBundledModel } = await import('../../src/render/model-recipes');
    const built = buildBundledModel(name);
    const loaded = ((await loadGlb(entry.file)).getObjectByName(name) as THREE.Mesh).geometry;
    for (const attribute of ['position', 'normal', 'color']) {
      expect(Array.from(built.getAttribute(attribute).array), attribute).toEqual(Array.from(loaded.getAttribute(attribute).array));
    }
    expect(Array.from(built.index!.array)).toEqual(Array.from(loaded.index!.array));
  });
});
