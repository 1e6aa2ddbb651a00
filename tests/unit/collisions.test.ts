// Collisions (issue 9, paper §4.1 event markers, §5 colliders): the BVH narrow phase against a
// brute-force triangle oracle, and the timeline sweep against analytic motion.
import { Euler, Quaternion, SphereGeometry, Vector3 } from 'three';
import { ExtendedTriangle } from 'three-mesh-bvh';
import { describe, expect, it } from 'vitest';
import { Collider } from '../../src/engine/collision/collider';
import { contactBetween, contactGap, type ContactGeometry } from '../../src/engine/collision/narrow-phase';
import { boxProxy, proxyMesh, type ProxyMesh } from '../../src/engine/collision/proxy';
import { contactMarkers } from '../../src/engine/collision/sweep';
import { CollisionWorld } from '../../src/engine/collision/world';
import { LatticeDeformer } from '../../src/engine/collision/lattice-deformer';
import { deformVertex, LATTICE_FLOATS, restCoordinate, type LatticeBox } from '../../src/engine/ffd';
import { objectBox } from '../../src/engine/model-box';
import type { Pose } from '../../src/engine/pose';
import { mulberry32, uniform, type Random } from './helpers/random';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

function sphereProxy(radius: number): ProxyMesh {
  const sphere = new SphereGeometry(radius, 8, 6);
  return { positions: Float32Array.from(sphere.getAttribute('position').array), normals: Float32Array.from(sphere.getAttribute('normal').array), indices: Uint16Array.from(sphere.index!.array) };
}

function pose(position: Vector3, quaternion: Quaternion, scale: number): Pose {
  return { objectId: '', position, quaternion, scale: new Vector3(scale, scale, scale), lattice: new Float64Array(LATTICE_FLOATS), trail: { direction: new Vector3(), length: 0, appearance: null } };
}

function randomPose(random: Random): Pose {
  const position = new Vector3(uniform(random, -0.9, 0.9), uniform(random, -0.9, 0.9), uniform(random, -0.9, 0.9));
  const quaternion = new Quaternion().setFromEuler(new Euler(uniform(random, 0, 6.3), uniform(random, 0, 6.3), uniform(random, 0, 6.3)));
  return pose(position, quaternion, uniform(random, 0.6, 1.4));
}

/** Every triangle of a collider in world space. */
function worldTriangles(collider: Collider): ExtendedTriangle[] {
  collider.prepare();
  const triangles: ExtendedTriangle[] = [];
  for (let t = 0; t < collider.triangleCount; t++) {
    const triangle = new ExtendedTriangle();
    collider.worldTriangle(t, triangle);
    triangle.needsUpdate = true;
    triangles.push(triangle);
  }
  return triangles;
}

/** The oracle: all triangle pairs, in world space. */
function bruteForce(a: Collider, b: Collider): { intersects: boolean; distance: number } {
  let intersects = false, distance = Infinity;
  const second = worldTriangles(b);
  for (const t1 of worldTriangles(a)) {
    for (const t2 of second) {
      if (t1.intersectsTriangle(t2)) intersects = true;
      distance = Math.min(distance, t1.distanceToTriangle(t2));
    }
  }
  return { intersects, distance };
}

const contact = (): ContactGeometry => ({ point: new Vector3(), normal: new Vector3(), penetrating: false });

