// Geometry stays invertible (DESIGN.md): no preset, alone or combined, turns a mesh inside out or
// changes its volume by more than a quarter (75–133 %), on any path the path editor makes and any
// parameter in its range. Checked on the FFD's Jacobian (helpers/jacobian.ts): its determinant on a
// 5 × 5 × 5 grid over each lattice box, faces included, and the deformed box's volume (exact
// Gauss–Legendre). Scale clips change the volume on purpose: the volume is measured against what
// the scalings alone make (lattice-accumulator.ts applies them after the other writers, so
// det J = det S · det(I + ∇G) and the ratio is the other writers' own).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compiledSceneOf, evaluate } from '../../src/engine/evaluate';
import { Vector3 } from 'three';
import { restCoordinate, type LatticeBox } from '../../src/engine/ffd';
import { LAYER_MAPS, LatticeGuard, readLayerMaps, writeLayerMaps } from '../../src/engine/lattice-guard';
import { AxisBendWriter } from '../../src/engine/registry/actions/axis-bend';
import { prepareBendWriter } from '../../src/engine/registry/actions/bend';
import { latticeWeights, longestAxisFrom, MotionBendWriter } from '../../src/engine/registry/actions/motion-bend';
import { AXES } from '../../src/engine/schema-parts';
import type { SceneDoc } from '../../src/engine/schema';
import demoScene from '../../src/io/demo-scene.json';
import duckScene from '../../src/io/duck-demo-scene.json';
import hopScene from '../../src/io/hop-demo-scene.json';
import { jacobianDeterminant, minJacobian, volumeRatio } from './helpers/jacobian';
import { continuousLayoutArbitrary, DURATION, layoutArbitrary, uniform } from './helpers/layouts';
import { mulberry32 } from './helpers/random';
import { restore, type Raw } from './helpers/scene';
import { principlesStressInput } from '../fixtures/stress-scene';

const VOLUME = [0.75, 1.33] as const;

/** The same document with only its scalings (Scale and Squash & Stretch tracks) deforming. */
function scalingsOnly(raw: Raw): SceneDoc {
  const tracks = (raw.tracks as Raw[]).map((t) => (t.stylization === 'scale' || t.stylization === 'squashStretch' || t.stylization === 'motionPath' ? t : { ...t, muted: true }));
  return restore({ ...raw, tracks });
}

interface Shape {
  object: string;
  /** The smallest det J over the grid, and the volume ratio, both relative to the scalings' own. */
  det: number;
  volume: number;
}

/** Every deformed object's shape at t. */
function shapesAt(doc: SceneDoc, scalings: SceneDoc, t: number): Shape[] {
  const boxes = compiledSceneOf(doc).objects.map((o) => o.box);
  const own = evaluate(scalings, t).map((pose, o) => jacobianDeterminant(boxes[o]!, pose.lattice, 0.5, 0.5, 0.5));
  return evaluate(doc, t).flatMap((pose, o) => {
    if (pose.lattice.every((x) => x === 0)) return [];
    const box: LatticeBox = boxes[o]!;
    return [{ object: pose.objectId, det: minJacobian(box, pose.lattice) / own[o]!, volume: volumeRatio(box, pose.lattice) / own[o]! }];
  });
}

const sound = (s: Shape) => s.det > 0 && s.volume >= VOLUME[0] && s.volume <= VOLUME[1];

describe('the demo scenes stay invertible at every frame (30 fps)', () => {
  for (const [name, raw] of [['Bouncing ball and fish', demoScene], ['Duck dash', duckScene], ['Hopping duck', hopScene]] as const) {
    it(`${name}: det J > 0 and volume within 75–133 %`, () => {
      const doc = restore(raw), scalings = scalingsOnly(raw as Raw);
      const frames = Math.round(doc.settings.duration * doc.settings.fps);
      let least = Infinity, smallest = Infinity, largest = -Infinity;
      for (let f = 0; f <= frames; f++) {
        for (const shape of shapesAt(doc, scalings, f / doc.settings.fps)) {
          least = Math.min(least, shape.det);
          smallest = Math.min(smallest, shape.volume);
          largest = Math.max(largest, shape.volume);
          expect(sound(shape), `${shape.object} at frame ${f}: min det ${shape.det.toFixed(3)}, volume ${shape.volume.toFixed(3)}`).toBe(true);
        }
      }
      expect(least).toBeGreaterThan(0);
      expect([smallest, largest]).toEqual([expect.closeTo(smallest, 9), expect.closeTo(largest, 9)]);
    });
  }
});

