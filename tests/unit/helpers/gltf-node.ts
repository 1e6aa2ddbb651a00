// glTF in Node, for the export tests and the bench: three's GLTFExporter reads its buffers back
// through FileReader, which browsers have and Node does not (Node has Blob), and the bundled
// models load from public/models with GLTFLoader.parse.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { BufferGeometry, Mesh } from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import catalog from '../../../src/engine/model-catalog.json';

/** The part of FileReader GLTFExporter uses: readAsArrayBuffer / readAsDataURL, then onloadend. */
class BlobReader {
  result: ArrayBuffer | string | null = null;
  onloadend: (() => void) | null = null;
  readAsArrayBuffer(blob: Blob): void {
    void blob.arrayBuffer().then((buffer) => this.finish(buffer));
  }
  readAsDataURL(blob: Blob): void {
    void blob.arrayBuffer().then((buffer) => this.finish(`data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(buffer).toString('base64')}`));
  }
  private finish(result: ArrayBuffer | string): void {
    this.result = result;
    this.onloadend?.();
  }
}

export function installFileReader(): void {
  const global = globalThis as { FileReader?: unknown };
  if (typeof global.FileReader === 'undefined') global.FileReader = BlobReader;
}

export function parseGlb(bytes: ArrayBuffer): Promise<GLTF> {
  return new Promise((resolve, reject) => new GLTFLoader().parse(bytes, '', resolve, reject));
}

/** A bundled model's geometry, as the app loads it (render/models.ts): the mesh named after the model. Paths from the repository root (the working directory of vitest and npm run bench). */
export async function loadModelGeometry(model: string): Promise<BufferGeometry> {
  const file = (catalog as Record<string, { file: string }>)[model]!.file;
  const bytes = readFileSync(join(process.cwd(), 'public', file));
  const gltf = await parseGlb(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer);
  const mesh = gltf.scene.getObjectByName(model) as Mesh | undefined;
  if (!mesh) throw new Error(`public/${file} holds no mesh named ${model}`);
  return mesh.geometry;
}
