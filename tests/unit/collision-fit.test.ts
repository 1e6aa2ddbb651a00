// Colliders against the drawn models (paper §5 colliders): every bundled model's collision proxy,
// at rest and deformed by the same lattice as drawing, against the model's own mesh in
// public/models, by brute force; and the contacts of balls, with each other and with the floor,
// against the spheres and the plane they draw.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Euler, Mesh, Quaternion, Triangle, Vector3, type BufferGeometry, type Group } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { Collider } from '../../src/engine/collision/collider';
import { contactBetween, type ContactGeometry } from '../../src/engine/collision/narrow-phase';
import { proxyMesh } from '../../src/engine/collision/proxy';
import { deformVertex, LATTICE_FLOATS, type LatticeBox } from '../../src/engine/ffd';
import catalog from '../../src/engine/model-catalog.json';
import { objectBox } from '../../src/engine/model-box';
import type { Pose } from '../../src/engine/pose';
import { mulberry32, uniform, type Random } from './helpers/random';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const models = Object.keys(catalog);
const bundled = (model: string) => ({ model, custom: undefined });

function loadGlb(file: string): Promise<Group> {
  const bytes = readFileSync(`${ROOT}public/${file}`);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', (gltf) => resolve(gltf.scene), reject));
}

/** A mesh's triangles with its vertices moved by the lattice as deformVertex (the FFD shader's CPU twin) moves them. */
function deformedTriangles(box: LatticeBox, lattice: Float64Array, positions: ArrayLike<number>, index: ArrayLike<number>): Triangle[] {
  const moved = new Float64Array(positions.length);
  for (let v = 0; v < positions.length; v += 3) deformVertex(box, lattice, positions[v]!, positions[v + 1]!, positions[v + 2]!, moved, v);
  const corner = (i: number) => new Vector3(moved[3 * i], moved[3 * i + 1], moved[3 * i + 2]);
  const triangles: Triangle[] = [];
  for (let t = 0; t < index.length; t += 3) triangles.push(new Triangle(corner(index[t]!), corner(index[t + 1]!), corner(index[t + 2]!)));
  return triangles;
}

/** The model as the viewport draws it. */
async function drawnTriangles(model: string, lattice: Float64Array<ArrayBuffer>): Promise<Triangle[]> {
  const scene = await loadGlb((catalog as Record<string, { file: string }>)[model]!.file);
  const geometry = (scene.getObjectByName(model) as Mesh).geometry as BufferGeometry;
  return deformedTriangles(objectBox(bundled(model)), lattice, geometry.getAttribute('position').array, geometry.index!.array);
}

/**
 * The collider's surface: its proxy moved by the lattice, which the collider shows whole (not
 * clamped), with the FFD reference (collisions.test.ts holds the collider's own deformation to it).
 */
function colliderTriangles(model: string, lattice: Float64Array<ArrayBuffer>): Triangle[] {
  const box = objectBox(bundled(model));
  const proxy = proxyMesh(bundled(model));
  const collider = new Collider(0, model, box, proxy);
  collider.update(pose(new Vector3(), new Quaternion(), 1, lattice));
  expect(collider.latticeShare, `${model}: the lattice is shown whole`).toBe(1);
  return deformedTriangles(box, lattice, proxy.positions, proxy.indices);
}

/** Points on each triangle: a barycentric grid with `n` steps a side (corners, edges, inside). */
function surfacePoints(triangles: Triangle[], n: number): Vector3[] {
  const points: Vector3[] = [];
  for (const { a, b, c } of triangles) {
    for (let i = 0; i <= n; i++) {
      for (let j = 0; i + j <= n; j++) points.push(new Vector3().addScaledVector(a, i / n).addScaledVector(b, j / n).addScaledVector(c, (n - i - j) / n));
    }
  }
  return points;
}

/** The largest distance from any of `points` to the nearest of `triangles`, by brute force (bounding spheres skip the far ones exactly). */
function farthest(points: Vector3[], triangles: Triangle[]): number {
  const spheres = triangles.map((triangle) => {
    const centre = new Vector3().add(triangle.a).add(triangle.b).add(triangle.c).divideScalar(3);
    return { triangle, centre, radius: Math.max(centre.distanceTo(triangle.a), centre.distanceTo(triangle.b), centre.distanceTo(triangle.c)) };
  });
  const closest = new Vector3();
  let worst = 0;
  for (const point of points) {
    let best = Infinity;
    for (const { triangle, centre, radius } of spheres) {
      if (point.distanceTo(centre) - radius >= best) continue;
      best = Math.min(best, triangle.closestPointToPoint(point, closest).distanceTo(point));
    }
    worst = Math.max(worst, best);
  }
  return worst;
}

function pose(position: Vector3, quaternion = new Quaternion(), scale = 1, lattice = new Float64Array(LATTICE_FLOATS)): Pose {
  return { objectId: '', position, quaternion, scale: new Vector3(scale, scale, scale), lattice, trail: { direction: new Vector3(), length: 0, appearance: null } };
}

const sizeOf = (box: LatticeBox) => Math.max(...box.max.map((v, i) => v - box.min[i]!));

/** A lattice that bends and squashes: every control point moved by up to `share` of the model's size. */
function randomLattice(random: Random, box: LatticeBox, share: number): Float64Array<ArrayBuffer> {
  const lattice = new Float64Array(LATTICE_FLOATS);
  const size = sizeOf(box);
  for (let i = 0; i < LATTICE_FLOATS; i++) lattice[i] = uniform(random, -share, share) * size;
  return lattice;
}

const FIT = 0.02;

/**
 * Both ways, as shares of the model's size: how far the collider's surface strays from the drawn
 * one (it would touch where nothing is drawn), and how far the drawn one from the collider's (a
 * drawn part it would let through, like a fin or a ball's pole between the collider's facets).
 */
