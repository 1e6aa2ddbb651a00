// Follow through and anticipation (paper §4.2.3, §5.2, Figures 3b, 3e, 8d).
import { describe, expect, it } from 'vitest';
import { clipCurve, evaluate } from '../../src/engine/evaluate';
import { deformVertex, type LatticeBox } from '../../src/engine/ffd';
import { speedAmount } from '../../src/engine/registry/actions/bend';
import { trackCluster } from '../../src/engine/cluster';
import { defaultClipParams } from '../../src/engine/registry';
import { setTrackAction } from '../../src/store/action-edits';
import { addClip } from '../../src/store/edits';
import type { SceneDoc } from '../../src/engine/schema';
import catalog from '../../src/engine/model-catalog.json';
import { linearClip, object, rawScene, restore, track, type Raw } from './helpers/scene';

type V3 = [number, number, number];
const duck = catalog.duck as unknown as LatticeBox;
const top: V3 = [0, duck.max[1], 0];

/** Where the duck's top centre is drawn, relative to where it rests, in model space. */
function topShift(doc: SceneDoc, t: number, id = 'duck'): V3 {
  const out: V3 = [0, 0, 0];
  deformVertex(duck, evaluate(doc, t).find((p) => p.objectId === id)!.lattice, ...top, out, 0);
  return [out[0] - top[0], out[1] - top[1], out[2] - top[2]];
}

/** A duck moving along +X over `length` units in 2 s (Easing None), with a follow through clip over it. */
function following(length: number, follow: Raw = {}, duckExtra: Raw = {}): SceneDoc {
  return restore(rawScene({
    objects: [object('duck', 'duck', duckExtra)],
    paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [length, 0, 0]], smoothness: 0 }],
    tracks: [
      track('m', 'motionPath', 'duck', [linearClip('m1', 0, 2, { pathId: 'p' })]),
      track('f', 'followThrough', 'duck', [linearClip('f1', 0, 2, follow)]),
    ],
  }));
}

describe('follow through (paper §5.2: Bend Deformation scaled by the object’s speed)', () => {
  it('is zero when the object is stationary', () => {
    const still = restore(rawScene({ objects: [object('duck')], tracks: [track('f', 'followThrough', 'duck', [linearClip('f1', 0, 2, {})])] }));
    expect(evaluate(still, 1)[0]!.lattice.every((x) => x === 0)).toBe(true);
  });

  it('bends the top against the motion, and more the faster it goes', () => {
    const slow = topShift(following(1), 1), fast = topShift(following(6), 1);
    expect(slow[0]).toBeLessThan(0); // moving +X, the top trails towards −X
    expect(fast[0]).toBeLessThan(slow[0]);
    expect(Math.abs(fast[2])).toBeLessThan(1e-6);
  });

  it('follows the velocity’s direction: moving along −Z, the top trails towards +Z', () => {
    const doc = restore(rawScene({
      objects: [object('duck')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [0, 0, -3]], smoothness: 0 }],
      tracks: [track('m', 'motionPath', 'duck', [linearClip('m1', 0, 2, { pathId: 'p' })]), track('f', 'followThrough', 'duck', [linearClip('f1', 0, 2, {})])],
    }));
    const shift = topShift(doc, 1);
    expect(shift[2]).toBeGreaterThan(0.01);
    expect(Math.abs(shift[0])).toBeLessThan(1e-6);
  });

  it('normalises speed by the object’s size: a duck twice as large, twice as fast, bends by the same angle', () => {
    const small = topShift(following(2), 1);
    const large = topShift(following(4, {}, { scale: [2, 2, 2] }), 1);
    // Model-space shifts: the same shape.
    expect(large[0]).toBeCloseTo(small[0], 6);
    expect(speedAmount(2, 1)).toBeCloseTo(speedAmount(4, 2), 12);
  });

  it('stays bounded however fast the object goes (never more than the full Bend Factor)', () => {
    expect(speedAmount(0, 1)).toBe(0);
    expect(speedAmount(1, 1)).toBeCloseTo(0.5, 12);
    expect(speedAmount(1e6, 1)).toBeLessThan(1);
    const shift = topShift(following(1e4, { bendFactor: 1 }), 1);
    expect(shift.every(Number.isFinite)).toBe(true);
    expect(Math.hypot(...shift)).toBeLessThan(duck.max[1] - duck.min[1]);
  });

  it('bends continuously with the velocity: straight along its length nothing, a near-zero drift nearly nothing, either way', () => {
    const rising = (drift: number) =>
      restore(rawScene({
        objects: [object('duck')],
        paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [drift, 3, 0]], smoothness: 0 }],
        tracks: [track('m', 'motionPath', 'duck', [linearClip('m1', 0, 2, { pathId: 'p' })]), track('f', 'followThrough', 'duck', [linearClip('f1', 0, 2, {})])],
      }));
    const size = duck.max[1] - duck.min[1];
    expect(Math.hypot(...topShift(rising(0), 1))).toBeLessThan(1e-9);
    // 0.1 mm of sideways drift over 3 m of rise: a bend of that order, not a full one, and the
    // opposite drift is as small (no flip from one side to the other).
    const right = topShift(rising(1e-4), 1), left = topShift(rising(-1e-4), 1);
    expect(Math.hypot(...right)).toBeLessThan(1e-3 * size);
    expect(Math.hypot(right[0] - left[0], right[1] - left[1], right[2] - left[2])).toBeLessThan(2e-3 * size);
    // A real sideways motion still bends it against the drift.
    expect(topShift(rising(3), 1)[0]).toBeLessThan(-0.01 * size);
  });

  it('fades in and out with its clip, so the object rests after it', () => {
    const doc = following(3);
    expect(topShift(doc, 1)[0]).toBeLessThan(-0.01);
    expect(topShift(doc, 2)).toEqual([0, 0, 0].map(() => expect.closeTo(0, 9)));
  });
});

