// paper §5: "a collider with the same shape as the FFD, instead of one that has the same shape as
// the object's mesh". A bundled model's collision proxy is the convex hull of its mesh's extreme
// points (scripts/generate-models.mjs writes it into the catalog, a few dozen triangles); a model
// the user brought is known to the engine only by its box, so its proxy is its lattice's box.
// Either way the proxy is deformed by the object's lattice, so it follows squashes and bends.
import type { LatticeBox } from '../ffd';
import modelCatalog from '../model-catalog.json';
import { objectBox } from '../model-box';
import type { SceneObject } from '../schema';

export interface ProxyMesh {
  /** Model-space vertex positions, xyz each. */
  positions: Float32Array;
  indices: Uint16Array;
}

const catalog = modelCatalog as Record<string, { collider?: { positions: number[]; indices: number[] } } | undefined>;
const proxies = new Map<string, ProxyMesh>();

/** The collision proxy of an object's model (shared: callers copy before deforming). */
export function proxyMesh(object: Pick<SceneObject, 'model' | 'custom'>): ProxyMesh {
  const hull = catalog[object.model]?.collider;
  if (hull) {
    let proxy = proxies.get(object.model);
    if (!proxy) proxies.set(object.model, (proxy = { positions: Float32Array.from(hull.positions), indices: Uint16Array.from(hull.indices) }));
    return proxy;
  }
  return boxProxy(objectBox(object));
}

// Corners i = x + 2y + 4z; two outward-facing triangles per face.
const BOX_TRIANGLES = [0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6];

/** The surface of a box as 12 triangles. */
export function boxProxy(box: LatticeBox): ProxyMesh {
  const positions = new Float32Array(24);
  for (let corner = 0; corner < 8; corner++) {
    for (let axis = 0; axis < 3; axis++) positions[3 * corner + axis] = (corner >> axis) & 1 ? box.max[axis]! : box.min[axis]!;
  }
  return { positions, indices: Uint16Array.from(BOX_TRIANGLES) };
}
