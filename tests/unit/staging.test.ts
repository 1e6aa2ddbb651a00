// Staging (paper §4.2.3, §5.1.3 Motion Trail, §5.2, Figures 3d and 6): the trail's direction is
// opposite to the motion and its length is Staging Factor × the slope at t of the motion path
// curve's smoothed copy (all tangents 0), measured in object lengths.
import { describe, expect, it } from 'vitest';
import { evaluate } from '../../src/engine/evaluate';
import { boxSize, type LatticeBox } from '../../src/engine/ffd';
import { curveSlope, evaluateCurve, packCurve, sampleSmoothedCurve } from '../../src/engine/curve';
import { clipInactiveReason } from '../../src/engine/requirements';
import type { CurvePoint, SceneDoc } from '../../src/engine/schema';
import catalog from '../../src/engine/model-catalog.json';
import { linearClip, object, rawScene, restore, track, type Raw } from './helpers/scene';
import { mulberry32, uniform } from './helpers/random';

const ball = catalog.ball as unknown as LatticeBox;
const ballLength = Math.max(boxSize(ball, 0), boxSize(ball, 1), boxSize(ball, 2));

/** A ball moving along +X over 4 units in 2 s, with a staging clip over the same 2 s. */
function staged({ motion = {}, motionExtra = {}, staging = {}, stagingClip = {}, extraTracks = [], ballExtra = {} }: { motion?: Raw; motionExtra?: Raw; staging?: Raw; stagingClip?: Raw; extraTracks?: Raw[]; ballExtra?: Raw } = {}): SceneDoc {
  return restore(rawScene({
    objects: [object('ball', 'ball', ballExtra)],
    paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [4, 0, 0]], smoothness: 0 }],
    tracks: [
      track('m', 'motionPath', 'ball', [linearClip('m1', 0, 2, { pathId: 'p', ...motion }, motionExtra)]),
      track('s', 'staging', 'ball', [linearClip('s1', 0, 2, staging, stagingClip)]),
      ...extraTracks,
    ],
  }));
}

const trailAt = (doc: SceneDoc, t: number) => evaluate(doc, t)[0]!.trail;

describe('the smoothed copy of a curve (paper Figure 6: every tangent set to 0)', () => {
  it('seed 7: its value and slope match a copy built with zero tangents, at 200 random times', () => {
    const random = mulberry32(7);
    for (let c = 0; c < 20; c++) {
      const points: CurvePoint[] = [];
      let time = 0;
      for (let k = 0; k < 2 + (c % 4); k++) {
        points.push({ time, value: uniform(random, -1, 2), inTangent: uniform(random, -5, 5), outTangent: uniform(random, -5, 5) });
        time += uniform(random, 0.05, 0.5);
      }
      const curve = packCurve(points);
      const copy = packCurve(points.map((p) => ({ ...p, inTangent: 0, outTangent: 0 })));
      for (let n = 0; n < 10; n++) {
        const sample = { local: uniform(random, -0.1, time), progress: 0, progressRate: 0 };
        sampleSmoothedCurve(curve, sample);
        expect(sample.progress).toBeCloseTo(evaluateCurve(copy, sample.local), 12);
        expect(sample.progressRate).toBeCloseTo(curveSlope(copy, sample.local), 10);
      }
    }
  });
});

