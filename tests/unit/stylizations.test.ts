// The four basic stylizations evaluated end to end (paper §4.2.2 and §5.1.3): small documents go
// through parseScene, then evaluate(doc, t) gives each object's pose.
import { describe, expect, it } from 'vitest';
import { Euler, Quaternion, Vector3 } from 'three';
import { evaluate } from '../../src/engine/evaluate';
import { deformVertex, type LatticeBox } from '../../src/engine/ffd';
import { presetGraph } from '../../src/engine/cluster';
import type { Pose } from '../../src/engine/compile';
import type { SceneDoc } from '../../src/engine/schema';
import catalog from '../../src/engine/model-catalog.json';
import demoScene from '../../src/io/demo-scene.json';
import { linearClip, object, rawScene, restore, track, type Raw } from './helpers/scene';
import { mulberry32, uniform, type Random } from './helpers/random';

type V3 = [number, number, number];
const DEG = Math.PI / 180;
const boxOf = (model: keyof typeof catalog): LatticeBox => catalog[model] as unknown as LatticeBox;

function poseOf(doc: SceneDoc, t: number, id: string): Pose {
  const pose = evaluate(doc, t).find((p) => p.objectId === id);
  if (!pose) throw new Error(`no pose for ${id}`);
  return pose;
}

/** A deep copy of a pose, since evaluate reuses its buffers. */
const snapshot = (pose: Pose) => ({
  position: pose.position.toArray(),
  quaternion: pose.quaternion.toArray(),
  lattice: Array.from(pose.lattice),
  trail: { direction: pose.trail.direction.toArray(), length: pose.trail.length },
});

const deformed = (box: LatticeBox, lattice: Float64Array, p: V3): V3 => {
  const out: V3 = [0, 0, 0];
  deformVertex(box, lattice, p[0], p[1], p[2], out, 0);
  return out;
};

function randomPointIn(random: Random, box: LatticeBox): V3 {
  return [0, 1, 2].map((a) => uniform(random, box.min[a]!, box.max[a]!)) as V3;
}

const expectVec = (got: ArrayLike<number>, want: ArrayLike<number>, tolerance: number) => {
  for (let a = 0; a < want.length; a++) expect(Math.abs(got[a]! - want[a]!), `component ${a}: ${got[a]} vs ${want[a]}`).toBeLessThan(tolerance);
};

/** Same rotation (q and −q are the same). */
const expectSameRotation = (q: Quaternion, want: Quaternion) => expect(Math.abs(q.dot(want))).toBeCloseTo(1, 10);

const smoothstep = (x: number) => 3 * x * x - 2 * x * x * x;

// ─── Motion Path ──────────────────────────────────────────────────────────────────────────────

