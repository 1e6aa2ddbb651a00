// Squash and stretch (paper §4.2.3, §5.2, Figures 2g–h, 5c): volume-preserving scaling by the
// clip's ScaleFactor curve, and the pauses squash clips put into the motion paths they overlap.
import { describe, expect, it } from 'vitest';
import { clipCurve, evaluate } from '../../src/engine/evaluate';
import { deformVertex, type LatticeBox } from '../../src/engine/ffd';
import { evaluateCurve, packCurve } from '../../src/engine/curve';
import { insertPauses } from '../../src/engine/registry/effects/squash-stretch';
import type { CurvePoint, SceneDoc } from '../../src/engine/schema';
import catalog from '../../src/engine/model-catalog.json';
import { linearClip, object, rawScene, restore, track, type Raw } from './helpers/scene';

type V3 = [number, number, number];
const ball = catalog.ball as unknown as LatticeBox;

const squash = (id: string, start: number, duration: number, params: Raw = {}, extra: Raw = {}) => linearClip(id, start, duration, { squashOrStretch: 'squash', ...params }, extra);
const stretch = (id: string, start: number, duration: number, params: Raw = {}, extra: Raw = {}) => linearClip(id, start, duration, { squashOrStretch: 'stretch', ...params }, extra);

function ballDoc(clips: Raw[], extra: Raw[] = [], paths: Raw[] = []): SceneDoc {
  return restore(rawScene({ objects: [object('ball', 'ball')], paths, tracks: [track('s', 'squashStretch', 'ball', clips), ...extra] }));
}

/** The ball's axis factors at t: how far its +X, +Y and +Z box faces sit from the Scale Center. */
function factorsAt(doc: SceneDoc, t: number, center: V3 = [0, ball.min[1], 0]): V3 {
  const lattice = evaluate(doc, t)[0]!.lattice;
  const probe = (p: V3, a: number) => {
    const out: V3 = [0, 0, 0];
    deformVertex(ball, lattice, p[0], p[1], p[2], out, 0);
    return (out[a]! - center[a]!) / (p[a]! - center[a]!);
  };
  return [probe([ball.max[0], center[1] + 0.5, 0], 0), probe([0, ball.max[1], 0], 1), probe([0, center[1] + 0.5, ball.max[2]], 2)];
}

const curveAt = (points: readonly CurvePoint[], t: number) => evaluateCurve(packCurve(points), t);

describe('volume-preserving scaling (paper §5.2: the Scale Axis by ScaleFactor, the others by 1/√ScaleFactor)', () => {
  it('keeps the product of the three axis factors at 1, on every axis, through a stretch and a squash', () => {
    for (const scaleAxis of ['X', 'Y', 'Z']) {
      const doc = ballDoc([stretch('a', 0, 1, { scaleAxis, stretchFactor: 1.8 }), squash('b', 1, 1, { scaleAxis, squashFactor: 0.4 })]);
      for (const t of [0.25, 0.5, 1, 1.25, 1.5, 1.9]) {
        const [x, y, z] = factorsAt(doc, t);
        expect(Math.abs(x * y * z - 1), `${scaleAxis} at ${t}`).toBeLessThan(1e-9);
      }
      const axis = 'XYZ'.indexOf(scaleAxis);
      expect(factorsAt(doc, 1)[axis]).toBeCloseTo(1.8, 5);
      expect(factorsAt(doc, 1.5)[axis]).toBeCloseTo(0.4, 5);
    }
  });

  it('scales from the Scale Center: Bottom Center keeps the bottom on the floor', () => {
    const doc = ballDoc([squash('a', 0, 1, { squashFactor: 0.5 })]);
    const out: V3 = [0, 0, 0];
    deformVertex(ball, evaluate(doc, 0.5)[0]!.lattice, 0, ball.min[1], 0, out, 0);
    expect(out[1]).toBeCloseTo(ball.min[1], 9);
  });

  it('holds a Squash Factor near 0 at 0.05, so the mesh never inverts', () => {
    const doc = ballDoc([squash('a', 0, 1, { squashFactor: 0.1 })]);
    const [, y] = factorsAt(doc, 0.5);
    expect(y).toBeGreaterThan(0);
    expect(y).toBeCloseTo(0.1, 5);
    expect(evaluate(ballDoc([squash('a', 0, 1, { squashFactor: 0.1 }, { easing: { mode: 'none', startSpeed: 10, endSpeed: 10 } })]), 0.2)[0]!.lattice.every(Number.isFinite)).toBe(true);
  });
});

