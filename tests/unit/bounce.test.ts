// Issue 21: the Bounce path shape, corner vertices, and a motion path clip's physical timing
// (Easing "Physical"), against the formulas of a thrown ball: a hop of height h lasts 2√(2h/g),
// and the ball is at 4h·s(1 − s) a share s of the way through it.
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { evaluate } from '../../src/engine/evaluate';
import { bakePath } from '../../src/engine/path';
import { hopHeights, shapeCorners, shapePoints, shapeSchema, type BounceShape } from '../../src/engine/path-shapes';
import { physicalCurve } from '../../src/engine/physical-timing';
import type { MotionPath, SceneDoc, Vec3 } from '../../src/engine/schema';
import { insertVertex, deleteVertex, makePath, setVertexCorner } from '../../src/store/path-edits';
import { parseScene } from '../../src/io/restore';
import { object, rawScene, restore, track } from './helpers/scene';

const DEG = 180 / Math.PI;
const bounce = (extra: Record<string, unknown> = {}) => shapeSchema.parse({ kind: 'bounce', ...extra }) as BounceShape;

/** The turn of the path's direction at vertex `i`, in degrees (its two samples' tangents). */
function turnAt(path: MotionPath, i: number): number {
  const baked = bakePath(path);
  const j = baked.vertexSamples[i]!;
  const incoming = new Vector3().fromArray(baked.tangents, 3 * (j - 1));
  const outgoing = new Vector3().fromArray(baked.tangents, 3 * j);
  return incoming.angleTo(outgoing) * DEG;
}

describe('the Bounce shape', () => {
  it('starts where it stands, and each hop keeps its share of the one before, as wide as √h', () => {
    const shape = bounce({ bounces: 4, height: 2, keep: 0.6, length: 6, position: [1, 0.5, -2] });
    const points = shapePoints(shape);
    expect(points).toHaveLength(9);
    expect(points[0]).toEqual([1, 0.5, -2]);
    const heights = hopHeights(shape);
    expect(heights.map((h) => +h.toFixed(9))).toEqual([2, 1.2, 0.72, 0.432]);
    const roots = heights.map(Math.sqrt), sum = roots.reduce((a, b) => a + b);
    for (let hop = 0; hop < 4; hop++) {
      const [a, top, b] = [points[2 * hop]!, points[2 * hop + 1]!, points[2 * hop + 2]!];
      expect(a[1]).toBeCloseTo(0.5, 12);
      expect(b[1]).toBeCloseTo(0.5, 12);
      expect(top[1] - 0.5).toBeCloseTo(heights[hop]!, 12);
      expect(b[0] - a[0]).toBeCloseTo((6 * roots[hop]!) / sum, 12);
      expect(top[0]).toBeCloseTo((a[0] + b[0]) / 2, 12);
    }
    expect(points[8]![0] - 1).toBeCloseTo(6, 12);
    expect(shapeCorners(shape)).toEqual([0, 2, 4, 6, 8]);
  });

  it('heads where its rotation turns it (a direction in the ground plane)', () => {
    const points = shapePoints(bounce({ length: 4, rotation: [0, 90, 0] }));
    const last = points[points.length - 1]!;
    expect(last[0]).toBeCloseTo(0, 9);
    expect(last[2]).toBeCloseTo(-4, 9);
  });

  it('a new bounce path for an object starts at the object, with its contacts as corners', () => {
    const made = makePath('p', 'Ball bounce', 'bounce', [2, 0.5, 1]);
    expect(made.points[0]).toEqual([2, 0.5, 1]);
    expect(made.corners).toEqual([0, 2, 4, 6]);
    expect(made.smoothness).toBe(1);
  });
});