describe('Motion Path (paper §4.2.2, §5.1.3)', () => {
  // Three straight segments of lengths 2, 3, 1: total 6.
  const polyline: V3[] = [[0, 0, 0], [2, 0, 0], [2, 3, 0], [2, 3, -1]];
  const pathDoc = (params: Raw, smoothness = 0, points: V3[] = polyline) =>
    restore(rawScene({
      objects: [object('duck', 'duck', { position: [9, 9, 9] })],
      paths: [{ id: 'p', name: 'p', points, smoothness }],
      tracks: [track('t', 'motionPath', 'duck', [linearClip('c', 1, 2, { pathId: 'p', ...params })])],
    }));

  /** Distance from q to the polyline and the arc length at the closest point. */
  function project(q: V3, points: V3[]): { distance: number; arc: number } {
    let best = { distance: Infinity, arc: 0 };
    let arc = 0;
    for (let i = 0; i + 1 < points.length; i++) {
      const a = new Vector3(...points[i]!), b = new Vector3(...points[i + 1]!);
      const ab = b.clone().sub(a);
      const f = Math.min(1, Math.max(0, new Vector3(...q).sub(a).dot(ab) / ab.lengthSq()));
      const distance = a.clone().addScaledVector(ab, f).distanceTo(new Vector3(...q));
      if (distance < best.distance) best = { distance, arc: arc + f * ab.length() };
      arc += ab.length();
    }
    return best;
  }

  it('leaves the object where it stands before the clip, starts at the first vertex, ends at the last and holds it', () => {
    const doc = pathDoc({});
    for (const t of [0, 0.99]) expectVec(poseOf(doc, t, 'duck').position.toArray(), [9, 9, 9], 1e-6);
    expectVec(poseOf(doc, 1, 'duck').position.toArray(), [0, 0, 0], 1e-6);
    for (const t of [3, 10]) expectVec(poseOf(doc, t, 'duck').position.toArray(), [2, 3, -1], 1e-6);
  });

  it('with Smoothness 0 stays on the straight segments, at the arc length given by progress (seed 17)', () => {
    const doc = pathDoc({});
    const random = mulberry32(17);
    const sampleSpacing = 6 / 511; // the path is baked into 512 samples by arc length
    for (let n = 0; n < 200; n++) {
      const u = random();
      const q = poseOf(doc, 1 + 2 * u, 'duck').position.toArray() as V3;
      const { distance, arc } = project(q, polyline);
      // A sample interval that straddles a corner cuts it by less than half a sample spacing.
      expect(distance).toBeLessThan(sampleSpacing / 2);
      // three's arc-length table is approximate where the spline slows at the vertices: allow 0.5 %.
      expect(Math.abs(arc - 6 * u)).toBeLessThan(0.005 * 6);
    }
    // Mid-segment points are on the segment to float precision.
    for (const [u, want] of [[0.5 / 6, [0.5, 0, 0]], [3.5 / 6, [2, 1.5, 0]], [5.5 / 6, [2, 3, -0.5]]] as const) {
      const q = poseOf(doc, 1 + 2 * u, 'duck').position.toArray() as V3;
      expect(project(q, polyline).distance).toBeLessThan(1e-5);
      expectVec(q, want, 0.005 * 6);
    }
  });

  it('follows progress through the Easing curve (default Slow-in & Slow-out)', () => {
    const doc = restore(rawScene({
      objects: [object('duck')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [10, 0, 0]], smoothness: 0.5 }],
      tracks: [track('t', 'motionPath', 'duck', [{ id: 'c', start: 0, duration: 1, params: { pathId: 'p' } }])],
    }));
    for (const u of [0.1, 0.25, 0.5, 0.8]) expect(poseOf(doc, u, 'duck').position.x).toBeCloseTo(10 * smoothstep(u), 3);
  });

  it('adds Path Offset to the position on the path', () => {
    const plain = pathDoc({});
    const offset = pathDoc({ pathOffset: [0.5, -1, 2] });
    for (const t of [1, 1.3, 2, 2.9, 5]) {
      const a = poseOf(plain, t, 'duck').position.clone();
      const b = poseOf(offset, t, 'duck').position.clone();
      expectVec(b.sub(a).toArray(), [0.5, -1, 2], 1e-6);
    }
  });

  it('does not rotate the object unless Is Rotate To Path is set', () => {
    const doc = pathDoc({ rotateToPath: false });
    expectSameRotation(poseOf(doc, 2, 'duck').quaternion, new Quaternion());
  });

  it('Is Rotate To Path turns each Align Axis onto the tangent of a straight path', () => {
    const axes: Record<string, V3> = { '+X': [1, 0, 0], '-X': [-1, 0, 0], '+Y': [0, 1, 0], '-Y': [0, -1, 0], '+Z': [0, 0, 1], '-Z': [0, 0, -1] };
    for (const [alignAxis, axis] of Object.entries(axes)) {
      const doc = pathDoc({ rotateToPath: true, alignAxis }, 0.5, [[1, 1, 1], [4, 5, 1]]);
      for (const t of [1.2, 2, 2.8]) {
        const aligned = new Vector3(...axis).applyQuaternion(poseOf(doc, t, 'duck').quaternion);
        expectVec(aligned.toArray(), [0.6, 0.8, 0], 1e-5); // float32 path samples
      }
    }
  });

  it('Is Rotate To Path follows the tangent of a curved path (finite differences of the position)', () => {
    const points: V3[] = [[0, 0, 0], [2, 1, 0], [3, 3, 1], [1, 4, 2], [-1, 3, 0]];
    const doc = pathDoc({ rotateToPath: true, alignAxis: '+Z' }, 1, points);
    for (const t of [1.3, 1.7, 2.2, 2.6]) {
      const ahead = poseOf(doc, t + 0.004, 'duck').position.clone();
      const behind = poseOf(doc, t - 0.004, 'duck').position.clone();
      const tangent = ahead.sub(behind).normalize();
      const aligned = new Vector3(0, 0, 1).applyQuaternion(poseOf(doc, t, 'duck').quaternion);
      expect(aligned.angleTo(tangent)).toBeLessThan(0.02);
    }
  });
});

