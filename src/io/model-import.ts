// Reads a .glb/.gltf the user brought into one model-space mesh the FFD lattice can deform: every
// mesh of the file baked into its scene position and merged (one draw call per material), then
// centred and scaled so its largest side is MODEL_SIZE. The same bytes always give the same box,
// which the document keeps, so the lattice and a missing model's placeholder agree with it.
// Whatever goes wrong becomes a ModelError in words (model-errors.ts); the glTF JSON is checked
// before the loader sees it (gltf-checks.ts).
import { Box3, BufferAttribute, BufferGeometry, LoadingManager, Mesh, MeshStandardMaterial, Vector3, type Material } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import type { CustomModel, Vec3 } from '../engine/schema';
import { gltfProblem, isDataUri, readGltfJson } from './gltf-checks';
import { describeModelFailure, ModelError } from './model-errors';

export { ModelError } from './model-errors';

/** Largest side of a normalised model, in scene units (the bundled duck is about 1). */
export const MODEL_SIZE = 1.2;
export const MAX_MODEL_BYTES = 32 * 1024 * 1024;
export const MAX_MODEL_VERTICES = 500_000;
export const MAX_MODEL_MESHES = 256;

export interface ImportedModel {
  geometry: BufferGeometry;
  /** One per geometry group, in group order (plain standard materials, not yet FFD-patched). */
  materials: MeshStandardMaterial[];
  box: { min: Vec3; max: Vec3 };
}

/** The model in `bytes`, ready for the lattice; rejects with a ModelError in words, whatever fails. */
export async function parseModel(bytes: ArrayBuffer, file: string): Promise<ImportedModel> {
  try {
    return await readModel(bytes, file);
  } catch (error) {
    throw error instanceof ModelError ? error : new ModelError(describeModelFailure(error, file));
  }
}

async function readModel(bytes: ArrayBuffer, file: string): Promise<ImportedModel> {
  if (bytes.byteLength > MAX_MODEL_BYTES) {
    throw new ModelError(`(model): “${file}” is ${(bytes.byteLength / 1048576).toFixed(1)} MB, more than the ${MAX_MODEL_BYTES / 1048576} MB a model may be`);
  }
  const read = readGltfJson(bytes, file);
  if (!read.ok) throw new ModelError(read.problem);
  const problem = gltfProblem(read.json, file);
  if (problem) throw new ModelError(problem);
  const gltf = await new GLTFLoader(offlineManager()).parseAsync(bytes, '');
  const scene = gltf.scene;
  scene.updateMatrixWorld(true);
  const parts: BufferGeometry[] = [];
  const materials: MeshStandardMaterial[] = [];
  let vertices = 0;
  scene.traverse((node) => {
    const mesh = node as Mesh;
    if (!mesh.isMesh || !mesh.geometry?.attributes.position) return;
    if (parts.length >= MAX_MODEL_MESHES) throw new ModelError(`(model): “${file}” has more than ${MAX_MODEL_MESHES} meshes`);
    vertices += mesh.geometry.attributes.position.count;
    if (vertices > MAX_MODEL_VERTICES) throw new ModelError(`(model): “${file}” has more than ${MAX_MODEL_VERTICES.toLocaleString('en-US')} vertices`);
    parts.push(modelSpacePart(mesh));
    materials.push(standardOf(Array.isArray(mesh.material) ? mesh.material[0] : mesh.material));
  });
  if (parts.length === 0) throw new ModelError(`(model): “${file}” holds no mesh`);

  const merged = mergeGeometries(parts.some((p) => p.index) ? parts.map(indexed) : parts, true);
  if (!merged) throw new ModelError(`(model): the meshes of “${file}” could not be merged`);
  merged.computeBoundingBox();
  const bounds = merged.boundingBox!;
  const size = bounds.getSize(new Vector3());
  const largest = Math.max(size.x, size.y, size.z);
  if (!(largest > 0) || !Number.isFinite(largest)) throw new ModelError(`(model): “${file}” has no extent (all its points coincide)`);
  const centre = bounds.getCenter(new Vector3());
  const scale = MODEL_SIZE / largest;
  merged.translate(-centre.x, -centre.y, -centre.z);
  merged.scale(scale, scale, scale);
  merged.computeBoundingBox();
  const box = new Box3().copy(merged.boundingBox!);
  return { geometry: merged, materials, box: { min: round(box.min), max: round(box.max) } };
}

/**
 * A loading manager that never reaches the network: gltfProblem leaves only data: URIs, and should
 * any other URL get through, it loads as empty data (and fails as a model) rather than as a
 * request to Sway's own server.
 */
function offlineManager(): LoadingManager {
  return new LoadingManager().setURLModifier((url) => (isDataUri(url) ? url : 'data:,'));
}

/** The document's record of a model; the box is rounded so it stays short in links. */
export function customModelOf(hash: string, file: string, model: ImportedModel): CustomModel {
  return { hash, file: file.slice(0, 120), min: model.box.min, max: model.box.max };
}

const round = (v: Vector3): Vec3 => [v.x, v.y, v.z].map((x) => Math.round(x * 1e4) / 1e4) as unknown as Vec3;

/** The mesh's geometry with its scene transform baked in, reduced to position, normal and uv. */
function modelSpacePart(mesh: Mesh): BufferGeometry {
  const source = mesh.geometry;
  const part = new BufferGeometry();
  part.setAttribute('position', source.attributes.position!.clone());
  if (source.attributes.normal) part.setAttribute('normal', source.attributes.normal.clone());
  const count = source.attributes.position!.count;
  part.setAttribute('uv', source.attributes.uv ? source.attributes.uv.clone() : new BufferAttribute(new Float32Array(count * 2), 2));
  if (source.index) part.setIndex(source.index.clone());
  part.applyMatrix4(mesh.matrixWorld);
  if (!part.attributes.normal) part.computeVertexNormals();
  return part;
}

/** mergeGeometries wants all parts indexed or none. */
function indexed(part: BufferGeometry): BufferGeometry {
  if (part.index) return part;
  const count = part.attributes.position!.count;
  part.setIndex(Array.from({ length: count }, (_, i) => i));
  return part;
}

function standardOf(material: Material | undefined): MeshStandardMaterial {
  if (material instanceof MeshStandardMaterial) {
    const copy = material.clone() as MeshStandardMaterial;
    copy.vertexColors = false;
    return copy;
  }
  const source = material as (Material & { color?: MeshStandardMaterial['color']; map?: MeshStandardMaterial['map'] }) | undefined;
  return new MeshStandardMaterial({ color: source?.color?.clone() ?? 0xcccccc, map: source?.map ?? null, roughness: 0.6, metalness: 0.05 });
}
