// paper §5.1.1: the Animation node's curve, a cubic Hermite curve with Unity AnimationCurve
// semantics; paper §4.2.3 / §5.2: Easing sets the start point's outTangent and the end point's
// inTangent (Figure 5).
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_CURVE,
  curveSlope,
  easedCurvePoints,
  easingTangents,
  evaluateCurve,
  packCurve,
} from '../../src/engine/curve';
import type { CurvePoint, Easing } from '../../src/engine/schema';

const point = (time: number, value: number, inTangent: number, outTangent: number): CurvePoint => ({ time, value, inTangent, outTangent });

/** The two-point curve from (0, 0) to (1, 1) with the given end tangents. */
const unitCurve = (start: number, end: number) => packCurve([point(0, 0, 0, start), point(1, 1, end, 0)]);

/** Independent oracle: the same segment as a cubic Bézier (Unity's control points at ±tangent·dt/3). */
function bezierSegment(a: CurvePoint, b: CurvePoint, t: number): number {
  const dt = b.time - a.time;
  const s = (t - a.time) / dt;
  const p0 = a.value, p1 = a.value + (a.outTangent * dt) / 3, p2 = b.value - (b.inTangent * dt) / 3, p3 = b.value;
  const r = 1 - s;
  return r * r * r * p0 + 3 * r * r * s * p1 + 3 * r * s * s * p2 + s * s * s * p3;
}

const H = 1e-7;
const rightSlope = (curve: Float64Array, t: number) => (evaluateCurve(curve, t + H) - evaluateCurve(curve, t)) / H;
const leftSlope = (curve: Float64Array, t: number) => (evaluateCurve(curve, t) - evaluateCurve(curve, t - H)) / H;
const samples = Array.from({ length: 101 }, (_, i) => i / 100);

const easing = (mode: Easing['mode'], startSpeed: number, endSpeed: number): Easing => ({ mode, startSpeed, endSpeed });
const easedUnit = (e: Easing) => packCurve(easedCurvePoints(DEFAULT_CURVE, e));

describe('evaluateCurve on the two-point preset curve (paper §5.1.1)', () => {
  it('is anchored at (0, 0) and (1, 1) whatever the tangents', () => {
    for (const [a, b] of [[0, 0], [1, 1], [5, 0], [0, 7], [-2, 3]] as const) {
      expect(evaluateCurve(unitCurve(a, b), 0)).toBe(0);
      expect(evaluateCurve(unitCurve(a, b), 1)).toBe(1);
    }
  });

  it('tangents 1 and 1 give the identity line (paper Figure 5b)', () => {
    const curve = unitCurve(1, 1);
    for (const t of samples) expect(Math.abs(evaluateCurve(curve, t) - t)).toBeLessThanOrEqual(1e-15);
  });

  it('tangents 0 and 0 give smoothstep 3t² − 2t³ (slow-in & slow-out, paper Figure 5a)', () => {
    const curve = unitCurve(0, 0);
    for (const t of samples) expect(Math.abs(evaluateCurve(curve, t) - (3 * t * t - 2 * t * t * t))).toBeLessThanOrEqual(1e-15);
    expect(evaluateCurve(curve, 0.25)).toBeCloseTo(0.15625, 15);
    expect(evaluateCurve(curve, 0.5)).toBe(0.5);
  });

  it('holds the end values outside [0, 1]', () => {
    const curve = packCurve([point(0, 0.2, 0, 4), point(1, 0.7, -3, 0)]);
    for (const t of [-1e9, -1, -1e-9]) expect(evaluateCurve(curve, t)).toBe(0.2);
    for (const t of [1 + 1e-9, 2, 1e9]) expect(evaluateCurve(curve, t)).toBe(0.7);
  });

  it('matches a cubic Bézier with control points at ±tangent/3', () => {
    const a = point(0, 0, 0, 2.5), b = point(1, 1, -0.5, 0);
    const curve = packCurve([a, b]);
    for (const t of samples) expect(evaluateCurve(curve, t)).toBeCloseTo(bezierSegment(a, b, t), 14);
  });
});