// ─── Rotate ───────────────────────────────────────────────────────────────────────────────────

describe('Rotate (paper §5.1.3: linear interpolation from Start to End Rotation)', () => {
  const fromDegrees = (d: V3) => new Quaternion().setFromEuler(new Euler(d[0] * DEG, d[1] * DEG, d[2] * DEG, 'XYZ'));
  const rotateDoc = (clip: Raw) => restore(rawScene({ objects: [object('duck')], tracks: [track('t', 'rotate', 'duck', [clip])] }));
  const params = { startRotation: [10, 20, 30], endRotation: [50, -40, 90] };

  it('goes from Start Rotation to End Rotation, halfway at t = 0.5 with Easing None at speeds 1', () => {
    const doc = rotateDoc(linearClip('c', 0, 1, params));
    expectSameRotation(poseOf(doc, 0, 'duck').quaternion, fromDegrees([10, 20, 30]));
    expectSameRotation(poseOf(doc, 0.5, 'duck').quaternion, fromDegrees([30, -10, 60]));
    expectSameRotation(poseOf(doc, 0.25, 'duck').quaternion, fromDegrees([20, 5, 45]));
    expectSameRotation(poseOf(doc, 1, 'duck').quaternion, fromDegrees([50, -40, 90]));
    expectSameRotation(poseOf(doc, 7, 'duck').quaternion, fromDegrees([50, -40, 90]));
  });

  it('uses the eased progress with the default Slow-in & Slow-out', () => {
    const doc = rotateDoc({ id: 'c', start: 0, duration: 2, params: { startRotation: [0, 0, 0], endRotation: [0, 120, 0] } });
    for (const t of [0.3, 0.5, 1.4]) expectSameRotation(poseOf(doc, t, 'duck').quaternion, fromDegrees([0, 120 * smoothstep(t / 2), 0]));
  });

  it('leaves position and lattice alone', () => {
    const pose = poseOf(rotateDoc(linearClip('c', 0, 1, params)), 0.5, 'duck');
    expect(pose.position.toArray()).toEqual([0, 0, 0]);
    expect(pose.lattice.every((x) => x === 0)).toBe(true);
  });
});

// ─── Scale ────────────────────────────────────────────────────────────────────────────────────