async function fitOf(model: string, lattice: Float64Array<ArrayBuffer>) {
  const size = sizeOf(objectBox(bundled(model)));
  const collider = colliderTriangles(model, lattice);
  const drawn = await drawnTriangles(model, lattice);
  return { outside: farthest(surfacePoints(collider, 6), drawn) / size, inside: farthest(surfacePoints(drawn, 2), collider) / size };
}

describe('every bundled model’s collider fits its drawn mesh within 2 % of its size', () => {
  // One test for all the models (each checked softly, so a failure lists every model that misfits):
  // at rest, a convex hull already fits a box, a cone and the floor.
  const expectFit = (model: string, fit: { outside: number; inside: number }) => {
    expect.soft(fit.outside, `${model}: collider surface from the drawn mesh`).toBeLessThanOrEqual(FIT);
    expect.soft(fit.inside, `${model}: drawn mesh from the collider surface`).toBeLessThanOrEqual(FIT);
  };
  it(`at rest: ${models.join(', ')}`, { timeout: 30_000 }, async () => {
    for (const model of models) expectFit(model, await fitOf(model, new Float64Array(LATTICE_FLOATS)));
  });
  it('seed 21: each deformed by a random lattice (control points moved up to 6 % of its size)', { timeout: 30_000 }, async () => {
    const random = mulberry32(21);
    for (const model of models) expectFit(model, await fitOf(model, randomLattice(random, objectBox(bundled(model)), 0.06)));
  });
});

const degrees = (a: Vector3, b: Vector3) => (a.angleTo(b) * 180) / Math.PI;
const contact = (): ContactGeometry => ({ point: new Vector3(), normal: new Vector3(), penetrating: false });
const collider = (model: string) => new Collider(0, model, objectBox(bundled(model)), proxyMesh(bundled(model)));
const randomQuaternion = (random: Random) => new Quaternion().setFromEuler(new Euler(uniform(random, 0, 6.3), uniform(random, 0, 6.3), uniform(random, 0, 6.3)));
function randomDirection(random: Random): Vector3 {
  const z = uniform(random, -1, 1), phi = uniform(random, 0, 2 * Math.PI), r = Math.sqrt(1 - z * z);
  return new Vector3(r * Math.cos(phi), r * Math.sin(phi), z);
}

describe('contacts between balls agree with the spheres they draw', () => {
  // The drawn ball is a sphere of radius 0.5 (scaled by the pose). `gap` is how far apart the
  // spheres' surfaces are: negative overlaps. The collider straddles the sphere, so balls 2 mm
  // apart overlap a little where their vertices meet, and are near where their faces do: both
  // kinds must touch, with the right normal.
  const cases = [
    { seed: 31, gap: -0.03, what: 'overlapping by 3 cm', scales: [0.7, 1.4] },
    { seed: 32, gap: 0.002, what: '2 mm apart (within the contact gap)', scales: [0.8, 1.25] },
  ] as const;
  for (const { seed, gap, what, scales } of cases) {
    it(`seed ${seed}: two balls ${what} at 200 random positions, orientations and sizes touch, with the normal within 3° of centre to centre`, () => {
      const random = mulberry32(seed);
      const a = collider('ball'), b = collider('ball');
      let worst = 0, penetrating = 0;
      for (let n = 0; n < 200; n++) {
        const scaleA = uniform(random, scales[0], scales[1]), scaleB = uniform(random, scales[0], scales[1]);
        const centreA = new Vector3(uniform(random, -3, 3), uniform(random, -3, 3), uniform(random, -3, 3));
        const direction = randomDirection(random); // from a towards b
        const centreB = centreA.clone().addScaledVector(direction, 0.5 * scaleA + 0.5 * scaleB + gap);
        a.update(pose(centreA, randomQuaternion(random), scaleA));
        b.update(pose(centreB, randomQuaternion(random), scaleB));
        const found = contact();
        expect(contactBetween(a, b, found), `pose ${n}`).toBe(true);
        if (found.penetrating) penetrating++;
        worst = Math.max(worst, degrees(found.normal, direction.clone().negate())); // from b towards a
        // The point is on the line of centres, between the two surfaces.
        const onLine = centreA.clone().addScaledVector(direction, 0.5 * scaleA + gap / 2);
        expect(found.point.distanceTo(onLine), `pose ${n}`).toBeLessThan(0.01);
      }
      if (gap < 0) expect(penetrating).toBe(200);
      else expect(Math.min(penetrating, 200 - penetrating), 'both kinds of contact').toBeGreaterThan(20);
      expect(worst).toBeLessThanOrEqual(3);
    });
  }

  it('seed 33: a ball 3 cm into the floor, or 1 cm above it, at 100 random orientations: the normal is within 3° of up, the point under its centre', () => {
    const random = mulberry32(33);
    const floor = collider('floor');
    floor.update(pose(new Vector3()));
    const b = collider('ball');
    let worst = 0;
    for (let n = 0; n < 100; n++) {
      const height = n % 2 ? 0.5 - 0.03 : 0.5 + 0.01;
      const centre = new Vector3(uniform(random, -5, 5), height, uniform(random, -5, 5));
      b.update(pose(centre, randomQuaternion(random)));
      const found = contact();
      expect(contactBetween(floor, b, found), `pose ${n}`).toBe(true);
      worst = Math.max(worst, degrees(found.normal, new Vector3(0, -1, 0))); // from the ball (b) towards the floor (a)
      // The floor is flat: the point is the ball's lowest.
      expect(found.point.distanceTo(centre.clone().setY(height - 0.5)), `pose ${n}`).toBeLessThan(0.01);
    }
    expect(worst).toBeLessThanOrEqual(3);
  });
});
