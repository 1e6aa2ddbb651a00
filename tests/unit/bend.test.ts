// Bend Deformation (paper §4.2.2, §5.1.3, Figure 4c/d): a curved bend pinned at the Bend Center,
// as registry/actions/bend.ts explains; the paper's literal formula is kept here as a named case.
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { evaluate } from '../../src/engine/evaluate';
import { deformVertex, type LatticeBox } from '../../src/engine/ffd';
import { FOLD_MARGIN, MAX_LAYER_TURN } from '../../src/engine/registry/actions/bend-limit';
import type { SceneDoc } from '../../src/engine/schema';
import catalog from '../../src/engine/model-catalog.json';
import { linearClip, object, rawScene, restore, track, type Raw } from './helpers/scene';

type V3 = [number, number, number];
const boxOf = (model: keyof typeof catalog): LatticeBox => catalog[model] as unknown as LatticeBox;
const duck = boxOf('duck');
const fish = boxOf('fish');
const mid = (box: LatticeBox, a: number) => (box.min[a]! + box.max[a]!) / 2;

function latticeAt(doc: SceneDoc, t: number, id: string): Float64Array {
  return Float64Array.from(evaluate(doc, t).find((p) => p.objectId === id)!.lattice);
}

function bentDoc(model: 'duck' | 'fish', params: Raw, clip: Raw = {}): SceneDoc {
  return restore(rawScene({
    objects: [object(model, model)],
    tracks: [track('t', 'bend', model, [{ ...linearClip('c', 0, 1, params), ...clip }])],
  }));
}

const deform = (box: LatticeBox, lattice: ArrayLike<number>, p: V3): V3 => {
  const out: V3 = [0, 0, 0];
  deformVertex(box, lattice, p[0], p[1], p[2], out, 0);
  return out;
};

function restPoint(box: LatticeBox, index: number): V3 {
  const steps = [index % 4, Math.floor(index / 4) % 4, Math.floor(index / 16)];
  return [0, 1, 2].map((a) => box.min[a]! + (steps[a]! / 3) * (box.max[a]! - box.min[a]!)) as V3;
}

/** The duck's centre line, bottom to top, deformed by `lattice`: [height, offset along X]. */
function centreLine(lattice: ArrayLike<number>, samples = 11): [number, number][] {
  return Array.from({ length: samples }, (_, i) => {
    const y = duck.min[1] + (i / (samples - 1)) * (duck.max[1] - duck.min[1]);
    const [x] = deform(duck, lattice, [mid(duck, 0), y, mid(duck, 2)]);
    return [y - duck.min[1], x - mid(duck, 0)];
  });
}

/** Largest distance of the offsets from the straight line through the first and last, relative to the last. */
function departureFromStraight(line: [number, number][]): number {
  const [h, tip] = line[line.length - 1]!;
  return Math.max(...line.map(([y, x]) => Math.abs(x - (tip * y) / h))) / Math.abs(tip);
}

describe('Bend on the duck, Bottom Center, +X, factor 1', () => {
  const doc = bentDoc('duck', { bendCenter: 'bottomCenter', bendDirection: '+X', bendFactor: 1 });
  const lattice = latticeAt(doc, 1, 'duck');

  it('keeps the bottom centre where it is, and the whole base with it (no V fold)', () => {
    const bottom: V3 = [mid(duck, 0), duck.min[1], mid(duck, 2)];
    expect(deform(duck, lattice, bottom)).toEqual(bottom.map((v) => expect.closeTo(v, 9)));
    for (const corner of [[duck.min[0], duck.min[1], duck.min[2]], [duck.max[0], duck.min[1], duck.max[2]]] as V3[]) {
      expect(deform(duck, lattice, corner)).toEqual(corner.map((v) => expect.closeTo(v, 9)));
    }
  });

  it('curves the centre line: its offset is not within 5 % of a straight line', () => {
    const line = centreLine(lattice);
    expect(line[line.length - 1]![1]).toBeGreaterThan(0.2); // the top moves towards +X
    expect(departureFromStraight(line)).toBeGreaterThan(0.05);
    // Curving, not kinking: the offset grows monotonically up the line.
    for (let i = 1; i < line.length; i++) expect(line[i]![1]).toBeGreaterThan(line[i - 1]![1]);
  });

  it('puts every control point on its circle: turned by θ = κ·s about the axis through C + D/κ', () => {
    const height = duck.max[1] - duck.min[1];
    // Factor 1 asks for κ = (π/2) / height (the far end turned 90°), which brings the circle's
    // centre within the duck's half-width of its inner side (det J 0.05 there): the bend is held
    // at the radius its thickness allows (bend-limit.ts), and so at the layers' largest turn.
    const halfWidth = (duck.max[0] - duck.min[0]) / 2;
    const kappa = Math.min((Math.PI / 2) / height, 1 / (FOLD_MARGIN * halfWidth), MAX_LAYER_TURN / (height / 3));
    const c = new Vector3(mid(duck, 0), duck.min[1], mid(duck, 2));
    for (let p = 0; p < 64; p++) {
      const rest = new Vector3(...restPoint(duck, p));
      const s = rest.y - c.y; // along the length axis L = +Y
      const a = rest.x - c.x; // along D = +X
      const r = 1 / kappa;
      const theta = kappa * s;
      const want = new Vector3(c.x + r - (r - a) * Math.cos(theta), c.y + (r - a) * Math.sin(theta), rest.z);
      const got = rest.clone().add(new Vector3(lattice[3 * p]!, lattice[3 * p + 1]!, lattice[3 * p + 2]!));
      expect(got.distanceTo(want), `control point ${p}`).toBeLessThan(1e-5);
    }
  });

  it("the paper's literal formula, V_B · D_i · Bend Factor, folds the duck's base; the curved bend does not", () => {
    // Kept to document the choice (registry/actions/bend.ts): with D_i the full 3-D distance to the
    // line of V_B, every point moves along +X by that distance, so the base's front and back edges
    // (D_i = depth / 2) slide forward while its centre stays: the base folds into a V.
    const c = new Vector3(mid(duck, 0), duck.min[1], mid(duck, 2));
    const literal = new Float32Array(192);
    for (let p = 0; p < 64; p++) {
      const v = new Vector3(...restPoint(duck, p)).sub(c);
      literal[3 * p] = Math.hypot(v.y, v.z) * 1;
    }
    const baseEdge: V3 = [mid(duck, 0), duck.min[1], duck.max[2]];
    expect(deform(duck, literal, baseEdge)[0] - baseEdge[0]).toBeCloseTo(duck.max[2] - mid(duck, 2), 5);
    expect(deform(duck, lattice, baseEdge)[0] - baseEdge[0]).toBeCloseTo(0, 9);
  });
});

