// The bundled models' collision proxies. Each is its model built as src/render/model-recipes.ts
// builds it (the same three.js primitives, placed the same way) with about a third of the
// segments, so it has the model's shape, holes and fins included, in a tenth to two fifths of its
// triangles; tests/unit/collision-fit.test.ts holds each within 2 % of its drawn mesh, at rest and
// deformed.
// (The convex hulls of a few dozen extreme points that the catalog once carried filled a torus's
// hole and the space between a fish's fins, and their faces sat up to 4 % inside a ball.)
import { BoxGeometry, BufferGeometry, CapsuleGeometry, ConeGeometry, CylinderGeometry, PlaneGeometry, SphereGeometry, TorusGeometry, Vector3 } from 'three';
import { mergeGeometries, mergeVertices } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { straddle } from './straddle';

export interface ProxyMesh {
  /** Model-space vertex positions and unit normals, xyz each. */
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint16Array;
}

/** The proxy's segment count for a primitive the model draws with `drawn` segments. */
type Segments = (drawn: number, least?: number) => number;
const COARSER = 3;
const coarse: Segments = (drawn, least = 3) => Math.max(least, Math.round(drawn / COARSER));
const asDrawn: Segments = (drawn) => drawn;

export const bare = (geometry: BufferGeometry) => (geometry.deleteAttribute('uv'), geometry);

const recipes: Record<string, (s: Segments) => BufferGeometry[]> = {
  ball: (s) => [new SphereGeometry(0.5, s(48), s(32))],
  duck: (s) => [
    new SphereGeometry(1, s(40), s(24)).scale(0.4, 0.28, 0.32).translate(-0.05, 0, 0),
    new SphereGeometry(0.2, s(32), s(20)).translate(0.22, 0.38, 0),
    new ConeGeometry(0.08, 0.16, s(20)).rotateZ(-Math.PI / 2).scale(1, 0.55, 1).translate(0.46, 0.35, 0),
    new ConeGeometry(0.1, 0.18, s(16)).rotateZ(Math.PI / 4).scale(1, 1, 0.7).translate(-0.42, 0.14, 0),
    ...[1, -1].map((side) => {
      const eye = new Vector3(0.55, 0.4, 0.6 * side).normalize().multiplyScalar(0.19);
      return new SphereGeometry(0.03, s(12, 4), s(8)).translate(0.22 + eye.x, 0.38 + eye.y, eye.z);
    }),
  ],
  fish: (s) => [
    new SphereGeometry(1, s(40), s(24)).scale(0.5, 0.25, 0.14).translate(0.1, 0, 0),
    new ConeGeometry(0.22, 0.35, s(24)).rotateZ(-Math.PI / 2).scale(1, 1, 0.15).translate(-0.45, 0, 0),
    new ConeGeometry(0.12, 0.18, s(16)).scale(1, 1, 0.15).rotateZ(0.35).translate(0.0, 0.27, 0),
    ...[1, -1].map((side) => new SphereGeometry(0.03, s(12, 4), s(8)).translate(0.45, 0.06, 0.09 * side)),
  ],
  floor: (s) => {
    // The slab's sides and bottom, and its top as one grid (the drawn model tiles it in 20 × 20).
    const slab = new BoxGeometry(20, 0.1, 20).translate(0, -0.05, 0);
    const top = slab.groups[2]!; // BoxGeometry face order: +x, -x, +y, -y, +z, -z
    const index = Array.from(slab.index!.array);
    index.splice(top.start, top.count);
    slab.setIndex(index);
    slab.clearGroups();
    return [slab, new PlaneGeometry(20, 20, s(20), s(20)).rotateX(-Math.PI / 2)];
  },
  box: (s) => [new BoxGeometry(0.9, 0.9, 0.9, s(8, 5), s(8, 5), s(8, 5))],
  cylinder: (s) => [new CylinderGeometry(0.4, 0.4, 1, s(40), s(12))],
  cone: (s) => [new ConeGeometry(0.45, 1, s(40), s(12))],
  torus: (s) => [new TorusGeometry(0.35, 0.14, s(20, 8), s(48, 20))],
  capsule: (s) => [new CapsuleGeometry(0.3, 0.5, s(8, 4), s(24, 10), s(8, 4))],
};

/** Models made of several parts, which the generator moves so their box is centred on the origin. */
const CENTRED = new Set(['duck', 'fish']);

function merged(model: string, segments: Segments): BufferGeometry {
  const parts = recipes[model]!(segments).map(bare);
  return parts.length === 1 ? parts[0]! : mergeGeometries(parts);
}

const cache = new Map<string, ProxyMesh>();

/** A bundled model's proxy (shared: callers copy before deforming), or undefined for another model. */
export function modelProxy(model: string): ProxyMesh | undefined {
  if (!Object.hasOwn(recipes, model)) return undefined;
  let proxy = cache.get(model);
  if (proxy) return proxy;
  const geometry = mergeVertices(merged(model, coarse));
  if (CENTRED.has(model)) {
    // Centred by the drawn model's box, as the generator centres it: the proxy's own box differs a little.
    const drawn = merged(model, asDrawn);
    drawn.computeBoundingBox();
    const centre = drawn.boundingBox!.getCenter(new Vector3());
    geometry.translate(-centre.x, -centre.y, -centre.z);
  }
  proxy = meshOf(geometry);
  straddle(proxy);
  cache.set(model, proxy);
  return proxy;
}

/** A three.js geometry's positions, normals and index, as a proxy. */
export function meshOf(geometry: BufferGeometry): ProxyMesh {
  return {
    positions: Float32Array.from(geometry.getAttribute('position').array),
    normals: Float32Array.from(geometry.getAttribute('normal').array),
    indices: Uint16Array.from(geometry.index!.array),
  };
}