describe('Scale (paper §5.1.3: translate by −Scale Center, scale, translate back)', () => {
  const box = boxOf('duck');
  const mid = (a: number) => (box.min[a]! + box.max[a]!) / 2;
  const centers: Record<string, V3> = {
    center: [mid(0), mid(1), mid(2)],
    topCenter: [mid(0), box.max[1]!, mid(2)],
    bottomCenter: [mid(0), box.min[1]!, mid(2)],
    freeform: [0.2, -0.1, 0.3],
  };
  const scaleDoc = (scaleCenter: string) => restore(rawScene({
    objects: [object('duck')],
    tracks: [track('t', 'scale', 'duck', [linearClip('c', 0, 2, { startScale: [0.8, 1.2, 1], endScale: [2, 0.5, 1.5], scaleCenter, scaleCenterPoint: [0.2, -0.1, 0.3] })])],
  }));

  for (const [option, c] of Object.entries(centers)) {
    it(`deforms every point p to C + (p − C)·s about the ${option} Scale Center (seed 23)`, () => {
      const doc = scaleDoc(option);
      const random = mulberry32(23);
      for (const [t, s] of [[0, [0.8, 1.2, 1]], [1, [1.4, 0.85, 1.25]], [2, [2, 0.5, 1.5]], [9, [2, 0.5, 1.5]]] as const) {
        const lattice = poseOf(doc, t, 'duck').lattice;
        for (let n = 0; n < 50; n++) {
          const p = randomPointIn(random, box);
          expectVec(deformed(box, lattice, p), [0, 1, 2].map((a) => c[a]! + (p[a]! - c[a]!) * s[a]!), 1e-5);
        }
      }
    });
  }

  it('bottomCenter keeps the bottom face where it is', () => {
    const lattice = poseOf(scaleDoc('bottomCenter'), 2, 'duck').lattice;
    for (const [x, z] of [[0, 0], [0.3, -0.2], [box.max[0]!, box.min[2]!]] as const) {
      expect(deformed(box, lattice, [x, box.min[1]!, z])[1]).toBeCloseTo(box.min[1]!, 6);
    }
    // ... while the top moves down, since End Scale squashes y by 0.5.
    expect(deformed(box, lattice, [0, box.max[1]!, 0])[1]).toBeCloseTo(box.min[1]! + 0.5 * (box.max[1]! - box.min[1]!), 6);
  });

  it('at scale 1 leaves the lattice at rest', () => {
    const doc = restore(rawScene({ objects: [object('duck')], tracks: [track('t', 'scale', 'duck', [linearClip('c', 0, 1, { startScale: [1, 1, 1] })])] }));
    expect(poseOf(doc, 0, 'duck').lattice.every((x) => x === 0)).toBe(true);
  });
});

// ─── Bend ─────────────────────────────────────────────────────────────────────────────────────

// Bend: tests/unit/bend.test.ts.

// ─── Composition ──────────────────────────────────────────────────────────────────────────────

