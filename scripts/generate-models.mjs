// Generates Sway's built-in models from three.js primitives (no downloaded assets).
//
//   node scripts/generate-models.mjs
//
// Writes public/models/{ball,duck,fish,floor,box,cylinder,cone,torus,capsule}.glb and
// src/engine/model-catalog.json.
// Output is deterministic: running it twice yields byte-identical files.
//
// Every model is ONE mesh with ONE indexed geometry carrying position, normal and
// color (RGB vertex colours). The main body is white so the app's per-object
// tint (which multiplies the vertex colours) shows through; only details are coloured.

import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { ConvexHull } from 'three/examples/jsm/math/ConvexHull.js';

// Node 20 has Blob but no FileReader; GLTFExporter (binary mode) only uses
// readAsArrayBuffer + onloadend, so this is all it needs.
if (typeof globalThis.FileReader === 'undefined') {
  globalThis.FileReader = class FileReader {
    readAsArrayBuffer(blob) {
      blob.arrayBuffer().then((buffer) => {
        this.result = buffer;
        this.onloadend?.();
      });
    }
  };
}

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

const WHITE = new THREE.Color(1, 1, 1);
const BLACK = new THREE.Color(0.02, 0.02, 0.02);
const FIN_GREY = new THREE.Color(0.8, 0.8, 0.8);
const FLOOR_GREY = new THREE.Color(0.85, 0.85, 0.85);
const BEAK_ORANGE = new THREE.Color(1.0, 0.35, 0.02); // linear RGB

/** Drop uv, paint a solid vertex colour, and return the geometry (for chaining). */
function paint(geometry, color) {
  geometry.deleteAttribute('uv');
  const count = geometry.getAttribute('position').count;
  const colors = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) color.toArray(colors, i * 3);
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  return geometry;
}

/** Merge parts and move the origin to the centre of the bounding box. */
function mergeCentred(parts) {
  const geometry = mergeGeometries(parts);
  geometry.computeBoundingBox();
  const centre = geometry.boundingBox.getCenter(new THREE.Vector3());
  geometry.translate(-centre.x, -centre.y, -centre.z);
  return geometry;
}

function ball() {
  return paint(new THREE.SphereGeometry(0.5, 48, 32), WHITE);
}

function duck() {
  const body = paint(new THREE.SphereGeometry(1, 40, 24), WHITE)
    .scale(0.4, 0.28, 0.32).translate(-0.05, 0, 0);
  const head = paint(new THREE.SphereGeometry(0.2, 32, 20), WHITE).translate(0.22, 0.38, 0);
  // Cone points +Y; rotate so the tip points +X, then flatten vertically.
  const beak = paint(new THREE.ConeGeometry(0.08, 0.16, 20), BEAK_ORANGE)
    .rotateZ(-Math.PI / 2).scale(1, 0.55, 1).translate(0.46, 0.35, 0);
  // Little tail tip pointing up and back.
  const tail = paint(new THREE.ConeGeometry(0.1, 0.18, 16), WHITE)
    .rotateZ(Math.PI / 4).scale(1, 1, 0.7).translate(-0.42, 0.14, 0);
  const eyes = [1, -1].map((side) => {
    const dir = new THREE.Vector3(0.55, 0.4, 0.6 * side).normalize().multiplyScalar(0.19);
    return paint(new THREE.SphereGeometry(0.03, 12, 8), BLACK)
      .translate(0.22 + dir.x, 0.38 + dir.y, dir.z);
  });
  return mergeCentred([body, head, beak, tail, ...eyes]);
}

function fish() {
  const body = paint(new THREE.SphereGeometry(1, 40, 24), WHITE)
    .scale(0.5, 0.25, 0.14).translate(0.1, 0, 0);
  // Tail fin: a flattened cone whose tip sits inside the body, widening towards -X.
  const tail = paint(new THREE.ConeGeometry(0.22, 0.35, 24), FIN_GREY)
    .rotateZ(-Math.PI / 2).scale(1, 1, 0.15).translate(-0.45, 0, 0);
  // Dorsal fin: flattened cone pointing up, swept slightly back.
  const dorsal = paint(new THREE.ConeGeometry(0.12, 0.18, 16), FIN_GREY)
    .scale(1, 1, 0.15).rotateZ(0.35).translate(0.0, 0.27, 0);
  const eyes = [1, -1].map((side) =>
    paint(new THREE.SphereGeometry(0.03, 12, 8), BLACK).translate(0.45, 0.06, 0.09 * side));
  return mergeCentred([body, tail, dorsal, ...eyes]);
}

// Primitives for the Add menu: about a unit across, subdivided so the lattice bends them smoothly.
function box() {
  return paint(new THREE.BoxGeometry(0.9, 0.9, 0.9, 8, 8, 8), WHITE);
}

