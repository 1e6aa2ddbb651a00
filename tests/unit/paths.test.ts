// Motion paths (paper §4.1, §4.2.2): the 8 parametric shapes against their formulas, Smoothness,
// arc-length parameterisation, adaptive sampling, rotation-minimising frames, and Is Rotate To Path
// with the object's own axis. The reproductions of issue 8's review are named as such.
import { describe, expect, it } from 'vitest';
import { CatmullRomCurve3, Quaternion, Vector3 } from 'three';
import { evaluate } from '../../src/engine/evaluate';
import { bakePath, type BakedPath } from '../../src/engine/path';
import { pathFrame, samplePath, samplePathOffsets } from '../../src/engine/path-sampling';
import { defaultShape, shapePoints, shapeSchema, type PathShape } from '../../src/engine/path-shapes';
import type { MotionPath, Vec3 } from '../../src/engine/schema';
import { compactScene } from '../../src/io/compact';
import { loadDemoScene } from '../../src/io/demo';
import { parseScene } from '../../src/io/restore';
import { createPathForClip } from '../../src/store/path-edits';
import { mulberry32, uniform } from './helpers/random';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

const shape = (raw: Record<string, unknown>): PathShape => shapeSchema.parse(raw);
const path = (points: Vec3[], smoothness = 0.5, closed = false): MotionPath => ({ id: 'p', name: 'p', points, smoothness, closed });
const v = (p: readonly number[]) => new Vector3(p[0], p[1], p[2]);
const DEG = 180 / Math.PI;