describe('the ScaleFactor curves (paper §5.2)', () => {
  const curveOf = (doc: SceneDoc, id: string) => {
    const t = doc.tracks[0]!;
    return clipCurve(doc, t, t.clips.find((c) => c.id === id)!);
  };

  it('a stretch clip runs (0, 1) → (1, Stretch Factor)', () => {
    const doc = ballDoc([stretch('a', 0, 1, { stretchFactor: 1.6 })]);
    expect(curveAt(curveOf(doc, 'a'), 0)).toBe(1);
    expect(curveAt(curveOf(doc, 'a'), 1)).toBeCloseTo(1.6, 12);
  });

  it('a squash clip runs from the preceding stretch clip’s factor, down to Squash Factor at 0.5, to the following one’s', () => {
    // Stretch out », squash, stretch back « (the following stretch played in Reverse, Figure 2).
    const doc = ballDoc([stretch('in', 0, 1, { stretchFactor: 1.4 }), squash('hit', 1, 0.2, { squashFactor: 0.55 }), stretch('out', 1.2, 0.8, { stretchFactor: 1.2 }, { direction: 'reverse' })]);
    const curve = curveOf(doc, 'hit');
    expect([curveAt(curve, 0), curveAt(curve, 0.5), curveAt(curve, 1)]).toEqual([1.4, 0.55, 1.2].map((v) => expect.closeTo(v, 12)));
    // So nothing jumps from clip to clip.
    expect(factorsAt(doc, 0.9999)[1]).toBeCloseTo(factorsAt(doc, 1)[1], 2);
    expect(factorsAt(doc, 1.1999)[1]).toBeCloseTo(factorsAt(doc, 1.2)[1], 2);
    expect(factorsAt(doc, 2)[1]).toBeCloseTo(1, 9); // back to the initial shape
  });

  it('meets its neighbours where their curves are, in either direction: after a Stretch «, before a Stretch », and played in Reverse', () => {
    const layouts: [string, Raw[]][] = [
      ['« squash »', [stretch('in', 0, 1, { stretchFactor: 1.4 }, { direction: 'reverse' }), squash('hit', 1, 0.2, { squashFactor: 0.55 }), stretch('out', 1.2, 0.8, { stretchFactor: 1.2 })]],
      ['» squash »', [stretch('in', 0, 1, { stretchFactor: 1.4 }), squash('hit', 1, 0.2, { squashFactor: 0.55 }), stretch('out', 1.2, 0.8, { stretchFactor: 1.2 })]],
      ['» reversed squash «', [stretch('in', 0, 1, { stretchFactor: 1.4 }), squash('hit', 1, 0.2, { squashFactor: 0.55 }, { direction: 'reverse' }), stretch('out', 1.2, 0.8, { stretchFactor: 1.2 }, { direction: 'reverse' })]],
    ];
    for (const [name, clips] of layouts) {
      const doc = ballDoc(clips);
      for (const edge of [1, 1.2]) {
        expect(factorsAt(doc, edge - 1e-6)[1], `${name} at ${edge}`).toBeCloseTo(factorsAt(doc, edge + 1e-6)[1], 3);
      }
    }
  });

  it('a squash clip with no stretch beside it starts and ends at 1', () => {
    const doc = ballDoc([squash('hit', 1, 0.2, { squashFactor: 0.5 })]);
    const curve = curveOf(doc, 'hit');
    expect([curveAt(curve, 0), curveAt(curve, 0.5), curveAt(curve, 1)]).toEqual([1, 0.5, 1].map((v) => expect.closeTo(v, 12)));
  });

  it('honours Easing at its ends (Slow-in & Slow-out: flat; None with speeds: the given slopes)', () => {
    const smooth = ballDoc([{ id: 'a', start: 0, duration: 1, params: { squashOrStretch: 'stretch', stretchFactor: 2 } }]);
    expect(curveOf(smooth, 'a')[0]!.outTangent).toBe(0);
    const linear = ballDoc([stretch('a', 0, 1, { stretchFactor: 2 })]); // Easing None, speeds 1
    expect(curveAt(curveOf(linear, 'a'), 0.5)).toBeCloseTo(1.5, 9);
  });
});