describe('the narrow phase agrees with a brute-force triangle test', () => {
  const shapes = { box: () => boxProxy({ min: [-0.45, -0.3, -0.5], max: [0.45, 0.3, 0.5] }), sphere: () => sphereProxy(0.5), ball: () => proxyMesh({ model: 'ball', custom: undefined }) };
  const kinds = [['box', 'box'], ['box', 'sphere'], ['sphere', 'sphere'], ['ball', 'box']] as const;
  for (const [seed, [first, second]] of kinds.entries()) {
    it(`seed ${seed + 1}: 120 random poses of a ${first} and a ${second}`, () => {
      const random = mulberry32(seed + 1);
      let touching = 0, clear = 0;
      for (let n = 0; n < 120; n++) {
        const a = new Collider(0, 'a', { min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] }, shapes[first]());
        const b = new Collider(1, 'b', { min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] }, shapes[second]());
        a.update(randomPose(random));
        b.update(randomPose(random));
        const oracle = bruteForce(a, b);
        const found = contact();
        const touches = contactBetween(a, b, found);
        // Touching: overlapping, or nearer than the gap (distances in a's uniformly scaled frame are exact).
        const expected = oracle.intersects || oracle.distance <= contactGap(a, b) + 1e-6;
        if (Math.abs(oracle.distance - contactGap(a, b)) > 1e-4) expect(touches, `pose ${n}`).toBe(expected);
        if (touches) expect(found.penetrating, `pose ${n}`).toBe(oracle.intersects);
        if (expected) touching++;
        else clear++;
      }
      // Both outcomes are exercised.
      expect(touching).toBeGreaterThan(15);
      expect(clear).toBeGreaterThan(15);
    });
  }

  it('places the contact between the two and points its normal from the second to the first', () => {
    const floor = new Collider(0, 'floor', { min: [-10, -0.1, -10], max: [10, 0, 10] }, proxyMesh({ model: 'floor', custom: undefined }));
    const ball = new Collider(1, 'ball', { min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] }, proxyMesh({ model: 'ball', custom: undefined }));
    floor.update(pose(new Vector3(0, 0, 0), new Quaternion(), 1));
    ball.update(pose(new Vector3(1, 0.45, 2), new Quaternion(), 1)); // 5 cm into the floor
    const found = contact();
    expect(contactBetween(ball, floor, found)).toBe(true);
    expect(found.penetrating).toBe(true);
    expect(found.point.x).toBeCloseTo(1, 1);
    expect(found.point.y).toBeCloseTo(0, 1);
    expect(found.point.z).toBeCloseTo(2, 1);
    expect(found.normal.y).toBeGreaterThan(0.99); // the floor pushes the ball up
    ball.update(pose(new Vector3(1, 0.51, 2), new Quaternion(), 1)); // 1 cm above: within the gap
    expect(contactBetween(ball, floor, found)).toBe(true);
    expect(found.penetrating).toBe(false);
    expect(found.normal.y).toBeGreaterThan(0.99);
    ball.update(pose(new Vector3(1, 0.6, 2), new Quaternion(), 1));
    expect(contactBetween(ball, floor, found)).toBe(false);
  });
});