describe('combining tracks', () => {
  const scaleClip = linearClip('s1', 0, 1, { endScale: [1.4, 0.7, 1.1], scaleCenter: 'bottomCenter' });
  const bendClip = linearClip('b1', 0, 1, { bendFactor: 0.8, bendDirection: '+Z' });
  const lattice = (tracks: Raw[], objects = [object('duck')], groups: Raw[] = [], id = 'duck', t = 0.6) =>
    Array.from(poseOf(restore(rawScene({ objects, groups, tracks })), t, id).lattice);

  it('a group track applies to every member, each on its own lattice', () => {
    const objects = [object('duck'), object('fish', 'fish'), object('ball', 'ball')];
    const groups = [{ id: 'g', name: 'g', members: ['duck', 'fish'] }];
    const byGroup = [track('t', 'scale', 'group:g', [scaleClip])];
    for (const id of ['duck', 'fish']) {
      const alone = lattice([track('t', 'scale', id, [scaleClip])], objects, [], id);
      expect(lattice(byGroup, objects, groups, id)).toEqual(alone);
      expect(alone.some((x) => x !== 0)).toBe(true);
    }
    expect(lattice(byGroup, objects, groups, 'ball').every((x) => x === 0)).toBe(true); // not a member
  });

  it('a group motion path moves the group as a whole: its centre along the path, each member keeping its place around it', () => {
    const doc = restore(rawScene({
      objects: [object('duck'), object('fish', 'fish', { position: [4, 2, 0] })],
      groups: [{ id: 'g', name: 'g', members: ['duck', 'fish'] }],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [4, 0, 0]], smoothness: 0 }],
      tracks: [track('t', 'motionPath', 'group:g', [linearClip('c', 0, 1, { pathId: 'p' })])],
    }));
    // The centre (2, 1, 0) at the path's middle (2, 0, 0): the duck 2 to the left and 1 below, the fish as far the other way.
    expectVec(poseOf(doc, 0.5, 'duck').position.toArray(), [0, -1, 0], 1e-6);
    expectVec(poseOf(doc, 0.5, 'fish').position.toArray(), [4, 1, 0], 1e-6);
  });

  it('two motion path tracks hand over: a playing clip beats one that has ended, whichever track it is on', () => {
    const doc = restore(rawScene({
      objects: [object('duck')],
      paths: [
        { id: 'long', name: 'long', points: [[0, 0, 0], [4, 0, 0]], smoothness: 0 },
        { id: 'short', name: 'short', points: [[0, 0, 0], [0, 0, 2]], smoothness: 0 },
      ],
      tracks: [
        track('a', 'motionPath', 'duck', [linearClip('a1', 0, 4, { pathId: 'long' })]),
        track('b', 'motionPath', 'duck', [linearClip('b1', 0.5, 0.5, { pathId: 'short' })]),
      ],
    }));
    expectVec(poseOf(doc, 0.75, 'duck').position.toArray(), [0, 0, 1], 1e-6); // b started last and plays
    expectVec(poseOf(doc, 2, 'duck').position.toArray(), [2, 0, 0], 1e-6); // b has ended: a, still playing, places it
    expectVec(poseOf(doc, 5, 'duck').position.toArray(), [4, 0, 0], 1e-6); // both ended: a ended last
  });

  it('a group turned to its path turns as one body', () => {
    const doc = restore(rawScene({
      objects: [object('duck'), object('fish', 'fish', { position: [2, 0, 0], rotation: [0, 30, 0] })],
      groups: [{ id: 'g', name: 'g', members: ['duck', 'fish'] }],
      // Heading −Z: turning +X onto the path is a quarter turn about +Y.
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [0, 0, -4]], smoothness: 0 }],
      tracks: [track('t', 'motionPath', 'group:g', [linearClip('c', 0, 1, { pathId: 'p', rotateToPath: true })])],
    }));
    const duck = poseOf(doc, 0.5, 'duck'), fish = poseOf(doc, 0.5, 'fish');
    // The members 2 apart along X at rest are 2 apart along the path (−Z) now, centred on it.
    expectVec(duck.position.toArray(), [0, 0, -1], 1e-6);
    expectVec(fish.position.toArray(), [0, 0, -3], 1e-6);
    // Each keeps its own rotation relative to the other: the fish still 30° from the duck.
    expect((duck.quaternion.angleTo(fish.quaternion) * 180) / Math.PI).toBeCloseTo(30, 6);
  });

  it('a muted track does nothing', () => {
    const doc = restore(rawScene({
      objects: [object('duck', 'duck', { position: [1, 2, 3] })],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [4, 0, 0]] }],
      tracks: [
        track('b', 'bend', 'duck', [bendClip], { muted: true }),
        track('r', 'rotate', 'duck', [linearClip('r1', 0, 1, {})], { muted: true }),
        track('m', 'motionPath', 'duck', [linearClip('m1', 0, 1, { pathId: 'p' })], { muted: true }),
      ],
    }));
    const pose = poseOf(doc, 0.5, 'duck');
    expect(pose.position.toArray()).toEqual([1, 2, 3]);
    expectSameRotation(pose.quaternion, new Quaternion());
    expect(pose.lattice.every((x) => x === 0)).toBe(true);
  });

  it('two deforming tracks add their lattice displacements (paper §5), and a scaling scales the others’ too (§5.1.3)', () => {
    const scaled = lattice([track('s', 'scale', 'duck', [scaleClip])]);
    const bent = lattice([track('b', 'bend', 'duck', [bendClip])]);
    const both = lattice([track('s', 'scale', 'duck', [scaleClip]), track('b', 'bend', 'duck', [bendClip])]);
    // The Scale node scales each FFD vertex where the bend put it: S (p + d) = S p + S d, S at t = 0.6.
    const factors = [1.4, 0.7, 1.1].map((end) => 1 + 0.6 * (end - 1));
    expectVec(both, scaled.map((x, i) => x + factors[i % 3]! * bent[i]!), 1e-6);
    const twice = lattice([track('b', 'bend', 'duck', [bendClip]), track('b2', 'bend', 'duck', [{ ...bendClip, id: 'b2' }])]);
    expectVec(twice, bent.map((x) => 2 * x), 1e-6);
  });

  it('two Scale clips of 2× on one object make it 4× as large, not 3× (they multiply)', () => {
    const box = boxOf('duck');
    const double = (id: string) => linearClip(id, 0, 1, { startScale: [2, 2, 2], endScale: [2, 2, 2], scaleCenter: 'center' });
    const doc = restore(rawScene({ objects: [object('duck')], tracks: [track('a', 'scale', 'duck', [double('a1')]), track('b', 'scale', 'duck', [double('b1')])] }));
    const lattice = poseOf(doc, 0.5, 'duck').lattice;
    const centre = [0, 1, 2].map((a) => (box.min[a]! + box.max[a]!) / 2) as V3;
    const corner = deformed(box, lattice, box.max as unknown as V3);
    expectVec(corner.map((x, a) => x - centre[a]!), [0, 1, 2].map((a) => 4 * (box.max[a]! - centre[a]!)), 1e-5);
  });

  it('Scale clips about different centres compose in track order: C₂ + s₂ (C₁ + s₁ (p − C₁) − C₂)', () => {
    const box = boxOf('duck');
    const first = linearClip('a1', 0, 1, { startScale: [1.5, 0.5, 1], endScale: [1.5, 0.5, 1], scaleCenter: 'bottomCenter' });
    const second = linearClip('b1', 0, 1, { startScale: [2, 3, 0.5], endScale: [2, 3, 0.5], scaleCenter: 'freeform', scaleCenterPoint: [0.1, 0.2, -0.1] });
    const doc = restore(rawScene({ objects: [object('duck')], tracks: [track('a', 'scale', 'duck', [first]), track('b', 'scale', 'duck', [second])] }));
    const lattice = poseOf(doc, 0.5, 'duck').lattice;
    const c1: V3 = [(box.min[0] + box.max[0]) / 2, box.min[1], (box.min[2] + box.max[2]) / 2];
    const c2: V3 = [0.1, 0.2, -0.1];
    const random = mulberry32(31);
    for (let n = 0; n < 20; n++) {
      const p = randomPointIn(random, box);
      const want = p.map((x, a) => c2[a]! + [2, 3, 0.5][a]! * (c1[a]! + [1.5, 0.5, 1][a]! * (x - c1[a]!) - c2[a]!));
      expectVec(deformed(box, lattice, p), want, 1e-5);
    }
  });
});

