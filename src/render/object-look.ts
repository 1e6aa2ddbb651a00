// The materials an object is drawn with, patched with the FFD chunk so the lattice deforms it on
// the GPU: the viewport's meshes and the offscreen render (exports, player) both take them from here.
import { MeshDepthMaterial, MeshStandardMaterial, RGBADepthPacking } from 'three';
import type { LatticeBox } from '../engine/ffd';
import type { ImportedModel } from '../io/model-import';
import { createFfdUniforms, patch, type FfdUniforms } from './ffd-material';
import { PLACEHOLDER_COLOR } from './models';

export interface ObjectLook {
  surfaces: MeshStandardMaterial[];
  depth: MeshDepthMaterial;
  uniforms: FfdUniforms;
}

/** A bundled model in the object's colour (its vertex colours shade it). */
export function bundledLook(box: LatticeBox, color: string): ObjectLook {
  const uniforms = createFfdUniforms(box);
  const surface = new MeshStandardMaterial({ color, vertexColors: true, roughness: 0.45, metalness: 0.05 });
  patch(surface, uniforms, true);
  return { surfaces: [surface], depth: depthMaterial(uniforms), uniforms };
}

/** A brought model in its own materials, or (null) the translucent grey of its stand-in box. */
export function customLook(box: LatticeBox, model: ImportedModel | null): ObjectLook {
  const uniforms = createFfdUniforms(box);
  const surfaces = model
    ? model.materials.map((m) => m.clone() as MeshStandardMaterial)
    : [new MeshStandardMaterial({ color: PLACEHOLDER_COLOR, roughness: 0.8, transparent: true, opacity: 0.85 })];
  for (const surface of surfaces) patch(surface, uniforms, true);
  return { surfaces, depth: depthMaterial(uniforms), uniforms };
}

export function disposeLook(look: ObjectLook): void {
  for (const surface of look.surfaces) surface.dispose();
  look.depth.dispose();
}

/** How long a removed mesh's look outlives it (disposeLookSoon). */
const LOOK_RELEASE_MS = 1000;
const releasing = new Map<ObjectLook, ReturnType<typeof setTimeout>>();

/**
 * Disposes a removed mesh's look a moment later, when the meshes that took its place have drawn.
 * three deletes a shader program once no material uses it, and every FFD material shares one
 * (ffd-material.ts): released at once, the looks of an opened scene (all new) would compile it
 * again, in a software renderer the slowest part of the first frame (about 150 ms).
 */
export function disposeLookSoon(look: ObjectLook): void {
  keepLook(look);
  releasing.set(look, setTimeout(() => {
    releasing.delete(look);
    disposeLook(look);
  }, LOOK_RELEASE_MS));
}

/** Cancels a look's disposeLookSoon: its mesh is back (React's StrictMode mounts every effect twice in development). */
export function keepLook(look: ObjectLook): void {
  const timer = releasing.get(look);
  if (timer === undefined) return;
  clearTimeout(timer);
  releasing.delete(look);
}

function depthMaterial(uniforms: FfdUniforms): MeshDepthMaterial {
  const depth = new MeshDepthMaterial({ depthPacking: RGBADepthPacking });
  patch(depth, uniforms, false);
  return depth;
}