describe('colliders follow the lattice', () => {
  const ballBox = { min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] } as const;

  it('seed 41: the lattice deformer moves points and their normals as deformVertex (the FFD reference) does, inside the box and out', () => {
    const random = mulberry32(41);
    for (let n = 0; n < 20; n++) {
      const box: LatticeBox = { min: [uniform(random, -2, 0), uniform(random, -2, 0), uniform(random, -2, 0)], max: [uniform(random, 0.1, 2), uniform(random, 0.1, 2), uniform(random, 0.1, 2)] };
      const rest = Float64Array.from({ length: 3 * 40 }, (_, i) => uniform(random, box.min[i % 3]! - 0.2, box.max[i % 3]! + 0.2));
      const normals = new Float64Array(rest.length);
      for (let v = 0; v < rest.length; v += 3) new Vector3(uniform(random, -1, 1), uniform(random, -1, 1), uniform(random, -1, 1)).normalize().toArray(normals, v);
      const lattice = Float64Array.from({ length: LATTICE_FLOATS }, () => uniform(random, -0.4, 0.4));
      const deformer = new LatticeDeformer(box, rest);
      const fast = new Float64Array(rest.length), reference = new Float64Array(rest.length);
      const fastNormals = new Float64Array(rest.length), referenceNormals = new Float64Array(rest.length);
      deformer.deform(lattice, fast);
      for (let v = 0; v < rest.length; v += 3) {
        deformer.deformNormal(lattice, v / 3, normals, fastNormals);
        deformVertex(box, lattice, rest[v]!, rest[v + 1]!, rest[v + 2]!, reference, v, normals[v], normals[v + 1], normals[v + 2], referenceNormals, v);
      }
      fast.forEach((value, i) => expect(value).toBeCloseTo(reference[i]!, 12));
      fastNormals.forEach((value, i) => expect(value).toBeCloseTo(referenceNormals[i]!, 12));
    }
  });

  it('seed 42: a collider’s bounds, found from its lattice alone, hold its deformed proxy (clamped lattices too)', () => {
    const random = mulberry32(42);
    let clamped = 0;
    for (const model of ['ball', 'torus', 'fish', 'box', 'floor']) {
      const box = objectBox({ model, custom: undefined });
      const collider = new Collider(0, model, box, proxyMesh({ model, custom: undefined }));
      for (let n = 0; n < 30; n++) {
        const deformed = randomPose(random);
        // Random lattices, and every other one flattening the model onto a plane (clamped).
        const size = Math.max(...box.max.map((v, i) => v - box.min[i]!));
        for (let i = 0; i < LATTICE_FLOATS; i++) deformed.lattice[i] = uniform(random, -0.3, 0.3) * size;
        if (n % 2) {
          const axis = n % 3, squash = uniform(random, 0.99, 1);
          for (let p = 0; p < 64; p++) deformed.lattice[3 * p + axis] = -squash * (restCoordinate(box, p, axis) - (box.min[axis]! + box.max[axis]!) / 2);
        }
        collider.update(deformed);
        const bounds = collider.bounds.clone().expandByScalar(1e-9);
        expect(bounds.containsBox(collider.worldBox), `${model}, pose ${n}`).toBe(true);
        if (collider.latticeShare < 1) clamped++;
      }
    }
    expect(clamped).toBeGreaterThan(20);
  });

  it('an unmoved, undeformed collider is not updated again', () => {
    const ball = new Collider(0, 'ball', ballBox, proxyMesh({ model: 'ball', custom: undefined }));
    const still = pose(new Vector3(0, 1, 0), new Quaternion(), 1);
    expect(ball.update(still)).toBe(true);
    const version = ball.version;
    expect(ball.update(still)).toBe(false);
    expect(ball.version).toBe(version);
  });

  it('a lattice that would flatten the proxy is clamped so no triangle degenerates', () => {
    const box = new Collider(0, 'box', ballBox, boxProxy(ballBox));
    const flat = pose(new Vector3(), new Quaternion(), 1);
    // Every control point moved to y = 0: the box's four sides would be zero-area triangles.
    for (let p = 0; p < 64; p++) flat.lattice[3 * p + 1] = -(-0.5 + (Math.floor(p / 4) % 4) / 3);
    box.update(flat);
    expect(box.latticeShare).toBeLessThan(1);
    expect(box.latticeShare).toBeGreaterThan(0);
    const height = box.worldBox.max.y - box.worldBox.min.y;
    expect(height).toBeGreaterThanOrEqual(0.02); // each side keeps at least 2 % of its area
    expect(height).toBeLessThan(1); // and the proxy still follows most of the squash
    // Half of that squash is no problem, and is not clamped.
    for (let i = 0; i < flat.lattice.length; i++) flat.lattice[i]! /= 2;
    box.update(flat);
    expect(box.latticeShare).toBe(1);
    expect(box.worldBox.max.y - box.worldBox.min.y).toBeCloseTo(0.5, 5);
  });
});

// A ball on a straight-segment path bouncing on the floor: V-shaped dips to y = 0.3, so its
// bottom (at y − 0.5) goes 0.2 under the floor's top (y = 0) and back at each bounce.
const BOUNCE = [[-4, 2, 0], [-3, 0.3, 0], [-2, 1.5, 0], [-1, 0.3, 0], [0, 1.2, 0], [1, 0.3, 0], [2, 1, 0]] as const;
const DURATION = 3;
const FPS = 30;

