// paper §5: "a collider with the same shape as the FFD, instead of one that has the same shape as
// the object's mesh". A bundled model's collision proxy is a coarser build of its mesh
// (model-proxies.ts); a model the user brought is known to the engine only by its box, so its
// proxy is its lattice's box. Either way the proxy is deformed by the object's lattice, so it
// follows squashes and bends.
import { BoxGeometry } from 'three';
import type { LatticeBox } from '../ffd';
import { objectBox } from '../model-box';
import type { SceneObject } from '../schema';
import { bare, meshOf, modelProxy, type ProxyMesh } from './model-proxies';

export type { ProxyMesh } from './model-proxies';

/** The collision proxy of an object's model (shared: callers copy before deforming). */
export function proxyMesh(object: Pick<SceneObject, 'model' | 'custom'>): ProxyMesh {
  return modelProxy(object.model) ?? boxProxy(objectBox(object));
}

/** The surface of a box: 12 triangles, with their faces' normals. */
export function boxProxy({ min, max }: LatticeBox): ProxyMesh {
  const size = [0, 1, 2].map((axis) => Math.max(max[axis]! - min[axis]!, 1e-6));
  const box = bare(new BoxGeometry(size[0], size[1], size[2]));
  return meshOf(box.translate((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2));
}