describe('anticipation (paper §4.2.3, Figure 3e: pull back, hold, release)', () => {
  const doc = restore(rawScene({ objects: [object('duck')], tracks: [track('a', 'anticipation', 'duck', [linearClip('a1', 1, 1, defaultClipParams('anticipation'))])] }));

  it('bends backwards by default, holds, and releases at the end of the clip', () => {
    expect(topShift(doc, 0.99)).toEqual([0, 0, 0]);
    expect(topShift(doc, 1.4)[0]).toBeLessThan(0);
    const held = topShift(doc, 1.75)[0];
    expect(held).toBeLessThan(topShift(doc, 1.4)[0]);
    expect(topShift(doc, 1.85)[0]).toBeCloseTo(held, 9);
    expect(topShift(doc, 2)[0]).toBeCloseTo(0, 9);
    expect(topShift(doc, 3)[0]).toBeCloseTo(0, 9);
  });

  it('switching its Action to Scale or Rotate keeps the clips and their timing (Figure 8d)', () => {
    const scaled = setTrackAction(doc, 'a', 'scale');
    const t = scaled.tracks[0]!;
    expect(trackCluster(scaled, t).action).toBe('scale');
    expect([t.clips[0]!.start, t.clips[0]!.duration, t.clips[0]!.id]).toEqual([1, 1, 'a1']);
    // A crouch: squashed down about its bottom (which stays on the floor), wider, its volume kept.
    expect(t.clips[0]!.params).toMatchObject({ endScale: [1.15, 0.75, 1.15], scaleCenter: 'bottomCenter' });
    const [sx, sy, sz] = t.clips[0]!.params.endScale as number[];
    expect(sx! * sy! * sz!).toBeCloseTo(1, 1);
    expect(topShift(scaled, 1.8)[1]).toBeLessThan(-0.05); // crouches
    expect(topShift(scaled, 2)[1]).toBeCloseTo(0, 9); // and lets go

    const turned = setTrackAction(scaled, 'a', 'rotate');
    expect(trackCluster(turned, turned.tracks[0]!).action).toBe('rotate');
    expect(turned.graphs).toHaveLength(1); // the track's own graph, its Action node changed
    const q = evaluate(turned, 1.8)[0]!.quaternion;
    expect((2 * Math.atan2(q.y, q.w) * 180) / Math.PI).toBeCloseTo(-30, 4);

    const back = setTrackAction(turned, 'a', 'bend');
    expect(back.tracks[0]!.graphId).toBeNull();
    expect(back.graphs).toHaveLength(0);
    expect(back.tracks[0]!.clips[0]!.params).toEqual(defaultClipParams('anticipation'));
  });

  it('a switched track survives saving and opening again', () => {
    const scaled = setTrackAction(doc, 'a', 'scale');
    const reopened = restore(JSON.parse(JSON.stringify(scaled)));
    expect(reopened).toEqual(scaled);
  });

  it('a new anticipation clip from the library bends backwards', () => {
    const { doc: added, clipId } = addClip(restore(rawScene({ objects: [object('duck')] })), { target: { kind: 'object', id: 'duck' }, stylization: 'anticipation', start: 0 });
    const clip = added.tracks[0]!.clips.find((c) => c.id === clipId)!;
    expect(clip.params).toMatchObject({ bendDirection: '-X', bendCenter: 'bottomCenter' });
    const curve = clipCurve(added, added.tracks[0]!, clip);
    expect(curve.at(-1)!.value).toBe(0);
  });
});