function bounceScene(extraTracks: Record<string, unknown>[] = [], ball: Record<string, unknown> = {}) {
  return restore(rawScene({
    settings: { fps: FPS, duration: DURATION },
    objects: [object('floor', 'floor'), object('ball', 'ball', ball)],
    paths: [{ id: 'p', name: 'Bounce', points: BOUNCE, smoothness: 0 }],
    tracks: [track('move', 'motionPath', 'ball', [linearClip('m', 0, DURATION, { pathId: 'p' })]), ...extraTracks],
  }));
}

/** The ball's height at t: progress is arc length on the polyline (easing None). */
function analyticHeight(t: number): number {
  const lengths = BOUNCE.slice(1).map((p, i) => Math.hypot(p[0] - BOUNCE[i]![0], p[1] - BOUNCE[i]![1]));
  let s = (t / DURATION) * lengths.reduce((x, y) => x + y, 0);
  for (let i = 0; i < lengths.length; i++) {
    if (s <= lengths[i]! || i === lengths.length - 1) return BOUNCE[i]![1] + (BOUNCE[i + 1]![1] - BOUNCE[i]![1]) * Math.min(1, s / lengths[i]!);
    s -= lengths[i]!;
  }
  throw new Error('unreachable');
}

describe('the timeline sweep', () => {
  it('finds one contact per bounce, from where the ball–floor distance crosses zero to where it comes back', () => {
    const markers = contactMarkers(bounceScene());
    const distance = (frame: number) => analyticHeight(frame / FPS) - 0.5;
    const downs: number[] = [], ups: number[] = [];
    for (let f = 1; f <= DURATION * FPS; f++) {
      if (distance(f - 1) > 0 && distance(f) <= 0) downs.push(f);
      if (distance(f - 1) <= 0 && distance(f) > 0) ups.push(f - 1);
    }
    expect(downs).toHaveLength(3);
    expect(markers.map((m) => [m.a, m.b])).toEqual([['floor', 'ball'], ['floor', 'ball'], ['floor', 'ball']]);
    markers.forEach((marker, k) => {
      expect(Math.abs(marker.startFrame - downs[k]!)).toBeLessThanOrEqual(1);
      expect(Math.abs(marker.endFrame - ups[k]!)).toBeLessThanOrEqual(1);
      expect(marker.start).toBeCloseTo(marker.startFrame / FPS, 9);
      expect(marker.point[0]).toBeCloseTo(BOUNCE[2 * k + 1]![0], 0);
      expect(marker.normal[1]).toBeLessThan(-0.99); // from the ball (b) towards the floor (a)
    });
  });

  it('agrees with the live check of each frame', () => {
    const doc = bounceScene();
    const markers = contactMarkers(doc);
    const live = new CollisionWorld();
    for (let f = 0; f <= DURATION * FPS; f++) {
      const inSweep = markers.some((m) => m.startFrame <= f && f <= m.endFrame);
      expect(live.stepAt(doc, f / FPS) > 0, `frame ${f}`).toBe(inSweep);
    }
  });

  it('a squash that widens the ball moves its contact with a wall earlier, and adds none where the ball passes above the floor', () => {
    // The ball glides along x, 10 cm above the floor, towards a box whose face is at x = 1.
    const make = (squash: boolean) => restore(rawScene({
      settings: { fps: FPS, duration: 2 },
      objects: [object('floor', 'floor'), object('ball', 'ball', { position: [-2, 0.6, 0] }), object('wall', 'box', { position: [1.45, 0.45, 0] })],
      paths: [{ id: 'p', name: 'Roll', points: [[-2, 0.6, 0], [1, 0.6, 0]], smoothness: 0 }],
      tracks: [
        track('move', 'motionPath', 'ball', [linearClip('m', 0, 2, { pathId: 'p' })]),
        ...(squash ? [track('sq', 'squashStretch', 'ball', [linearClip('s', 1.3, 0.3, { squashOrStretch: 'squash', squashFactor: 0.3, scaleCenter: 'bottomCenter' })])] : []),
      ],
    }));
    const plain = contactMarkers(make(false));
    const squashed = contactMarkers(make(true));
    const wallContact = (markers: typeof plain) => markers.find((m) => m.a === 'ball' && m.b === 'wall');
    const onFloor = (markers: typeof plain) => markers.filter((m) => m.a === 'floor' && m.b === 'ball');
    expect(onFloor(plain)).toEqual([]);
    expect(onFloor(squashed)).toEqual([]); // squashed about its bottom: still above the floor
    expect(wallContact(squashed)!.startFrame).toBeLessThan(wallContact(plain)!.startFrame);
    // As the geometry says: paused at x = 0.175 (the squash's middle), the ball is 0.913 wide each
    // side at its widest, which reaches the wall at x = 1; unsquashed it would not.
    const doc = make(true);
    const world = new CollisionWorld();
    const first = wallContact(squashed)!.startFrame;
    const ballOnWall = (t: number) => {
      const count = world.stepAt(doc, t);
      return Array.from({ length: count }, (_, i) => world.contact(i)).some((c) => c.a === 1 && c.b === 2);
    };
    expect(ballOnWall(first / FPS)).toBe(true);
    expect(ballOnWall((first - 1) / FPS)).toBe(false);
    expect(first / FPS).toBeGreaterThan(1.3);
    expect(first / FPS).toBeLessThan(1.45 + 1e-9);
  });

  it('sees a bounce that only touches the floor between two frames, whatever the frames’ phase', () => {
    // The path's low vertices put the ball's bottom exactly on the floor: it touches at one instant.
    const touching = BOUNCE.map(([x, y, z]) => [x, y === 0.3 ? 0.5 : y, z]);
    for (const shift of [0, 0.007, 0.013, 0.02, 0.027]) {
      const doc = restore(rawScene({
        settings: { fps: FPS, duration: DURATION + 0.1 },
        objects: [object('floor', 'floor'), object('ball', 'ball', { position: BOUNCE[0] })],
        paths: [{ id: 'p', name: 'Bounce', points: touching, smoothness: 0 }],
        tracks: [track('move', 'motionPath', 'ball', [linearClip('m', shift, DURATION, { pathId: 'p' })])],
      }));
      expect(contactMarkers(doc).map((m) => m.b), `shifted by ${shift} s`).toEqual(['ball', 'ball', 'ball']);
    }
  });

  it('does not take a fast ball gliding past a wall, nearer than it travels in half a frame, for a contact', () => {
    // 6 units a second along x, 5 cm beside a wall's face (the gap is 2 cm; half a frame is 10 cm of travel).
    const doc = restore(rawScene({
      settings: { fps: FPS, duration: 1 },
      objects: [object('ball', 'ball', { position: [-3, 2, 0] }), object('wall', 'box', { position: [0, 2, 0.5 + 0.45 + 0.05] })],
      paths: [{ id: 'p', name: 'Pass', points: [[-3, 2, 0], [3, 2, 0]], smoothness: 0 }],
      tracks: [track('move', 'motionPath', 'ball', [linearClip('m', 0, 1, { pathId: 'p' })])],
    }));
    expect(contactMarkers(doc)).toEqual([]);
  });

  it('leaves out objects that are not colliders, and hidden ones', () => {
    expect(contactMarkers(bounceScene([], { collider: false }))).toEqual([]);
    expect(contactMarkers(bounceScene([], { hidden: true }))).toEqual([]);
  });
});

describe('the collider flag in documents', () => {
  it('reads as on when a document does not have it, and is repaired with a warning when it is not a boolean', async () => {
    const { parseScene } = await import('../../src/io/restore');
    expect(bounceScene().objects.every((o) => o.collider)).toBe(true);
    const result = parseScene(rawScene({ objects: [object('cloud', 'ball', { collider: 'no' })] }));
    expect(result.ok && result.doc.objects[0]!.collider).toBe(true);
    expect(result.ok && result.warnings).toEqual(['objects[0].collider: expected true or false, got "no"; using true']);
  });
});
