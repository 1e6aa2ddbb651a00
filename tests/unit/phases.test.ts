// Phased evaluation and the motion context (engine/evaluate.ts, registry/types.ts): transforms run
// first and record each object's position and velocity; hold policies decide what a track gives
// outside its clips; several motion paths on one object hand over by start time.
import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { compiledSceneOf, evaluate } from '../../src/engine/evaluate';
import type { SceneDoc } from '../../src/engine/schema';
import { linearClip, object, rawScene, restore, track, type Raw } from './helpers/scene';
import { mulberry32, uniform } from './helpers/random';
import { principlesStressInput, stressSceneInput } from '../fixtures/stress-scene';

const positionAt = (doc: SceneDoc, t: number, id = 'duck') => evaluate(doc, t).find((p) => p.objectId === id)!.position.clone();

function motionAt(doc: SceneDoc, t: number, o = 0) {
  evaluate(doc, t);
  const { motion } = compiledSceneOf(doc).frames[o]!;
  return { position: motion.position.clone(), velocity: motion.velocity.clone(), progress: motion.progress, onPath: motion.path !== null };
}

const pathA = { id: 'A', name: 'A', points: [[0, 0, 0], [1, 0, 0]], smoothness: 0 };
const pathB = { id: 'B', name: 'B', points: [[0, 5, 0], [1, 5, 0]], smoothness: 0 };

describe('several motion path tracks on one object', () => {
  // Reproduction: track 1 runs path A at 0–1 s, track 2 path B at 2–3 s.
  const tracks = [
    track('one', 'motionPath', 'duck', [linearClip('a', 0, 1, { pathId: 'A' })]),
    track('two', 'motionPath', 'duck', [linearClip('b', 2, 1, { pathId: 'B' })]),
  ];
  const docs = {
    'in document order': restore(rawScene({ objects: [object('duck')], paths: [pathA, pathB], tracks })),
    'in reverse document order': restore(rawScene({ objects: [object('duck')], paths: [pathA, pathB], tracks: [...tracks].reverse() })),
  };

  for (const [order, doc] of Object.entries(docs)) {
    it(`at t = 0.5 the object is on path A, not at B's start (${order})`, () => {
      expect(positionAt(doc, 0.5).toArray()).toEqual([expect.closeTo(0.5, 3), 0, 0]);
    });

    it(`holds A's end until B starts, then the clip that started last wins (${order})`, () => {
      expect(positionAt(doc, 1.5).toArray()).toEqual([expect.closeTo(1, 6), 0, 0]);
      expect(positionAt(doc, 2.5).toArray()).toEqual([expect.closeTo(0.5, 3), 5, 0]);
      expect(positionAt(doc, 9).toArray()).toEqual([expect.closeTo(1, 6), 5, 0]);
    });
  }
});

describe('hold policies of the transforms', () => {
  it('a Rotate clip adds no turn before it starts, and holds its end after', () => {
    const doc = restore(rawScene({
      objects: [object('duck', 'duck', { rotation: [0, 30, 0] })],
      tracks: [track('r', 'rotate', 'duck', [linearClip('r1', 2, 1, { startRotation: [0, 90, 0], endRotation: [0, 180, 0] })])],
    }));
    const turn = (t: number) => {
      const q = evaluate(doc, t)[0]!.quaternion;
      return (2 * Math.atan2(q.y, q.w) * 180) / Math.PI;
    };
    expect(turn(0)).toBeCloseTo(30, 6); // the base rotation alone, not Start Rotation
    expect(turn(2)).toBeCloseTo(120, 6);
    expect(turn(5)).toBeCloseTo(210, 6);
  });

  it('an object with no motion path stays at its own position, with zero velocity', () => {
    const doc = restore(rawScene({ objects: [object('duck', 'duck', { position: [1, 2, 3] })] }));
    const motion = motionAt(doc, 1);
    expect(motion.position.toArray()).toEqual([1, 2, 3]);
    expect(motion.velocity.toArray()).toEqual([0, 0, 0]);
    expect(motion.onPath).toBe(false);
  });
});