describe('Bend, other centres and directions', () => {
  it('Center along +Y on the fish: both ends curve up, the middle stays (a U)', () => {
    const doc = bentDoc('fish', { bendCenter: 'center', bendDirection: '+Y', bendFactor: 0.6 });
    const lattice = latticeAt(doc, 1, 'fish');
    const at = (x: number) => deform(fish, lattice, [x, mid(fish, 1), mid(fish, 2)]);
    const centre = at(mid(fish, 0));
    expect(centre[1]).toBeCloseTo(mid(fish, 1), 9);
    expect(at(fish.min[0])[1] - mid(fish, 1)).toBeGreaterThan(0.05);
    expect(at(fish.max[0])[1] - mid(fish, 1)).toBeCloseTo(at(fish.min[0])[1] - mid(fish, 1), 6);
  });

  it('a negative factor bends the other way, the mirror image', () => {
    const plus = latticeAt(bentDoc('duck', { bendFactor: 0.8 }), 1, 'duck');
    const minus = latticeAt(bentDoc('duck', { bendFactor: -0.8 }), 1, 'duck');
    // Mirrored across the plane through the centre across D (x index i ↔ 3 − i).
    for (let p = 0; p < 64; p++) {
      const mirror = p - (p % 4) + (3 - (p % 4));
      expect(minus[3 * p]).toBeCloseTo(-plus[3 * mirror]!, 5); // along D
      expect(minus[3 * p + 1]).toBeCloseTo(plus[3 * mirror + 1]!, 5); // along L
    }
  });

  it('a freeform direction bends across it and stays finite', () => {
    const doc = bentDoc('fish', { bendCenter: 'freeform', bendCenterPoint: [0.1, -0.2, 0.05], bendDirection: 'freeform', bendDirectionVector: [0.6, 0, 0.8], bendFactor: 2 });
    const lattice = latticeAt(doc, 1, 'fish');
    expect(lattice.every(Number.isFinite)).toBe(true);
    expect(lattice.some((x) => Math.abs(x) > 0.01)).toBe(true);
    // The freeform centre itself does not move.
    expect(deform(fish, lattice, [0.1, -0.2, 0.05])).toEqual([0.1, -0.2, 0.05].map((v) => expect.closeTo(v, 6)));
  });

  it('a zero direction or factor leaves the lattice at rest', () => {
    expect(latticeAt(bentDoc('duck', { bendDirection: 'freeform', bendDirectionVector: [0, 0, 0] }), 1, 'duck').every((x) => x === 0)).toBe(true);
    expect(latticeAt(bentDoc('duck', { bendFactor: 0 }), 1, 'duck').every((x) => x === 0)).toBe(true);
  });

  it('grows with the eased progress, from rest to the full bend', () => {
    const doc = bentDoc('duck', { bendFactor: 1 }, { easing: { mode: 'slowInSlowOut' } });
    const tip = (t: number) => centreLine(latticeAt(doc, t, 'duck')).at(-1)![1];
    expect(tip(0)).toBeCloseTo(0, 9);
    expect(tip(0.25)).toBeGreaterThan(0);
    expect(tip(0.25)).toBeLessThan(tip(0.5));
    expect(tip(0.5)).toBeLessThan(tip(1));
    expect(tip(1)).toBeCloseTo(tip(5), 9); // held after the clip
  });
});

describe('hold policy: a lone Reverse bend clip at 2–3 s', () => {
  const doc = restore(rawScene({
    objects: [object('fish', 'fish')],
    tracks: [track('t', 'bend', 'fish', [linearClip('c', 2, 1, { bendCenter: 'center', bendDirection: '+Y', bendFactor: 1 }, { direction: 'reverse' })])],
  }));

  it('leaves the fish at rest at t = 0, before the clip', () => {
    expect(latticeAt(doc, 0, 'fish').every((x) => x === 0)).toBe(true);
    expect(latticeAt(doc, 1.99, 'fish').every((x) => x === 0)).toBe(true);
  });

  it('starts fully bent, unbends, and holds its end state (rest, for a Reverse clip)', () => {
    expect(latticeAt(doc, 2, 'fish').some((x) => Math.abs(x) > 0.05)).toBe(true);
    expect(latticeAt(doc, 3.5, 'fish').every((x) => Math.abs(x) < 1e-9)).toBe(true);
  });
});
