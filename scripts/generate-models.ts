// Generates Sway's built-in models from three.js primitives (no downloaded assets): the recipes in
// src/render/model-recipes.ts, which the player also builds in the page.
//
//   npm run models
//
// Writes public/models/{ball,duck,fish,floor,box,cylinder,cone,torus,capsule}.glb and
// src/engine/model-catalog.json (each model's file, box and triangle count; the collision proxies
// are built from the recipes too, in src/engine/collision/model-proxies.ts).
// Output is deterministic: running it twice yields byte-identical files.
//

import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { BUNDLED_MODELS, buildBundledModel } from '../src/render/model-recipes';

// Node 20 has Blob but no FileReader; GLTFExporter (binary mode) only uses
// readAsArrayBuffer + onloadend, so this is all it needs.
if (typeof globalThis.FileReader === 'undefined') {
  (globalThis as Record<string, unknown>).FileReader = class FileReader {
    result: ArrayBuffer | null = null;
    onloadend: (() => void) | null = null;
    readAsArrayBuffer(blob: Blob) {
      blob.arrayBuffer().then((buffer) => {
        this.result = buffer;
        this.onloadend?.();
      });
    }
  };
}

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

async function exportGlb(name: string, geometry: THREE.BufferGeometry) {
  const material = new THREE.MeshStandardMaterial({
    name,
    color: 0xffffff,
    vertexColors: true,
    roughness: 0.5,
    metalness: 0,
  });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = name;
  const glb = await new GLTFExporter().parseAsync(mesh, { binary: true });
  return Buffer.from(glb as ArrayBuffer);
}

function boundsOf(geometry: THREE.BufferGeometry) {
  geometry.computeBoundingBox();
  const round = (v: number) => Number(v.toFixed(6)) + 0; // + 0 turns -0 into 0
  const { min, max } = geometry.boundingBox!;
  return { min: min.toArray().map(round), max: max.toArray().map(round) };
}

async function main() {
  const catalog: Record<string, unknown> = {};
  mkdirSync(join(ROOT, 'public/models'), { recursive: true });
  mkdirSync(join(ROOT, 'src/engine'), { recursive: true });
  for (const name of BUNDLED_MODELS) {
    const geometry = buildBundledModel(name);
    const file = `models/${name}.glb`;
    writeFileSync(join(ROOT, 'public', file), await exportGlb(name, geometry));
    const entry = { file, ...boundsOf(geometry), triangles: geometry.index!.count / 3 };
    catalog[name] = entry;
    console.log(`wrote public/${file}`, entry.min, entry.max, `${entry.triangles} triangles`);
  }
  const catalogPath = join(ROOT, 'src/engine/model-catalog.json');
  writeFileSync(catalogPath, JSON.stringify(catalog, null, 2) + '\n');
  console.log('wrote src/engine/model-catalog.json');
}

await main();