// ─── Evaluation properties ────────────────────────────────────────────────────────────────────

describe('evaluate', () => {
  it('is deterministic: returning to a time gives the same poses, whatever came between (seed 8)', () => {
    const doc = restore(demoScene);
    const random = mulberry32(8);
    for (let n = 0; n < 30; n++) {
      const t1 = uniform(random, -0.5, 4.5);
      const first = evaluate(doc, t1).map(snapshot);
      evaluate(doc, uniform(random, -0.5, 4.5));
      expect(evaluate(doc, t1).map(snapshot)).toEqual(first);
      // A freshly restored copy (fresh caches) agrees too.
      expect(evaluate(restore(demoScene), t1).map(snapshot)).toEqual(first);
    }
  });

  it('a Reverse clip at local time u equals the Forward clip at 1 − u (seed 12)', () => {
    const make = (direction: string) => restore(rawScene({
      objects: [object('fish', 'fish')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [2, 1, 0], [3, 3, 1]], smoothness: 0.7 }],
      tracks: ['motionPath', 'bend', 'rotate', 'scale'].map((stylization) => {
        const params = stylization === 'motionPath' ? { pathId: 'p', rotateToPath: true } : {};
        // Slow-in is asymmetric, so flipping the curve instead of local time would show.
        return track(stylization, stylization, 'fish', [{ id: stylization, start: 1, duration: 2, direction, easing: { mode: 'slowIn', endSpeed: 3 }, params }]);
      }),
    }));
    const forward = make('forward'), reverse = make('reverse');
    const random = mulberry32(12);
    for (let n = 0; n < 40; n++) {
      const u = random();
      const a = snapshot(poseOf(reverse, 1 + 2 * u, 'fish'));
      const b = snapshot(poseOf(forward, 1 + 2 * (1 - u), 'fish'));
      expectVec(a.position, b.position, 1e-6);
      expectVec(a.lattice, b.lattice, 1e-6);
      expect(Math.abs(new Quaternion(...a.quaternion).dot(new Quaternion(...b.quaternion)))).toBeCloseTo(1, 9);
    }
  });
});