describe('the motion context', () => {
  const curvy = { id: 'p', name: 'p', points: [[0, 0, 0], [2, 1, 0], [3, 3, 1], [5, 2, 2]], smoothness: 0.8 };
  const make = (clip: Raw) => restore(rawScene({ objects: [object('duck')], paths: [curvy], tracks: [track('m', 'motionPath', 'duck', [clip])] }));
  const cases: [string, Raw][] = [
    ['Easing None', linearClip('c', 1, 2, { pathId: 'p', pathOffset: [0, 1, 0] })],
    ['Slow-in & Slow-out', { id: 'c', start: 1, duration: 2, params: { pathId: 'p' } }],
    ['Reverse with Slow-in', { id: 'c', start: 1, duration: 2, direction: 'reverse', easing: { mode: 'slowIn', endSpeed: 3 }, params: { pathId: 'p' } }],
  ];

  for (const [name, clip] of cases) {
    it(`velocity agrees with a central difference of positions (${name}, seed 5)`, () => {
      const doc = make(clip);
      const random = mulberry32(5);
      const h = 1e-4;
      for (let n = 0; n < 30; n++) {
        const t = uniform(random, 1.05, 2.95);
        const velocity = motionAt(doc, t).velocity;
        const difference = positionAt(doc, t + h).sub(positionAt(doc, t - h)).divideScalar(2 * h);
        // The baked path is piecewise linear between 512 samples: a few per cent of the speed.
        expect(velocity.distanceTo(difference)).toBeLessThan(0.03 * Math.max(1, difference.length()));
      }
    });
  }

  it('is a pure function of t: the same velocity whatever was evaluated before', () => {
    const doc = make(cases[1]![1]);
    const first = motionAt(doc, 1.7).velocity.toArray();
    motionAt(doc, 2.9);
    motionAt(doc, 0);
    expect(motionAt(doc, 1.7).velocity.toArray()).toEqual(first);
    expect(motionAt(make(cases[1]![1]), 1.7).velocity.toArray()).toEqual(first);
  });

  it('is zero while the clip end is held and before the clip, and the position follows the path', () => {
    const doc = make(cases[0]![1]);
    expect(motionAt(doc, 0.5).velocity.length()).toBe(0);
    expect(motionAt(doc, 0.5).onPath).toBe(false);
    const held = motionAt(doc, 4);
    expect(held.velocity.length()).toBe(0);
    expect(held.progress).toBe(1);
    expect(held.position.toArray()).toEqual([expect.closeTo(5, 5), expect.closeTo(3, 5), expect.closeTo(2, 5)]);
  });

  it('leaves rotation out of the position: a rolling ball on a straight path moves at the path speed', () => {
    const doc = restore(rawScene({
      objects: [object('ball', 'ball')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [4, 0, 0]], smoothness: 0 }],
      tracks: [
        track('r', 'rotate', 'ball', [linearClip('r1', 0, 2, { endRotation: [0, 0, -720] })]),
        track('m', 'motionPath', 'ball', [linearClip('m1', 0, 2, { pathId: 'p' })]),
      ],
    }));
    const velocity = motionAt(doc, 0.5).velocity;
    expect(velocity.toArray()).toEqual([expect.closeTo(2, 6), expect.closeTo(0, 9), expect.closeTo(0, 9)]);
    expect(new Quaternion().angleTo(evaluate(doc, 0.5)[0]!.quaternion)).toBeGreaterThan(1); // half a turn
    expect(new Vector3().copy(evaluate(doc, 0.5)[0]!.position).x).toBeCloseTo(1, 2);
  });
});

describe('lattice writes', () => {
  // The accumulator writes only the axes whose offsets changed since its last write (a hold, a
  // scale along one axis, a bend's untouched axis); whatever came before, the lattice must be the
  // one a fresh evaluation writes in full.
  it('a lattice written in part over earlier frames equals a fresh one, for random time sequences (seed 8)', () => {
    const random = mulberry32(8);
    // The principle presets too: squash (volume-preserving scale), follow through, arc.
    const docs = [restore(stressSceneInput(12, 3) as Raw), restore(principlesStressInput(6) as Raw)];
    for (const doc of docs) {
      const duration = doc.settings.duration;
      let t = 0;
      for (let step = 0; step < 200; step++) {
        // Playback steps, holds (the same t again), and jumps.
        const r = random();
        t = r < 0.2 ? t : r < 0.3 ? uniform(random, -0.5, duration + 0.5) : t + 1 / 30;
        const incremental = evaluate(doc, t).map((pose) => Array.from(pose.lattice));
        const fresh = evaluate(structuredClone(doc), t);
        fresh.forEach((pose, o) => {
          for (let i = 0; i < pose.lattice.length; i++) {
            if (incremental[o]![i] !== pose.lattice[i]) throw new Error(`t ${t}, object ${o}, offset ${i}: ${incremental[o]![i]} ≠ ${pose.lattice[i]}`);
          }
        });
      }
    }
    // Hundreds of evaluations of two stress scenes: about 2 s alone, more on a busy machine.
  }, 30_000);
});