describe('parametric shapes (paper §4.1)', () => {
  it('a circle puts every vertex at its radius from its position, in its plane', () => {
    const points = shapePoints(shape({ kind: 'circle', radius: 2.5, position: [1, 2, 3] }));
    expect(points.length).toBeGreaterThanOrEqual(8);
    for (const p of points) {
      expect(Math.hypot(p[0] - 1, p[2] - 3)).toBeCloseTo(2.5, 9);
      expect(p[1]).toBeCloseTo(2, 12);
    }
  });

  it('a star alternates its radius and inner radius, 2 × points vertices', () => {
    const points = shapePoints(shape({ kind: 'star', radius: 2, innerRadius: 0.8, points: 7 }));
    expect(points).toHaveLength(14);
    points.forEach((p, i) => expect(Math.hypot(p[0], p[2])).toBeCloseTo(i % 2 === 0 ? 2 : 0.8, 9));
    // Evenly spaced angles.
    points.forEach((p, i) => {
      const q = points[(i + 1) % points.length]!;
      const turn = (Math.atan2(-q[2], q[0]) - Math.atan2(-p[2], p[0]) + 2 * Math.PI) % (2 * Math.PI);
      expect(turn * DEG).toBeCloseTo(360 / 14, 6);
    });
  });

  it('a helix rises by its height over its turns', () => {
    const s = shape({ kind: 'helix', radius: 1.5, height: 4, turns: 2.25 });
    const points = shapePoints(s);
    const first = points[0]!, last = points[points.length - 1]!;
    expect(first.map((c) => c + 0)).toEqual([1.5, 0, 0]);
    expect(last[1]).toBeCloseTo(4, 9);
    // 2.25 turns end a quarter turn on: at 90°, i.e. on −Z.
    expect(last[0]).toBeCloseTo(0, 9);
    expect(last[2]).toBeCloseTo(-1.5, 9);
    // The angle swept, unwrapped vertex by vertex, is 2.25 turns; height grows with it.
    let swept = 0;
    for (let i = 1; i < points.length; i++) {
      const a = points[i - 1]!, b = points[i]!;
      const step = Math.atan2(-b[2], b[0]) - Math.atan2(-a[2], a[0]);
      swept += ((step + 3 * Math.PI) % (2 * Math.PI)) - Math.PI;
      expect(b[1] / 4).toBeCloseTo(swept / (2 * Math.PI * 2.25), 9);
      expect(Math.hypot(b[0], b[2])).toBeCloseTo(1.5, 9);
    }
    expect(swept / (2 * Math.PI)).toBeCloseTo(2.25, 9);
  });

  it('a rectangle has its four corners at ± half its width and depth', () => {
    const points = shapePoints(shape({ kind: 'rectangle', width: 4, depth: 1, position: [0, 1, 0] }));
    expect(points.map((p) => p.map((c) => Math.abs(c) + 0)).every(([x, y, z]) => x === 2 && y === 1 && z === 0.5)).toBe(true);
    expect(new Set(points.map((p) => `${Math.sign(p[0])},${Math.sign(p[2])}`)).size).toBe(4);
  });

  it('a polygon has `sides` vertices on its radius and equal sides of 2r·sin(π/n)', () => {
    for (const sides of [3, 5, 12]) {
      const points = shapePoints(shape({ kind: 'polygon', radius: 2, sides }));
      expect(points).toHaveLength(sides);
      points.forEach((p, i) => {
        expect(Math.hypot(p[0], p[2])).toBeCloseTo(2, 9);
        expect(v(p).distanceTo(v(points[(i + 1) % sides]!))).toBeCloseTo(2 * 2 * Math.sin(Math.PI / sides), 9);
      });
    }
  });

  it('an arc runs from its start angle to its end angle on its radius', () => {
    const points = shapePoints(shape({ kind: 'arc', radius: 3, startAngle: 30, endAngle: 150 }));
    const angleOf = (p: Vec3) => Math.atan2(-p[2], p[0]) * DEG;
    expect(angleOf(points[0]!)).toBeCloseTo(30, 9);
    expect(angleOf(points[points.length - 1]!)).toBeCloseTo(150, 9);
    for (const p of points) expect(Math.hypot(p[0], p[2])).toBeCloseTo(3, 9);
  });

  it('an ellipse puts its vertices on x²/a² + z²/b² = 1', () => {
    for (const p of shapePoints(shape({ kind: 'ellipse', radiusX: 3, radiusZ: 1.2 }))) {
      expect((p[0] / 3) ** 2 + (p[2] / 1.2) ** 2).toBeCloseTo(1, 9);
    }
  });

  it('a line is its length long, centred on its position', () => {
    const [a, b] = shapePoints(shape({ kind: 'line', length: 5, position: [1, 1, 1] }));
    expect(v(a!).distanceTo(v(b!))).toBeCloseTo(5, 12);
    expect(v(a!).add(v(b!)).multiplyScalar(0.5).toArray()).toEqual([1, 1, 1]);
  });

  it('a shape turns by its orientation about its position: a circle turned 90° about X stands in the XY plane', () => {
    for (const p of shapePoints(shape({ kind: 'circle', radius: 1, rotation: [90, 0, 0], position: [0, 2, 0] }))) {
      expect(p[2]).toBeCloseTo(0, 9);
      expect(Math.hypot(p[0], p[1] - 2)).toBeCloseTo(1, 9);
    }
  });

  it('every kind has defaults within the document limits', () => {
    for (const kind of ['star', 'circle', 'polygon', 'arc', 'ellipse', 'rectangle', 'helix', 'line'] as const) {
      const points = shapePoints(defaultShape(kind));
      expect(points.length).toBeGreaterThanOrEqual(2);
      expect(points.every((p) => p.every(Number.isFinite))).toBe(true);
    }
    // The largest helix and star stay within the 2,000 points a path may have.
    expect(shapePoints(shape({ kind: 'helix', turns: 50 })).length).toBeLessThanOrEqual(2000);
  });
});

/** Points at `steps` + 1 equal progress steps. */
function walk(baked: BakedPath, steps: number): Vector3[] {
  return Array.from({ length: steps + 1 }, (_, i) => {
    const p = new Vector3();
    samplePath(baked, i / steps, p);
    return p;
  });
}