describe('random paths, parameters and clip layouts of arc, squash & stretch, follow through, bend and scale', () => {
  it('stay invertible, volume within 75–133 % (seed 20261218)', () => {
    fc.assert(
      fc.property(layoutArbitrary, fc.array(uniform(0, DURATION), { minLength: 8, maxLength: 8 }), (raw, times) => {
        const doc = restore(raw), scalings = scalingsOnly(raw);
        for (const t of times) {
          for (const shape of shapesAt(doc, scalings, t)) {
            if (!sound(shape)) throw new Error(`at t = ${t}: min det ${shape.det}, volume ${shape.volume}`);
          }
        }
      }),
      { seed: 20261218, numRuns: 300 },
    );
  }, 30_000);
});

/** How much the pose and lattice change from t to u: the lattice relative to the box, the position to the object's size, the rotation in radians. */
function change(doc: SceneDoc, t: number, u: number): { lattice: number; position: number; rotation: number } {
  const box = compiledSceneOf(doc).objects[0]!.box;
  const size = Math.max(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]);
  const a = evaluate(doc, t)[0]!;
  const position = a.position.clone(), quaternion = a.quaternion.clone(), lattice = Float64Array.from(a.lattice);
  const b = evaluate(doc, u)[0]!;
  let most = 0;
  for (let i = 0; i < lattice.length; i++) most = Math.max(most, Math.abs(lattice[i]! - b.lattice[i]!));
  return { lattice: most / size, position: position.distanceTo(b.position) / (size * Math.max(b.scale.x, b.scale.y, b.scale.z)), rotation: quaternion.angleTo(b.quaternion) };
}

const STEP = 1e-6;
const TOLERANCE = 1e-3;

/**
 * Whether the document is continuous from t to t + 1e-6: each change within 1e-3, or, where the
 * document moves that fast, spread over the step (no tenth of it holds half the change, as a jump
 * would).
 */
function continuousAt(doc: SceneDoc, t: number): string | null {
  const whole = change(doc, t, t + STEP);
  for (const key of ['lattice', 'position', 'rotation'] as const) {
    if (whole[key] <= TOLERANCE) continue;
    let most = 0;
    for (let n = 0; n < 10; n++) most = Math.max(most, change(doc, t + (n * STEP) / 10, t + ((n + 1) * STEP) / 10)[key]);
    if (most > 0.5 * whole[key]) return `${key} jumps by ${whole[key]} at t = ${t}`;
  }
  return null;
}

/** The t of the largest lattice change between 200 steps over the scene, narrowed down to one 1e-6 step by halving. */
function steepest(doc: SceneDoc): number {
  const end = DURATION - 2 * STEP, steps = 200;
  let at = 0, largest = -1;
  for (let i = 0; i < steps; i++) {
    const c = change(doc, (i * end) / steps, ((i + 1) * end) / steps).lattice;
    if (c > largest) [largest, at] = [c, i];
  }
  let low = (at * end) / steps, high = ((at + 1) * end) / steps;
  while (high - low > STEP) {
    const mid = (low + high) / 2;
    if (change(doc, low, mid).lattice >= change(doc, mid, high).lattice) high = mid;
    else low = mid;
  }
  return low;
}

describe('continuity', () => {
  it('pose and lattice at t and t + 1e-6 differ by little, at random t and where the lattice changes fastest (seed 11)', () => {
    fc.assert(
      fc.property(continuousLayoutArbitrary, uniform(0, DURATION - 2 * STEP), (raw, t) => {
        const doc = restore(raw);
        for (const at of [t, steepest(doc)]) {
          const jump = continuousAt(doc, at);
          if (jump) throw new Error(jump);
        }
      }),
      { seed: 11, numRuns: 150 },
    );
  }, 30_000);
});