function cylinder() {
  return paint(new THREE.CylinderGeometry(0.4, 0.4, 1, 40, 12), WHITE);
}

function cone() {
  return paint(new THREE.ConeGeometry(0.45, 1, 40, 12), WHITE);
}

function torus() {
  // Standing up, like a ring on its edge, facing the camera.
  return paint(new THREE.TorusGeometry(0.35, 0.14, 20, 48), WHITE);
}

function capsule() {
  return paint(new THREE.CapsuleGeometry(0.3, 0.5, 8, 24, 8), WHITE);
}

function floor() {
  // Box sides and bottom; its own top face is removed and replaced by a checker of quads.
  const slab = paint(new THREE.BoxGeometry(20, 0.1, 20), WHITE).translate(0, -0.05, 0);
  const top = slab.groups[2]; // BoxGeometry face order: +x, -x, +y, -y, +z, -z
  const index = Array.from(slab.index.array);
  index.splice(top.start, top.count);
  slab.setIndex(index);
  slab.clearGroups();
  const tiles = [];
  for (let i = 0; i < 20; i++) {
    for (let j = 0; j < 20; j++) {
      const tile = paint(new THREE.PlaneGeometry(1, 1), (i + j) % 2 ? FLOOR_GREY : WHITE)
        .rotateX(-Math.PI / 2).translate(i - 9.5, 0, j - 9.5);
      tiles.push(tile);
    }
  }
  return mergeGeometries([slab, ...tiles]);
}

async function exportGlb(name, geometry) {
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
  return Buffer.from(glb);
}

function boundsOf(geometry) {
  geometry.computeBoundingBox();
  const round = (v) => Number(v.toFixed(6)) + 0; // + 0 turns -0 into 0
  const { min, max } = geometry.boundingBox;
  return { min: min.toArray().map(round), max: max.toArray().map(round) };
}

/**
 * The collision proxy of a model (paper §5: a collider cheaper than the mesh): the convex hull of
 * the mesh's extreme vertices in the 66 directions of a twice-subdivided octahedron, which include
 * the six axes, so a model's lowest point is on its proxy. A few dozen vertices, so the engine's
 * CPU lattice deforms it every frame for little.
 */
function colliderOf(geometry) {
  const directions = new THREE.OctahedronGeometry(1, 2).getAttribute('position');
  const position = geometry.getAttribute('position');
  const vertex = new THREE.Vector3();
  const direction = new THREE.Vector3();
  const chosen = new Set();
  for (let d = 0; d < directions.count; d++) {
    direction.fromBufferAttribute(directions, d).normalize();
    let best = -1, bestDot = -Infinity;
    for (let v = 0; v < position.count; v++) {
      const dot = vertex.fromBufferAttribute(position, v).dot(direction);
      if (dot > bestDot + 1e-9) { bestDot = dot; best = v; }
    }
    chosen.add(best);
  }
  const points = [...chosen].sort((a, b) => a - b).map((v) => new THREE.Vector3().fromBufferAttribute(position, v));
  const hull = new ConvexHull().setFromPoints(points);
  const round = (v) => Number(v.toFixed(5)) + 0;
  const used = new Map();
  const positions = [];
  const indices = [];
  for (const face of hull.faces) {
    let edge = face.edge;
    const loop = [];
    do {
      loop.push(edge.head().point);
      edge = edge.next;
    } while (edge !== face.edge);
    const ids = loop.map((point) => {
      const key = points.indexOf(point);
      if (!used.has(key)) {
        used.set(key, positions.length / 3);
        positions.push(round(point.x), round(point.y), round(point.z));
      }
      return used.get(key);
    });
    for (let i = 1; i + 1 < ids.length; i++) indices.push(ids[0], ids[i], ids[i + 1]);
  }
  return { positions, indices };
}

async function main() {
  const models = { ball, duck, fish, floor, box, cylinder, cone, torus, capsule };
  const catalog = {};
  mkdirSync(join(ROOT, 'public/models'), { recursive: true });
  mkdirSync(join(ROOT, 'src/engine'), { recursive: true });
  for (const [name, build] of Object.entries(models)) {
    const geometry = build();
    const file = `models/${name}.glb`;
    writeFileSync(join(ROOT, 'public', file), await exportGlb(name, geometry));
    catalog[name] = { file, ...boundsOf(geometry), triangles: geometry.index.count / 3, collider: colliderOf(geometry) };
    console.log(`wrote public/${file}`, catalog[name].min, catalog[name].max, `collider: ${catalog[name].collider.indices.length / 3} triangles`);
  }
  const catalogPath = join(ROOT, 'src/engine/model-catalog.json');
  writeFileSync(catalogPath, JSON.stringify(catalog, null, 2) + '\n');
  console.log('wrote src/engine/model-catalog.json');
}

await main();
