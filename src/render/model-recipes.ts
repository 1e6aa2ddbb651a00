// Sway's bundled models, built from three.js primitives: the recipes `npm run models` writes to
// public/models/*.glb, and that the player builds in the page instead of fetching (so its one
// script carries every bundled model). Deterministic: the same recipe gives the same floats
// (tests/unit/model-recipes.test.ts holds each against its GLB).
//
// Every model is one indexed geometry with position, normal and colour (RGB vertex colours). The
// main body is white so the object's colour (which multiplies the vertex colours) shows through;
// only details are coloured.
import {
  BoxGeometry, BufferAttribute, CapsuleGeometry, Color, ConeGeometry, CylinderGeometry, PlaneGeometry, SphereGeometry, TorusGeometry, Vector3,
  type BufferGeometry,
} from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

const WHITE = new Color(1, 1, 1);
const BLACK = new Color(0.02, 0.02, 0.02);
const FIN_GREY = new Color(0.8, 0.8, 0.8);
const FLOOR_GREY = new Color(0.85, 0.85, 0.85);
const BEAK_ORANGE = new Color(1.0, 0.35, 0.02); // linear RGB

/** Drops uv, paints a solid vertex colour, and returns the geometry (for chaining). */
function paint(geometry: BufferGeometry, color: Color): BufferGeometry {
  geometry.deleteAttribute('uv');
  const count = geometry.getAttribute('position').count;
  const colors = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) color.toArray(colors, i * 3);
  geometry.setAttribute('color', new BufferAttribute(colors, 3));
  return geometry;
}

/** Merges parts and moves the origin to the centre of the bounding box. */
function mergeCentred(parts: BufferGeometry[]): BufferGeometry {
  const geometry = mergeGeometries(parts);
  geometry.computeBoundingBox();
  const centre = geometry.boundingBox!.getCenter(new Vector3());
  geometry.translate(-centre.x, -centre.y, -centre.z);
  return geometry;
}

function duck(): BufferGeometry {
  const body = paint(new SphereGeometry(1, 40, 24), WHITE).scale(0.4, 0.28, 0.32).translate(-0.05, 0, 0);
  const head = paint(new SphereGeometry(0.2, 32, 20), WHITE).translate(0.22, 0.38, 0);
  // Cone points +Y; rotate so the tip points +X, then flatten vertically.
  const beak = paint(new ConeGeometry(0.08, 0.16, 20), BEAK_ORANGE).rotateZ(-Math.PI / 2).scale(1, 0.55, 1).translate(0.46, 0.35, 0);
  // Little tail tip pointing up and back.
  const tail = paint(new ConeGeometry(0.1, 0.18, 16), WHITE).rotateZ(Math.PI / 4).scale(1, 1, 0.7).translate(-0.42, 0.14, 0);
  const eyes = [1, -1].map((side) => {
    const dir = new Vector3(0.55, 0.4, 0.6 * side).normalize().multiplyScalar(0.19);
    return paint(new SphereGeometry(0.03, 12, 8), BLACK).translate(0.22 + dir.x, 0.38 + dir.y, dir.z);
  });
  return mergeCentred([body, head, beak, tail, ...eyes]);
}

function fish(): BufferGeometry {
  const body = paint(new SphereGeometry(1, 40, 24), WHITE).scale(0.5, 0.25, 0.14).translate(0.1, 0, 0);
  // Tail fin: a flattened cone whose tip sits inside the body, widening towards -X.
  const tail = paint(new ConeGeometry(0.22, 0.35, 24), FIN_GREY).rotateZ(-Math.PI / 2).scale(1, 1, 0.15).translate(-0.45, 0, 0);
  // Dorsal fin: flattened cone pointing up, swept slightly back.
  const dorsal = paint(new ConeGeometry(0.12, 0.18, 16), FIN_GREY).scale(1, 1, 0.15).rotateZ(0.35).translate(0.0, 0.27, 0);
  const eyes = [1, -1].map((side) => paint(new SphereGeometry(0.03, 12, 8), BLACK).translate(0.45, 0.06, 0.09 * side));
  return mergeCentred([body, tail, dorsal, ...eyes]);
}

function floor(): BufferGeometry {
  // Box sides and bottom; its own top face is removed and replaced by a checker of quads.
  const slab = paint(new BoxGeometry(20, 0.1, 20), WHITE).translate(0, -0.05, 0);
  const top = slab.groups[2]!; // BoxGeometry face order: +x, -x, +y, -y, +z, -z
  const index = Array.from(slab.index!.array);
  index.splice(top.start, top.count);
  slab.setIndex(index);
  slab.clearGroups();
  const tiles: BufferGeometry[] = [];
  for (let i = 0; i < 20; i++) {
    for (let j = 0; j < 20; j++) {
      tiles.push(paint(new PlaneGeometry(1, 1), (i + j) % 2 ? FLOOR_GREY : WHITE).rotateX(-Math.PI / 2).translate(i - 9.5, 0, j - 9.5));
    }
  }
  return mergeGeometries([slab, ...tiles]);
}

const RECIPES: Record<string, () => BufferGeometry> = {
  ball: () => paint(new SphereGeometry(0.5, 48, 32), WHITE),
  duck,
  fish,
  floor,
  // Primitives for the Add menu: about a unit across, subdivided so the lattice bends them smoothly.
  box: () => paint(new BoxGeometry(0.9, 0.9, 0.9, 8, 8, 8), WHITE),
  cylinder: () => paint(new CylinderGeometry(0.4, 0.4, 1, 40, 12), WHITE),
  cone: () => paint(new ConeGeometry(0.45, 1, 40, 12), WHITE),
  // Standing up, like a ring on its edge, facing the camera.
  torus: () => paint(new TorusGeometry(0.35, 0.14, 20, 48), WHITE),
  capsule: () => paint(new CapsuleGeometry(0.3, 0.5, 8, 24, 8), WHITE),
};

export const BUNDLED_MODELS = Object.keys(RECIPES);

/** A bundled model's geometry, built anew (callers may keep it: it is theirs). */
export function buildBundledModel(model: string): BufferGeometry {
  const recipe = RECIPES[model];
  if (!recipe) throw new Error(`(model): “${model}” is not a bundled model`);
  return recipe();
}