describe('the trail length (paper §5.2: Staging Factor × slope of the smoothed curve at t)', () => {
  it('is 0.8 × 1.125 ball lengths at a quarter of a linear motion, 0.8 × 1.5 at its middle', () => {
    // The linear motion (0,0)→(1,1) smoothed is 3u² − 2u³, slope 6u(1 − u): 1.125 at u = ¼, 1.5 at ½.
    const doc = staged({ staging: { stagingFactor: 0.8 } });
    expect(trailAt(doc, 0.5).length).toBeCloseTo(0.8 * 1.125 * ballLength, 9);
    expect(trailAt(doc, 1).length).toBeCloseTo(0.8 * 1.5 * ballLength, 9);
    expect(trailAt(staged({ staging: { stagingFactor: 1.6 } }), 1).length).toBeCloseTo(1.6 * 1.5 * ballLength, 9);
  });

  it('does not jump when the motion starts fast: a Slow-out path with Start Speed 3 starts its trail at 0', () => {
    const doc = staged({ motionExtra: { easing: { mode: 'slowOut', startSpeed: 3, endSpeed: 0 } }, stagingClip: { easing: { mode: 'none', startSpeed: 10, endSpeed: 10 } } });
    // The curve (0,0; out 3) → (1,1): the object starts at 3× its average speed, but the smoothed copy's slope is 0 there.
    expect(trailAt(doc, 0.02).length).toBeLessThan(0.1 * ballLength);
    expect(trailAt(doc, 1).length).toBeCloseTo(1.5 * ballLength, 9);
  });

  it('is measured in object lengths: a ball scaled 2× leaves a trail twice as long', () => {
    expect(trailAt(staged({ ballExtra: { scale: [2, 2, 2] } }), 1).length).toBeCloseTo(2 * trailAt(staged(), 1).length, 9);
  });

  it('takes the motion path’s time, not the staging clip’s: a staging clip over the second half reads the motion at its middle', () => {
    const doc = restore(rawScene({
      objects: [object('ball', 'ball')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [4, 0, 0]], smoothness: 0 }],
      tracks: [
        track('m', 'motionPath', 'ball', [linearClip('m1', 0, 2, { pathId: 'p' })]),
        track('s', 'staging', 'ball', [linearClip('s1', 0.5, 1.5, {})]),
      ],
    }));
    expect(trailAt(doc, 1).length).toBeCloseTo(1.5 * ballLength, 9);
    expect(trailAt(doc, 1.5).length).toBeCloseTo(6 * 0.75 * 0.25 * ballLength, 9);
  });

  it('fades in and out with the staging clip’s own curve', () => {
    const doc = staged();
    expect(trailAt(doc, 0.01).length).toBeLessThan(trailAt(doc, 0.2).length);
    expect(trailAt(doc, 2.01).length).toBe(0); // after the clip: no trail (the motion is held, the trail rests)
  });

  it('honours the staging clip’s Easing: with None and a high Start Speed its trail comes in faster than with Slow-in & Slow-out', () => {
    const eased = trailAt(staged({ stagingClip: { easing: { mode: 'slowInSlowOut', startSpeed: 1, endSpeed: 1 } } }), 0.05).length;
    const sudden = trailAt(staged({ stagingClip: { easing: { mode: 'none', startSpeed: 8, endSpeed: 1 } } }), 0.05).length;
    expect(sudden).toBeGreaterThan(2 * eased);
  });

  it('stays finite at the extremes: Staging Factor 10 on a motion curve with huge tangents; none on a one-point path', () => {
    const steep = staged({ staging: { stagingFactor: 10 }, motionExtra: { easing: { mode: 'none', startSpeed: 10, endSpeed: 10 } } });
    for (const t of [0, 0.01, 0.5, 1, 1.99, 2]) {
      const trail = trailAt(steep, t);
      expect(Number.isFinite(trail.length) && trail.direction.toArray().every(Number.isFinite), `t = ${t}`).toBe(true);
      expect(trail.length).toBeLessThanOrEqual(10 * 1.5 * ballLength + 1e-9);
    }
    const still = restore(rawScene({
      objects: [object('ball', 'ball')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0]], smoothness: 0 }],
      tracks: [track('m', 'motionPath', 'ball', [linearClip('m1', 0, 2, { pathId: 'p' })]), track('s', 'staging', 'ball', [linearClip('s1', 0, 2, {})])],
    }));
    expect(trailAt(still, 1)).toMatchObject({ length: 0, appearance: null });
  });

  it('vanishes in a squash pause, where the motion stops', () => {
    const doc = staged({ extraTracks: [track('q', 'squashStretch', 'ball', [linearClip('q1', 0.9, 0.2, { squashOrStretch: 'squash' })])] });
    expect(trailAt(doc, 1).length).toBe(0);
    expect(trailAt(doc, 0.6).length).toBeGreaterThan(0.3 * ballLength);
  });
});

describe('the trail direction and look', () => {
  it('points opposite to the motion: −X moving +X, +X in a Reverse clip', () => {
    expect(trailAt(staged(), 1).direction.toArray().map((x) => x + 0)).toEqual([-1, 0, 0]);
    expect(trailAt(staged({ motionExtra: { direction: 'reverse' } }), 1).direction.toArray().map((x) => x + 0)).toEqual([1, 0, 0]);
  });

  it('carries Trail Color, 1 − Trail Transparency and Trail Texture; old clips get the defaults', () => {
    const trail = trailAt(staged({ staging: { trailColor: '#00ff88', trailTransparency: 0.25, trailTexture: 'streaks' } }), 1);
    expect(trail.appearance).toEqual({ color: '#00ff88', opacity: 0.75, texture: 'streaks' });
    expect(staged().tracks[1]!.clips[0]!.params).toEqual({ stagingFactor: 1, trailColor: '#ff6a3d', trailTransparency: 0.45, trailTexture: 'none' });
  });

  it('without a motion path clip under it draws nothing, and the clip says why', () => {
    const doc = restore(rawScene({ objects: [object('ball', 'ball')], tracks: [track('s', 'staging', 'ball', [linearClip('s1', 0, 2, {})])] }));
    expect(trailAt(doc, 1)).toMatchObject({ length: 0, appearance: null });
    expect(clipInactiveReason(doc, doc.tracks[0]!, doc.tracks[0]!.clips[0]!)).toMatch(/No motion path clip of this object/);
    const moving = staged();
    expect(clipInactiveReason(moving, moving.tracks[1]!, moving.tracks[1]!.clips[0]!)).toBeNull();
  });
});
