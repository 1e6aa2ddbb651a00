// Bend along a box axis (registry/actions/bend.ts): the fast writer is the general one, exactly.
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { BendWriter, prepareBendWriter } from '../../src/engine/registry/actions/bend';
import { AxisBendWriter } from '../../src/engine/registry/actions/axis-bend';
import { bernstein, boxSize, restCoordinate, type LatticeBox } from '../../src/engine/ffd';
import { centerPoint, axisVector } from '../../src/engine/registry/geometry';
import { mulberry32 } from './helpers/random';
import { AXES, CENTERS } from '../../src/engine/schema-parts';

/** The general per-pair writer for the same bend (what prepareBendWriter built before the axis case). */
function general(box: LatticeBox, g: any): BendWriter {
  const c = centerPoint(box, g.center, g.centerPoint, new Vector3());
  const d = axisVector(g.direction, new Vector3());
  const rest = Array.from({ length: 64 }, (_, p) => new Vector3(restCoordinate(box, p, 0), restCoordinate(box, p, 1), restCoordinate(box, p, 2)).sub(c));
  let length: Vector3 | null = null; let reach = 0;
  for (const axis of [new Vector3(0, 1, 0), new Vector3(1, 0, 0), new Vector3(0, 0, 1)]) {
    const across = axis.clone().addScaledVector(d, -axis.dot(d)); if (across.lengthSq() < 1e-6) continue; across.normalize();
    const far = Math.max(...rest.map((v) => Math.abs(v.dot(across)))); if (far > reach + 1e-9) [length, reach] = [across, far];
  }
  const per = [0, 1, 2].map((a) => { const b = new Float64Array(4); bernstein(Math.min(1, Math.max(0, (c.getComponent(a) - box.min[a]!) / boxSize(box, a))), b, new Float64Array(4)); return b; });
  const w = new Float64Array(64); for (let p = 0; p < 64; p++) w[p] = per[0]![p % 4]! * per[1]![Math.floor(p / 4) % 4]! * per[2]![Math.floor(p / 16)]!;
  return new BendWriter(length!, d, (g.factor * Math.PI) / 2 / reach, rest.map((v) => ({ s: v.dot(length!), a: v.dot(d) })), w);
}

// Oracle: the closed-form axis bend (AxisBendWriter) against the general per-pair BendWriter it
// replaces for ±X/±Y/±Z directions, on random boxes, centres, factors and separable offsets.
describe('axis bend = general bend', () => {
  it('agrees on 300 random bends (seed 7), written over (under a scaling) and added, to 1e-9', () => {
    const rnd = mulberry32(7);
    for (let n = 0; n < 300; n++) {
      const min = [rnd() - 1, rnd() - 1, rnd() - 1] as const;
      const box: LatticeBox = { min, max: [min[0] + 0.1 + rnd() * 2, min[1] + 0.1 + rnd() * 2, min[2] + 0.1 + rnd() * 2] };
      const g = { center: CENTERS[n % 4], centerPoint: [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5], direction: AXES[Math.floor(rnd() * 6)], directionVector: [1, 0, 0], factor: (rnd() - 0.5) * 8 };
      const fast = prepareBendWriter(box, g as any)!;
      expect(fast).toBeInstanceOf(AxisBendWriter);
      const slow = general(box, g);
      const sep = Float64Array.from({ length: 12 }, () => rnd() - 0.5);
      const scale = Float64Array.from({ length: 3 }, () => 0.2 + 2 * rnd());
      const amount = rnd();
      fast.amount[0] = amount; slow.amount[0] = amount;
      const a = new Float64Array(192), b = new Float64Array(192);
      const wa = fast.writeOver(a, sep, scale, false), wb = slow.writeOver(b, sep, scale);
      expect(wa).toBe(wb);
      for (let i = 0; i < 192; i++) if (!(Math.abs(a[i]! - b[i]!) < 1e-9 * (1 + Math.abs(b[i]!)))) throw new Error(`${n} ${i} ${a[i]} ${b[i]}`);
      const base = Float64Array.from({ length: 192 }, () => rnd());
      const c2 = Float64Array.from(base), d2 = Float64Array.from(base);
      fast.addTo(c2); slow.addTo(d2);
      for (let i = 0; i < 192; i++) if (!(Math.abs(c2[i]! - d2[i]!) < 1e-9 * (1 + Math.abs(d2[i]!)))) throw new Error(`add ${n} ${i} ${c2[i]} ${d2[i]}`);
    }
  });
});