describe('easing modes (paper §4.2.3 Slow-in and slow-out, §5.2)', () => {
  it('Slow-in & Slow-out has zero slope at both ends and ignores the speeds', () => {
    const curve = easedUnit(easing('slowInSlowOut', 4, 6));
    expect(rightSlope(curve, 0)).toBeCloseTo(0, 5);
    expect(leftSlope(curve, 1)).toBeCloseTo(0, 5);
    for (const t of samples) expect(evaluateCurve(curve, t)).toBeCloseTo(3 * t * t - 2 * t * t * t, 14);
  });

  it('Slow-in has zero slope at the start and End Speed at the end (Start Speed is not used)', () => {
    const curve = easedUnit(easing('slowIn', 7, 2.5));
    expect(rightSlope(curve, 0)).toBeCloseTo(0, 5);
    expect(leftSlope(curve, 1)).toBeCloseTo(2.5, 5);
  });

  it('Slow-out has Start Speed at the start and zero slope at the end (End Speed is not used)', () => {
    const curve = easedUnit(easing('slowOut', 3, 9));
    expect(rightSlope(curve, 0)).toBeCloseTo(3, 5);
    expect(leftSlope(curve, 1)).toBeCloseTo(0, 5);
  });

  it('None uses Start Speed at the start and End Speed at the end', () => {
    const curve = easedUnit(easing('none', 0.5, 2));
    expect(rightSlope(curve, 0)).toBeCloseTo(0.5, 5);
    expect(leftSlope(curve, 1)).toBeCloseTo(2, 5);
  });

  it('None with speeds 1 and 1 is the identity (paper Figure 5b)', () => {
    const curve = easedUnit(easing('none', 1, 1));
    for (const t of samples) expect(Math.abs(evaluateCurve(curve, t) - t)).toBeLessThanOrEqual(1e-15);
  });

  it('easingTangents maps each mode to the start outTangent and end inTangent', () => {
    expect(easingTangents(easing('slowInSlowOut', 2, 3))).toEqual({ start: 0, end: 0 });
    expect(easingTangents(easing('slowIn', 2, 3))).toEqual({ start: 0, end: 3 });
    expect(easingTangents(easing('slowOut', 2, 3))).toEqual({ start: 2, end: 0 });
    expect(easingTangents(easing('none', 2, 3))).toEqual({ start: 2, end: 3 });
  });
});

describe('multi-point custom curves (paper §5.3)', () => {
  // Uneven segment lengths, so a tangent not scaled by the segment's duration shows.
  const points = [point(0, 0, 0, 1), point(0.2, 0.8, 2, -1), point(0.7, 0.4, 0.5, 0.5), point(1, 1, 3, 0)];
  const curve = packCurve(points);

  it('passes through every point', () => {
    for (const p of points) expect(evaluateCurve(curve, p.time)).toBeCloseTo(p.value, 15);
  });

  it('has the inTangent as its slope arriving at a point and the outTangent leaving it', () => {
    for (let i = 0; i < points.length; i++) {
      const p = points[i]!;
      if (i > 0) expect(leftSlope(curve, p.time)).toBeCloseTo(p.inTangent, 5);
      if (i < points.length - 1) expect(rightSlope(curve, p.time)).toBeCloseTo(p.outTangent, 5);
    }
  });

  it('matches the Bézier oracle segment by segment', () => {
    for (const t of samples) {
      const k = Math.max(0, points.findLastIndex((p) => p.time <= t && p !== points[points.length - 1]));
      expect(evaluateCurve(curve, t)).toBeCloseTo(bezierSegment(points[k]!, points[k + 1]!, t), 14);
    }
  });

  it('packCurve sorts points by time', () => {
    const shuffled = packCurve([points[2]!, points[0]!, points[3]!, points[1]!]);
    expect(Array.from(shuffled)).toEqual(Array.from(curve));
  });

  it('curveSlope matches the analytic slope inside a segment', () => {
    // A segment with tangents 0 and 0 from 0 to 1 is smoothstep; its slope is 6t − 6t².
    const smooth = unitCurve(0, 0);
    for (const t of [0.1, 0.3, 0.5, 0.8]) expect(curveSlope(smooth, t)).toBeCloseTo(6 * t - 6 * t * t, 6);
  });
});