describe('baking a path', () => {
  it('Smoothness 0 gives straight segments between the vertices', () => {
    const points: Vec3[] = [[0, 0, 0], [1, 2, 0], [3, 2, 1], [3, 0, 4]];
    const baked = bakePath(path(points, 0));
    const chords = points.slice(1).map((b, i) => ({ a: v(points[i]!), b: v(b) }));
    for (const p of walk(baked, 500)) {
      // On some chord: distance to the segment is zero.
      const d = Math.min(...chords.map(({ a, b }) => {
        const ab = b.clone().sub(a);
        const t = Math.min(1, Math.max(0, p.clone().sub(a).dot(ab) / ab.lengthSq()));
        return a.clone().addScaledVector(ab, t).distanceTo(p);
      }));
      expect(d).toBeLessThan(1e-5);
    }
    expect(baked.length).toBeCloseTo(chords.reduce((sum, { a, b }) => sum + a.distanceTo(b), 0), 5);
  });

  it('Smoothness 1 passes through every vertex and curves between them', () => {
    const points: Vec3[] = [[0, 0, 0], [1, 1, 0], [2, 0, 0], [3, 1, 0]];
    const baked = bakePath(path(points, 1));
    const dense = walk(baked, 4000);
    for (const vertex of points) expect(Math.min(...dense.map((p) => p.distanceTo(v(vertex))))).toBeLessThan(2e-3);
    // Mid-segment the curve leaves the chord.
    const mid = new Vector3();
    samplePath(baked, 1 / 6, mid);
    expect(Math.abs(mid.y - mid.x)).toBeGreaterThan(0.01);
  });

  it('any Smoothness above 0 turns smoothly through every vertex, rounder as it grows; 0 keeps the corner', () => {
    const corner: Vec3[] = [[0, 0, 0], [2, 0, 0], [2, 0, -2], [4, 0, -2]];
    const turnAtVertex = (smoothness: number) => {
      const baked = bakePath(path(corner, smoothness));
      // The vertex (2, 0, 0) is two samples at one place: the end of segment 0 and the start of segment 1.
      const j = baked.vertexSamples[1]!;
      const incoming = v(Array.from(baked.tangents.subarray(3 * (j - 1), 3 * j)));
      const outgoing = v(Array.from(baked.tangents.subarray(3 * j, 3 * j + 3)));
      return incoming.angleTo(outgoing) * DEG;
    };
    expect(turnAtVertex(0)).toBeCloseTo(90, 3);
    for (const smoothness of [0.05, 0.35, 0.5, 1]) expect(turnAtVertex(smoothness), `Smoothness ${smoothness}`).toBeLessThan(0.5);
    // Rounder as it grows: the path's midpoint between the corner's two vertices leaves the chord further.
    const bulge = (smoothness: number) => {
      const dense = walk(bakePath(path(corner, smoothness)), 2000);
      return Math.max(...dense.filter((p) => p.x > 1.99 && p.x < 2.5 && p.z > -2).map((p) => p.x - 2));
    };
    expect(bulge(0.2)).toBeGreaterThan(0);
    expect(bulge(0.5)).toBeGreaterThan(bulge(0.2));
    expect(bulge(1)).toBeGreaterThan(bulge(0.5));
  });

  it('Smoothness 1 is the centripetal Catmull-Rom spline itself', () => {
    const points: Vec3[] = [[0, 0, 0], [1, 2, 0], [3, 2, 1], [3, 0, 4]];
    const spline = new CatmullRomCurve3(points.map(v), false, 'centripetal');
    const dense = walk(bakePath(path(points, 1)), 600);
    for (const t of [0.1, 0.3, 0.5, 0.7, 0.9]) {
      const onSpline = spline.getPoint(t);
      expect(Math.min(...dense.map((p) => p.distanceTo(onSpline)))).toBeLessThan(0.01);
    }
  });

  it('equal progress steps cover equal distances within 1 % (arc length, seed 11)', () => {
    const random = mulberry32(11);
    // Unevenly spaced vertices heading on along +X (a reversal would be a cusp the fine walk cuts).
    let x = 0;
    const points = Array.from({ length: 12 }, (): Vec3 => [(x += uniform(random, 0.2, 2)), uniform(random, -1, 1), uniform(random, -1, 1)]);
    for (const smoothness of [0.3, 1]) {
      const baked = bakePath(path(points, smoothness));
      const steps = 200, sub = 25;
      // The distance each step covers along the curve, measured by a fine walk of its own.
      const fine = walk(baked, steps * sub);
      const step = baked.length / steps;
      for (let i = 0; i < steps; i++) {
        let covered = 0;
        for (let k = i * sub + 1; k <= (i + 1) * sub; k++) covered += fine[k]!.distanceTo(fine[k - 1]!);
        expect(Math.abs(covered - step) / step).toBeLessThan(0.01);
      }
    }
  });

  it('the distance lookup finds the sample a linear scan finds, on uneven, cornered and repeated vertices (seed 5)', () => {
    const random = mulberry32(5);
    for (let trial = 0; trial < 30; trial++) {
      // Vertex spacing from 0 (repeated vertices, zero-length segments) to far apart, some corners.
      const points = Array.from({ length: 2 + Math.floor(random() * 10) }, (): Vec3 =>
        random() < 0.15 ? [0, 0, 0] : [uniform(random, -3, 3), uniform(random, -3, 3), uniform(random, -3, 3)],
      );
      const baked = bakePath(path(points, [0, 0.5, 1][trial % 3]!));
      if (baked.count < 2) continue;
      const position = new Vector3();
      for (let k = 0; k <= 400; k++) {
        // Every 20th progress lands exactly on a sample's distance.
        const u = k % 20 === 0 ? baked.distances[Math.floor(random() * baked.count)]! / (baked.length || 1) : random();
        const d = Math.min(1, Math.max(0, u)) * baked.length;
        let j = 0;
        while (j < baked.count - 1 && baked.distances[j + 1]! <= d) j++;
        j = Math.min(j, baked.count - 2);
        const span = baked.distances[j + 1]! - baked.distances[j]!;
        const f = span > 0 ? Math.min(1, Math.max(0, (d - baked.distances[j]!) / span)) : 1;
        const expected = new Vector3().fromArray(baked.points, 3 * j).lerp(new Vector3().fromArray(baked.points, 3 * j + 3), f);
        samplePath(baked, u, position);
        expect(position.distanceTo(expected)).toBeLessThan(1e-6);
      }
    }
  });

  it('points at distances from a place are the samples there: round a closed path, along the end tangent past an open one (seed 8)', () => {
    const random = mulberry32(8);
    for (let trial = 0; trial < 20; trial++) {
      const closed = trial % 2 === 1;
      const points = Array.from({ length: 3 + Math.floor(random() * 6) }, (): Vec3 => [uniform(random, -3, 3), uniform(random, -3, 3), uniform(random, -3, 3)]);
      const baked = bakePath(path(points, [0, 0.5, 1][trial % 3]!, closed));
      const at = { progress: random() };
      // Up to a fifth of the path's length either way, so some reach past an open path's ends.
      const offsets = Float64Array.from({ length: 9 }, () => uniform(random, -0.2, 0.2) * baked.length);
      const out = new Float64Array(27);
      samplePathOffsets(baked, at, offsets, out);
      offsets.forEach((offset, i) => {
        let u = at.progress + offset / baked.length;
        if (closed) u -= Math.floor(u);
        const on = Math.min(1, Math.max(0, u));
        const expected = new Vector3(), tangent = new Vector3();
        samplePath(baked, on, expected, tangent);
        expected.addScaledVector(tangent, (u - on) * baked.length);
        expect(new Vector3().fromArray(out, 3 * i).distanceTo(expected), `trial ${trial}, offset ${i}`).toBeLessThan(1e-9);
      });
    }
  });

  it('reproduction: every corner of a 400-vertex zigzag at Smoothness 0 is reached within 2 cm', () => {
    const points = Array.from({ length: 400 }, (_, i): Vec3 => [i * 0.05, i % 2 ? 0.3 : 0, 0]);
    const baked = bakePath(path(points, 0));
    const dense = walk(baked, 40_000);
    let reached = 0;
    for (const vertex of points) {
      const corner = v(vertex);
      if (dense.some((p) => p.distanceTo(corner) < 0.02)) reached++;
    }
    expect(reached).toBe(400);
  });

  it('a 2,000-vertex smooth path stays within its memory bound', () => {
    const points = Array.from({ length: 2000 }, (_, i): Vec3 => [i, Math.sin(i), 0]);
    const baked = bakePath(path(points, 1));
    expect(baked.count).toBeLessThanOrEqual(32_768);
    const dense = walk(baked, 20_000);
    expect(dense[dense.length - 1]!.toArray()).toEqual([1999, expect.closeTo(Math.sin(1999), 5), 0]);
  });

  it('the centripetal spline does not overshoot unevenly spaced vertices on a line', () => {
    const baked = bakePath(path([[0, 0, 0], [0.2, 0, 0], [5, 0, 0], [5.3, 0, 0], [9, 0, 0]], 1));
    const xs = walk(baked, 2000).map((p) => p.x);
    for (let i = 1; i < xs.length; i++) expect(xs[i]!).toBeGreaterThanOrEqual(xs[i - 1]! - 1e-6);
  });
});