describe('the composition guard', () => {
  // The principles stress scene: on the balls, follow through bends the top back against the
  // motion while the arc bends the body along the bouncing path, and near each bounce their sum
  // folds (det J below 0 unguarded): the guard turns them back together there.
  const raw = principlesStressInput(4);
  const fights = { ...raw, tracks: (raw.tracks as Raw[]).filter((t) => t.stylization !== 'squashStretch' && t.stylization !== 'staging') };

  it('keeps follow through and arc on a bouncing ball invertible at every frame, and moving continuously', () => {
    const doc = restore(fights), scalings = scalingsOnly(fights);
    const boxes = compiledSceneOf(doc).objects.map((o) => o.box);
    for (let f = 0; f < 300; f++) {
      const t = f / 30;
      for (const shape of shapesAt(doc, scalings, t)) {
        expect(sound(shape), `${shape.object} at frame ${f}: min det ${shape.det.toFixed(3)}, volume ${shape.volume.toFixed(3)}`).toBe(true);
      }
      const before = evaluate(doc, t).map((pose) => Float64Array.from(pose.lattice));
      evaluate(doc, t + STEP).forEach((pose, o) => {
        const box = boxes[o]!;
        const size = Math.max(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]);
        let most = 0;
        for (let i = 0; i < pose.lattice.length; i++) most = Math.max(most, Math.abs(pose.lattice[i]! - before[o]![i]!));
        expect(most / size, `${pose.objectId} at frame ${f}`).toBeLessThan(TOLERANCE);
      });
    }
  });

  it('measures a sum of layered writers as sampling it does (seed 3)', () => {
    const rnd = mulberry32(3);
    const box: LatticeBox = { min: [-0.3, -1.2, -0.5], max: [0.9, 0.4, 0.2] };
    const guard = new LatticeGuard(box);
    // A displacement whose every layer across `axis` moves by its own random affine map.
    const layered = (axis: number) => {
      const maps = Array.from({ length: 4 }, () => Array.from({ length: 12 }, () => 0.6 * (rnd() - 0.5)));
      return Float64Array.from({ length: 192 }, (_, w) => {
        const p = Math.floor(w / 3), c = w % 3, m = maps[[p % 4, (p >> 2) % 4, p >> 4][axis]!]!;
        return m[c]! + [0, 1, 2].reduce((sum, a) => sum + m[3 + 3 * a + c]! * restCoordinate(box, p, a), 0);
      });
    };
    for (let n = 0; n < 200; n++) {
      const a = n % 3, b = n % 2 ? a : (a + 1 + (n % 4 >> 1)) % 3;
      const first = layered(a), second = layered(b);
      const sum = first.map((x, i) => x + second[i]!);
      const maps = new Float64Array(3 * LAYER_MAPS), one = new Float64Array(LAYER_MAPS);
      for (const [d, axis] of [[first, a], [second, b]] as const) {
        readLayerMaps(d, axis, one, 0, 0);
        for (let i = 0; i < LAYER_MAPS; i++) maps[axis * LAYER_MAPS + i]! += one[i]!;
      }
      guard.measureSampled(sum);
      const dets = Float64Array.from(guard.dets), volume = guard.volume[0]!;
      if (a === b) guard.measureLayered(maps, a * LAYER_MAPS, a);
      else guard.measurePair(maps, Math.min(a, b) * LAYER_MAPS, Math.min(a, b), Math.max(a, b) * LAYER_MAPS, Math.max(a, b));
      for (let p = 0; p < 64; p++) expect(guard.dets[p]).toBeCloseTo(dets[p]!, 10);
      expect(guard.volume[0]).toBeCloseTo(volume, 10);
    }
  });

  it('takes each bend’s layer maps for its displacement (seed 5)', () => {
    const rnd = mulberry32(5);
    const maps = new Float64Array(LAYER_MAPS);
    for (let n = 0; n < 200; n++) {
      const min = [rnd() - 1, rnd() - 1, rnd() - 1] as const;
      const box: LatticeBox = { min, max: [min[0] + 0.1 + rnd() * 2, min[1] + 0.1 + rnd() * 2, min[2] + 0.1 + rnd() * 2] };
      const center = new Vector3(min[0] + rnd(), min[1] + rnd(), min[2] + rnd());
      const { axis, reach } = longestAxisFrom(box, center);
      const against = new MotionBendWriter(axis, (rnd() - 0.5) * 10 / reach, center, box, latticeWeights(box, center));
      against.aimAgainst(new Vector3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5));
      const along = prepareBendWriter(box, { center: 'freeform', centerPoint: [center.x, center.y, center.z], direction: AXES[n % 6]!, directionVector: [1, 0, 0], factor: (rnd() - 0.5) * 8 });
      if (!(along instanceof AxisBendWriter)) throw new Error('a bend along a box axis is an AxisBendWriter');
      for (const writer of [against, along] as const) {
        writer.amount[0] = rnd();
        const own = new Float64Array(192), fromMaps = new Float64Array(192);
        writer.addTo(own);
        writer.layerMaps(maps, 0);
        writeLayerMaps(maps, 0, writer.layerAxis, fromMaps, 0);
        for (let i = 0; i < 192; i++) expect(fromMaps[i]).toBeCloseTo(own[i]!, 9);
      }
    }
  });
});