// ─── Custom node graphs (paper §5.3) ──────────────────────────────────────────────────────────

describe('a track running its own node graph', () => {
  // Up to 1 at the middle and back to 0: a "there and back" custom curve.
  const curve = [
    { time: 0, value: 0, inTangent: 0, outTangent: 0 },
    { time: 0.5, value: 1, inTangent: 0, outTangent: 0 },
    { time: 1, value: 0, inTangent: 0, outTangent: 0 },
  ];
  function graphDoc(effect: 'custom' | 'rotate', clip: Raw) {
    const graph = presetGraph('rotate', 'g');
    for (const node of graph.nodes) {
      if (node.kind === 'animation') node.curve = curve;
      if (node.kind === 'effect') node.stylization = effect;
    }
    return restore(rawScene({ objects: [object('duck')], graphs: [graph], tracks: [track('t', 'rotate', 'duck', [clip], { graphId: 'g' })] }));
  }
  const yAngle = (q: Quaternion) => (2 * Math.atan2(q.y, q.w)) / DEG;
  const params = { startRotation: [0, 0, 0], endRotation: [0, 90, 0] };

  it("with a Custom Effect node uses the graph's curve, not the clip's Easing", () => {
    const doc = graphDoc('custom', linearClip('c', 0, 1, params));
    expect(yAngle(poseOf(doc, 0.25, 'duck').quaternion)).toBeCloseTo(90 * 0.5, 6); // smoothstep(0.5) of the first half
    expect(yAngle(poseOf(doc, 0.5, 'duck').quaternion)).toBeCloseTo(90, 6);
    expect(yAngle(poseOf(doc, 1, 'duck').quaternion)).toBeCloseTo(0, 6);
  });

  it("with a preset Effect node applies the clip's Easing to the graph's curve ends", () => {
    // Easing None with Start Speed 4: slope 4 leaving (0, 0), where the custom curve has slope 0.
    const doc = graphDoc('rotate', { id: 'c', start: 0, duration: 1, easing: { mode: 'none', startSpeed: 4, endSpeed: 0 }, params });
    const h = 1e-4;
    expect(yAngle(poseOf(doc, h, 'duck').quaternion) / 90 / h).toBeCloseTo(4, 2);
    expect(yAngle(poseOf(doc, 0.5, 'duck').quaternion)).toBeCloseTo(90, 6);
  });
});