describe('corner vertices', () => {
  const hop: Vec3[] = [[0, 0, 0], [1, 1, 0], [2, 0, 0], [3, 0.6, 0], [4, 0, 0]];
  const withCorners = (smoothness: number, corners?: number[]): MotionPath => ({ id: 'p', name: 'p', points: hop, smoothness, closed: false, ...(corners ? { corners } : {}) });

  it('a corner stays sharp at any Smoothness above 0 while the tops stay round', () => {
    for (const smoothness of [0.2, 0.5, 1]) {
      expect(turnAt(withCorners(smoothness, [0, 2, 4]), 2), `contact at Smoothness ${smoothness}`).toBeGreaterThan(45);
      expect(turnAt(withCorners(smoothness, [0, 2, 4]), 1), `top at Smoothness ${smoothness}`).toBeLessThan(0.5);
      // Without the corner, the same vertex is smooth.
      expect(turnAt(withCorners(smoothness), 2)).toBeLessThan(0.5);
    }
  });

  it('a hop between two corners is the parabola through its contacts and top (within 3 % of its height)', () => {
    const baked = bakePath(withCorners(1, [0, 2, 4]));
    for (let j = 0; j < baked.count; j++) {
      const x = baked.points[3 * j]!, y = baked.points[3 * j + 1]!;
      if (x > 2) continue;
      expect(Math.abs(y - x * (2 - x))).toBeLessThan(0.03);
    }
  });

  it('inserting and deleting vertices keeps the corners on their vertices; a shape made freeform keeps its corners', () => {
    const made = makePath('p', 'p', 'bounce', [0, 0, 0]);
    const doc = { paths: [made] } as unknown as SceneDoc;
    const inserted = insertVertex(doc, 'p', 1, [0.3, 0.4, 0]).paths[0]!;
    expect(inserted.shape).toBeUndefined();
    expect(inserted.corners).toEqual([0, 3, 5, 7]);
    const deleted = deleteVertex({ paths: [inserted] } as unknown as SceneDoc, 'p', 3).paths[0]!;
    expect(deleted.corners).toEqual([0, 4, 6]);
    const smoothed = setVertexCorner({ paths: [deleted] } as unknown as SceneDoc, 'p', 0, false).paths[0]!;
    expect(smoothed.corners).toEqual([4, 6]);
    const sharpened = setVertexCorner({ paths: [smoothed] } as unknown as SceneDoc, 'p', 1, true).paths[0]!;
    expect(sharpened.corners).toEqual([1, 4, 6]);
  });

  it('a file whose corners name vertices the path does not have keeps the path, without them, and says so', () => {
    const result = parseScene(rawScene({ paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], corners: [1, 7, -2] }] }));
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.doc.paths[0]!.corners).toEqual([1]);
    expect(result.warnings.join('\n')).toMatch(/paths\[0\]\.corners: 2 entries are not vertices/);
  });
});

describe('physical timing', () => {
  const DURATION = 3;
  function ballScene(shape: Record<string, unknown>, easing = 'physical'): SceneDoc {
    return restore(
      rawScene({
        objects: [object('ball', 'ball')],
        paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0]], smoothness: 1, shape: { kind: 'bounce', ...shape } }],
        tracks: [track('t', 'motionPath', 'ball', [{ id: 'c', start: 0, duration: DURATION, easing: { mode: easing, startSpeed: 1, endSpeed: 1 }, params: { pathId: 'p' } }])],
      }),
    );
  }
  const heightAt = (doc: SceneDoc, t: number) => evaluate(doc, t)[0]!.position.y;

  it('contacts land where gravity puts them: hop k starts after the first k hops’ 2√h', () => {
    const shape = { bounces: 4, height: 2, keep: 0.45, length: 5 };
    const doc = ballScene(shape);
    const heights = hopHeights(bounce(shape));
    const total = heights.reduce((sum, h) => sum + 2 * Math.sqrt(h), 0);
    let elapsed = 0;
    for (const h of heights) {
      const start = (elapsed / total) * DURATION, length = ((2 * Math.sqrt(h)) / total) * DURATION;
      expect(heightAt(doc, start), `contact at ${start.toFixed(3)} s`).toBeCloseTo(0, 6);
      // The ballistic oracle through the hop: 4h·s(1 − s).
      for (const s of [0.1, 0.25, 0.5, 0.75, 0.9]) {
        expect(Math.abs(heightAt(doc, start + s * length) - 4 * h * s * (1 - s)), `hop of ${h.toFixed(2)} at s ${s}`).toBeLessThan(0.03 * heights[0]!);
      }
      elapsed += 2 * Math.sqrt(h);
    }
    expect(heightAt(doc, DURATION)).toBeCloseTo(0, 6);
  });

  it('is slow at the top and fast at the floor, where the speed changes at once', () => {
    const doc = ballScene({ bounces: 2, height: 1.5, keep: 0.5, length: 4 });
    const speed = (t: number) => {
      const a = evaluate(doc, t - 1e-4)[0]!.position.clone(), b = evaluate(doc, t + 1e-4)[0]!.position.clone();
      return b.distanceTo(a) / 2e-4;
    };
    const roots = [Math.sqrt(1.5), Math.sqrt(0.75)];
    const firstHop = (2 * roots[0]! * DURATION) / (2 * roots[0]! + 2 * roots[1]!);
    expect(speed(firstHop / 2)).toBeLessThan(0.5 * speed(firstHop * 0.97));
    // evaluate reuses its poses: each position is copied before the next call.
    const at = (t: number) => evaluate(doc, t)[0]!.position.clone();
    const before = new Vector3().subVectors(at(firstHop), at(firstHop - 0.01));
    const after = new Vector3().subVectors(at(firstHop + 0.01), at(firstHop));
    expect(before.y).toBeLessThan(0);
    expect(after.y).toBeGreaterThan(0);
  });

  it('a path with no corners or no height has none, and the clip keeps its ordinary easing', () => {
    expect(physicalCurve(bakePath({ id: 'p', name: 'p', points: [[0, 0, 0], [1, 1, 0], [2, 0, 0]], smoothness: 1, closed: false }))).toBeNull();
    expect(physicalCurve(bakePath({ id: 'p', name: 'p', points: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], smoothness: 1, closed: false, corners: [1] }))).toBeNull();
  });
});