describe('easedCurvePoints', () => {
  it('sets only the first outTangent and the last inTangent, keeping the rest', () => {
    const input = [point(1, 1, 11, 12), point(0, 0, 21, 22), point(0.5, 0.3, 31, 32)];
    const before = structuredClone(input);
    const eased = easedCurvePoints(input, easing('none', 4, 5));
    expect(eased).toEqual([point(0, 0, 21, 4), point(0.5, 0.3, 31, 32), point(1, 1, 5, 12)]);
    expect(input).toEqual(before); // the Animation node's own points are not modified
  });

  it('applied to the default curve gives the preset curve of each mode', () => {
    expect(easedCurvePoints(DEFAULT_CURVE, easing('slowIn', 2, 3))).toEqual([point(0, 0, 0, 0), point(1, 1, 3, 0)]);
    expect(easedCurvePoints(DEFAULT_CURVE, easing('slowOut', 2, 3))).toEqual([point(0, 0, 0, 2), point(1, 1, 0, 0)]);
  });
});

describe('easing never overshoots (a high speed is a fast start or finish, never past the end)', () => {
  const MODES: Easing['mode'][] = ['slowIn', 'slowOut', 'none', 'slowInSlowOut'];
  const SPEEDS = [0, 0.5, 1, 2, 2.9, 3, 3.1, 4, 5, 7.5, 10];

  it('stays within 0–1 and never goes back, for every mode and every Start/End Speed the inspector accepts', () => {
    const failures: string[] = [];
    for (const mode of MODES) {
      for (const startSpeed of SPEEDS) {
        for (const endSpeed of SPEEDS) {
          const curve = packCurve(easedCurvePoints(DEFAULT_CURVE, { mode, startSpeed, endSpeed }));
          let previous = 0;
          for (let i = 0; i <= 400; i++) {
            const value = evaluateCurve(curve, i / 400);
            if (value < previous - 1e-12 || value > 1 + 1e-12 || curveSlope(curve, i / 400) < -1e-9) failures.push(`${mode} ${startSpeed}/${endSpeed} at ${i / 400}: ${value}`);
            previous = value;
          }
        }
      }
    }
    expect(failures).toEqual([]);
  });

  it('starts at Start Speed and finishes at End Speed, however high (the dash: Slow-out with Start Speed 10)', () => {
    for (const speed of [4, 6, 10]) {
      expect(rightSlope(unitCurve(speed, 0), 0)).toBeCloseTo(speed, 3);
      expect((evaluateCurve(unitCurve(0, speed), 1) - evaluateCurve(unitCurve(0, speed), 1 - H)) / H).toBeCloseTo(speed, 3);
      expect(rightSlope(unitCurve(speed, speed), 0)).toBeCloseTo(speed, 3);
    }
    // Faster is faster: a higher Start Speed is further along at every moment of the first half.
    for (const t of [0.05, 0.1, 0.2, 0.4]) expect(evaluateCurve(unitCurve(10, 0), t)).toBeGreaterThan(evaluateCurve(unitCurve(5, 0), t));
    // Slow-out at 10 does not arrive early and park: it is still short of the end at 90 % of the clip.
    expect(evaluateCurve(unitCurve(10, 0), 0.9)).toBeLessThan(1 - 1e-4);
  });

  it('is continuous in the speeds: past 3 the curve changes by as little as the speed does', () => {
    for (const t of [0.1, 0.3, 0.5, 0.7, 0.9]) {
      expect(Math.abs(evaluateCurve(unitCurve(3 + 1e-6, 0), t) - evaluateCurve(unitCurve(3, 0), t))).toBeLessThan(1e-5);
      expect(Math.abs(evaluateCurve(unitCurve(3 + 1e-6, 3 + 1e-6), t) - evaluateCurve(unitCurve(3, 3), t))).toBeLessThan(1e-5);
    }
  });

  it('its slope is the derivative of its value, in the monotone segments too', () => {
    for (const [start, end] of [[10, 0], [0, 10], [8, 5], [4, 1]] as const) {
      const curve = unitCurve(start, end);
      for (const t of [0.01, 0.2, 0.5, 0.8, 0.99]) {
        const numeric = (evaluateCurve(curve, t + 1e-6) - evaluateCurve(curve, t - 1e-6)) / 2e-6;
        expect(curveSlope(curve, t)).toBeCloseTo(numeric, 4);
      }
    }
  });

  it('a curve drawn with tangents against its rise (an anticipation) keeps its overshoot', () => {
    const pullBack = packCurve([point(0, 0, 0, -2), point(1, 1, 0, 0)]);
    expect(Math.min(...Array.from({ length: 11 }, (_, i) => evaluateCurve(pullBack, i / 10)))).toBeLessThan(0);
  });
});