/** The largest roll between consecutive frames: the normal's turn beyond the tangent's minimal rotation. */
function maxRollStep(baked: BakedPath, steps: number): number {
  const q = new Quaternion(), previous = new Quaternion(), minimal = new Quaternion();
  const t0 = new Vector3(), t1 = new Vector3(), n0 = new Vector3(), n1 = new Vector3();
  let worst = 0;
  pathFrame(baked, 0, previous);
  for (let i = 1; i <= steps; i++) {
    pathFrame(baked, i / steps, q);
    t0.set(1, 0, 0).applyQuaternion(previous);
    t1.set(1, 0, 0).applyQuaternion(q);
    n0.set(0, 1, 0).applyQuaternion(previous).applyQuaternion(minimal.setFromUnitVectors(t0, t1));
    n1.set(0, 1, 0).applyQuaternion(q);
    worst = Math.max(worst, n0.angleTo(n1) * DEG);
    previous.copy(q);
  }
  return worst;
}

describe('rotation-minimising frames', () => {
  it('reproduction: on a path heading −X with small wiggles, no roll step passes 2°', () => {
    const random = mulberry32(5);
    const points = Array.from({ length: 40 }, (_, i): Vec3 => [-i * 0.25, uniform(random, -0.01, 0.01), uniform(random, -0.01, 0.01)]);
    const baked = bakePath(path(points, 1));
    expect(maxRollStep(baked, 2000)).toBeLessThan(2);
    // The frame's normal stays near up: nothing flipped.
    const q = new Quaternion();
    for (let i = 0; i <= 100; i++) expect(new Vector3(0, 1, 0).applyQuaternion(pathFrame(baked, i / 100, q)).y).toBeGreaterThan(0.95);
  });

  it('along a helix no roll step passes 2°, and the tangent is the frame’s +X', () => {
    const baked = bakePath(path(shapePoints(shape({ kind: 'helix', radius: 1, height: 3, turns: 4 })), 1));
    expect(maxRollStep(baked, 4000)).toBeLessThan(2);
    const q = new Quaternion(), p = new Vector3(), t = new Vector3();
    for (let i = 0; i <= 50; i++) {
      samplePath(baked, i / 50, p, t);
      expect(new Vector3(1, 0, 0).applyQuaternion(pathFrame(baked, i / 50, q)).angleTo(t)).toBeLessThan(1e-3);
    }
  });

  it('a closed path’s frame meets itself after a round', () => {
    const baked = bakePath(path(shapePoints(shape({ kind: 'circle', radius: 2, rotation: [30, 0, 20] })), 1, true));
    const a = new Vector3(0, 1, 0).applyQuaternion(pathFrame(baked, 0, new Quaternion()));
    const b = new Vector3(0, 1, 0).applyQuaternion(pathFrame(baked, 1, new Quaternion()));
    expect(a.angleTo(b) * DEG).toBeLessThan(1);
    expect(maxRollStep(baked, 2000)).toBeLessThan(2);
  });
});