describe('arc (paper §5.1.3 Arc Deformation, Figure 4b: anchors along the Align Axis onto the path)', () => {
  const fish = catalog.fish as unknown as LatticeBox;
  const radius = 2;
  const circle = { id: 'c', name: 'c', points: Array.from({ length: 24 }, (_, i) => [radius * Math.cos((i / 24) * 2 * Math.PI), 0, radius * Math.sin((i / 24) * 2 * Math.PI)]), smoothness: 1, closed: true };
  const make = (withArc: boolean) => restore(rawScene({
    objects: [object('fish', 'fish', { scale: [2, 2, 2] })],
    paths: [circle],
    tracks: [
      track('m', 'motionPath', 'fish', [linearClip('m1', 0, 4, { pathId: 'c', rotateToPath: true, alignAxis: '+X' })]),
      ...(withArc ? [track('a', 'arc', 'fish', [linearClip('a1', 0, 4, {})])] : []),
    ],
  }));

  /** How far the fish's centre line (head to tail) sits from the circle, in world units. */
  function offPath(doc: SceneDoc, t: number): number {
    const pose = evaluate(doc, t)[0]!;
    const cy = (fish.min[1] + fish.max[1]) / 2, cz = (fish.min[2] + fish.max[2]) / 2;
    let worst = 0;
    for (const f of [0, 0.25, 0.5, 0.75, 1]) {
      const x = fish.min[0] + f * (fish.max[0] - fish.min[0]);
      const out: V3 = [0, 0, 0];
      deformVertex(fish, pose.lattice, x, cy, cz, out, 0);
      const w = new (pose.position.constructor as new (x: number, y: number, z: number) => typeof pose.position)(...out).multiply(pose.scale).applyQuaternion(pose.quaternion).add(pose.position);
      worst = Math.max(worst, Math.abs(Math.hypot(w.x, w.z) - radius));
    }
    return worst;
  }

  it('puts the anchors (the centres of the lattice slices across the Align Axis) on the path', () => {
    const doc = make(true);
    for (const t of [1, 1.7, 2.5]) {
      const pose = evaluate(doc, t)[0]!;
      for (let slice = 0; slice < 4; slice++) {
        const centre = [0, 0, 0];
        for (let p = slice; p < 64; p += 4) {
          for (let a = 0; a < 3; a++) {
            const rest = fish.min[a]! + ((a === 0 ? p % 4 : a === 1 ? Math.floor(p / 4) % 4 : Math.floor(p / 16)) / 3) * (fish.max[a]! - fish.min[a]!);
            centre[a]! += (rest + pose.lattice[3 * p + a]!) / 16;
          }
        }
        const w = pose.position.clone().set(centre[0]!, centre[1]!, centre[2]!).multiply(pose.scale).applyQuaternion(pose.quaternion).add(pose.position);
        expect(Math.abs(Math.hypot(w.x, w.z) - radius), `slice ${slice} at ${t}`).toBeLessThan(0.01);
      }
    }
  });

  it('lays the fish along the circle: its centre line keeps far closer to the path than a rigid fish', () => {
    for (const t of [1, 1.7, 2.5]) {
      const rigid = offPath(make(false), t);
      expect(rigid).toBeGreaterThan(0.05);
      expect(offPath(make(true), t)).toBeLessThan(rigid / 2);
    }
  });

  it('does nothing without a motion path over it, and the object keeps its shape after the clip', () => {
    const alone = restore(rawScene({ objects: [object('fish', 'fish')], tracks: [track('a', 'arc', 'fish', [linearClip('a1', 0, 1, {})])] }));
    expect(evaluate(alone, 0.5)[0]!.lattice.every((x) => x === 0)).toBe(true);
    const doc = make(true);
    expect(evaluate(doc, 4)[0]!.lattice.every((x) => Math.abs(x) < 1e-9)).toBe(true);
  });
});