describe('pauses in the motion path (paper §5.2, Figure 5c)', () => {
  const line = { id: 'p', name: 'p', points: [[0, 0, 0], [10, 0, 0]], smoothness: 0 };
  const pathTrack = (clip: Raw = linearClip('m', 0, 4, { pathId: 'p' })) => track('m', 'motionPath', 'ball', [clip]);
  const motionCurve = (doc: SceneDoc) => {
    const t = doc.tracks.find((x) => x.id === 'm')!;
    return clipCurve(doc, t, t.clips[0]!);
  };
  const x = (doc: SceneDoc, t: number) => evaluate(doc, t)[0]!.position.x;

  it('a squash clip over a motion path clip holds the object still over the overlap', () => {
    const doc = ballDoc([squash('hit', 1.8, 0.4)], [pathTrack()], [line]);
    const held = x(doc, 1.8);
    for (const t of [1.85, 2, 2.1, 2.2]) expect(x(doc, t)).toBeCloseTo(held, 9);
    // It holds where the unpaused motion would be in the middle of the pause: progress 0.5 here.
    expect(held).toBeCloseTo(5, 6);
    expect(x(doc, 1)).toBeLessThan(held);
    expect(x(doc, 3)).toBeGreaterThan(held);
    // The motion still starts at the path's start and ends at its end.
    expect(x(doc, 0)).toBeCloseTo(0, 9);
    expect(x(doc, 4)).toBeCloseTo(10, 6);
  });

  it('the pause follows the squash clip when it moves, and the inspector’s curve shows the flat segment', () => {
    const doc = ballDoc([squash('hit', 0.8, 0.4)], [pathTrack()], [line]);
    const curve = motionCurve(doc);
    expect(curve.map((p) => p.time)).toEqual([0, 0.2, 0.3, 1].map((v) => expect.closeTo(v, 12)));
    expect(curve[1]!.value).toBe(curve[2]!.value);
    expect(x(doc, 0.9)).toBeCloseTo(x(doc, 1.1), 9);
  });

  it('hop by hop: each motion path clip pauses under the squashes that overlap it, and only those', () => {
    const hops = [0, 1, 2].map((i) => linearClip(`m${i}`, i, 1, { pathId: 'p' }));
    // A squash across the first two hops' boundary, one inside the third.
    const doc = ballDoc([squash('a', 0.9, 0.2), squash('b', 2.4, 0.2)], [track('m', 'motionPath', 'ball', hops)], [line]);
    const t = doc.tracks.find((x) => x.id === 'm')!;
    const times = t.clips.map((clip) => clipCurve(doc, t, clip).map((p) => p.time));
    expect(times[0]).toEqual([0, 0.9, 1].map((v) => expect.closeTo(v, 9)));
    expect(times[1]).toEqual([0, 0.1, 1].map((v) => expect.closeTo(v, 9)));
    expect(times[2]).toEqual([0, 0.4, 0.6, 1].map((v) => expect.closeTo(v, 9)));
  });

  it('adjacent squash clips make one consecutive pause', () => {
    const doc = ballDoc([squash('a', 1.6, 0.4), squash('b', 2, 0.4)], [pathTrack()], [line]);
    const curve = motionCurve(doc);
    expect(curve.map((p) => p.time)).toEqual([0, 0.4, 0.6, 1].map((v) => expect.closeTo(v, 12)));
    expect(x(doc, 1.7)).toBeCloseTo(x(doc, 2.3), 9);
  });

  it('separate squash clips make separate pauses; a squash of another object makes none', () => {
    const doc = ballDoc([squash('a', 0.8, 0.4), squash('b', 2.8, 0.4)], [pathTrack()], [line]);
    expect(motionCurve(doc)).toHaveLength(6);
    const other = restore(rawScene({
      objects: [object('ball', 'ball'), object('duck')],
      paths: [line],
      tracks: [pathTrack(), track('s', 'squashStretch', 'duck', [squash('a', 0.8, 0.4)])],
    }));
    expect(motionCurve(other)).toHaveLength(2);
  });

  it('Bounce Off Speed sets the inTangent at the pause start and the outTangent at its end', () => {
    const points = [{ time: 0, value: 0, inTangent: 0, outTangent: 1 }, { time: 1, value: 1, inTangent: 1, outTangent: 0 }];
    const paused = insertPauses(points, [{ start: 0.4, end: 0.6, speedIn: 2, speedOut: 0.5 }]);
    expect(paused).toEqual([
      points[0],
      { time: 0.4, value: 0.5, inTangent: expect.closeTo(2 * (0.5 / 0.4), 12), outTangent: 0 },
      { time: 0.6, value: 0.5, inTangent: 0, outTangent: expect.closeTo(0.5 * (0.5 / 0.4), 12) },
      points[1],
    ]);
    // Through the engine: a faster bounce comes in steeper.
    const speedAt = (speed: number) => {
      const doc = ballDoc([squash('hit', 1.8, 0.4, { bounceOffSpeed: speed })], [pathTrack()], [line]);
      return (x(doc, 1.8) - x(doc, 1.79)) / 0.01;
    };
    expect(speedAt(3)).toBeGreaterThan(speedAt(1));
    expect(speedAt(0)).toBeLessThan(0.05);
  });

  it('a stretch clip does not pause the motion; a muted squash track neither', () => {
    expect(motionCurve(ballDoc([stretch('a', 1, 1)], [pathTrack()], [line]))).toHaveLength(2);
    const muted = restore(rawScene({
      objects: [object('ball', 'ball')],
      paths: [line],
      tracks: [pathTrack(), track('s', 'squashStretch', 'ball', [squash('a', 1, 1)], { muted: true })],
    }));
    expect(motionCurve(muted)).toHaveLength(2);
  });

  it('pauses a Reverse motion path clip at the same scene times', () => {
    const doc = ballDoc([squash('hit', 0.8, 0.4, { bounceOffSpeed: 1 })], [pathTrack(linearClip('m', 0, 4, { pathId: 'p' }, { direction: 'reverse' }))], [line]);
    expect(x(doc, 0.9)).toBeCloseTo(x(doc, 1.1), 9);
    expect(x(doc, 0)).toBeCloseTo(10, 6);
  });
});