describe('Is Rotate To Path (paper §4.2.2)', () => {
  const scene = (rotation: Vec3, alignAxis: string, points: Vec3[]) =>
    restore(rawScene({
      objects: [object('fish', 'fish', { rotation })],
      paths: [{ id: 'p', name: 'p', points, smoothness: 0 }],
      tracks: [track('t', 'motionPath', 'fish', [linearClip('c', 0, 1, { pathId: 'p', rotateToPath: true, alignAxis })])],
    }));
  const axisAt = (doc: ReturnType<typeof scene>, t: number, axis: Vec3) => v(axis).applyQuaternion(evaluate(doc, t)[0]!.quaternion);

  it('reproduction: an object with a base rotation of Y 90° on a path heading +X points its own +X along the tangent', () => {
    const doc = scene([0, 90, 0], '+X', [[0, 0, 0], [4, 0, 0]]);
    expect(axisAt(doc, 0.5, [1, 0, 0]).distanceTo(new Vector3(1, 0, 0))).toBeLessThan(1e-6);
    // Its roll is kept: its up stays up.
    expect(axisAt(doc, 0.5, [0, 1, 0]).y).toBeCloseTo(1, 6);
  });

  it('turns every Align Axis onto the tangent, whatever the base rotation (seed 3)', () => {
    const random = mulberry32(3);
    for (const alignAxis of ['+X', '-X', '+Y', '-Y', '+Z', '-Z']) {
      const rotation: Vec3 = [uniform(random, -180, 180), uniform(random, -180, 180), uniform(random, -180, 180)];
      const doc = scene(rotation, alignAxis, [[0, 0, 0], [1, 1, 0], [2, 0, 2]]);
      const sign = alignAxis[0] === '-' ? -1 : 1;
      const own: Vec3 = [alignAxis[1] === 'X' ? sign : 0, alignAxis[1] === 'Y' ? sign : 0, alignAxis[1] === 'Z' ? sign : 0];
      expect(axisAt(doc, 0.25, own).distanceTo(new Vector3(1, 1, 0).normalize())).toBeLessThan(1e-5);
      expect(axisAt(doc, 0.75, own).distanceTo(new Vector3(1, -1, 2).normalize())).toBeLessThan(1e-5);
    }
  });

  it('works on every parametric shape', () => {
    for (const kind of ['star', 'circle', 'polygon', 'arc', 'ellipse', 'rectangle', 'helix', 'line'] as const) {
      const doc = restore(rawScene({
        objects: [object('fish', 'fish')],
        paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0]], shape: { kind } }],
        tracks: [track('t', 'motionPath', 'fish', [linearClip('c', 0, 1, { pathId: 'p', rotateToPath: true, pathOffset: [0, 1, 0] })])],
      }));
      const baked = bakePath(doc.paths[0]!);
      const p = new Vector3(), t = new Vector3();
      samplePath(baked, 0.4, p, t);
      const pose = evaluate(doc, 0.4)[0]!;
      expect(pose.position.distanceTo(p.add(new Vector3(0, 1, 0)))).toBeLessThan(1e-5);
      expect(new Vector3(1, 0, 0).applyQuaternion(pose.quaternion).angleTo(t)).toBeLessThan(1e-3);
    }
  });
});

describe('shapes in documents', () => {
  it('restore regenerates a shape’s vertices from its parameters, whatever the file says', () => {
    const result = parseScene(rawScene({ paths: [{ id: 'p', name: 'p', points: [[9, 9, 9], [8, 8, 8]], shape: { kind: 'polygon', sides: 5, radius: 1 } }] }));
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.doc.paths[0]!.points).toEqual(shapePoints(shape({ kind: 'polygon', sides: 5, radius: 1 })));
  });

  it('drops a path whose shape cannot be repaired, with a warning, and keeps the rest', () => {
    const result = parseScene(rawScene({
      paths: [
        { id: 'bad', name: 'bad', points: [[0, 0, 0], [1, 0, 0]], shape: { kind: 'star', points: 2 } },
        { id: 'odd', name: 'odd', points: [[0, 0, 0], [1, 0, 0]], shape: { kind: 'spiral' } },
        { id: 'good', name: 'good', points: [[0, 0, 0], [1, 0, 0]] },
      ],
    }));
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.doc.paths.map((p) => p.id)).toEqual(['good']);
    expect(result.warnings.join('\n')).toMatch(/paths\[0\]\.shape\.points.*dropped path "bad"/);
    expect(result.warnings.join('\n')).toMatch(/paths\[1\]\.shape\.kind.*dropped path "odd"/);
  });

  it('a version-1 path without a shape reads as freeform, its vertices as written', () => {
    const doc = restore(rawScene({ paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 2, 3]] }] }));
    expect(doc.paths[0]!.shape).toBeUndefined();
    expect(doc.paths[0]!.points).toEqual([[0, 0, 0], [1, 2, 3]]);
  });

  it('a shape survives a share link’s compaction: parseScene(compactScene(doc)) gives it back', () => {
    const doc = createPathForClip(loadDemoScene(), 'ball-path-1', 'star');
    const back = parseScene(JSON.parse(JSON.stringify(compactScene(doc))));
    expect(back.ok && back.doc).toEqual(doc);
  });
});
