// paper §5.1.1: the Animation node's time warp, a cubic Hermite curve with Unity AnimationCurve
// semantics (each point has a value, an inTangent and an outTangent, slopes in value per time).
import type { CurvePoint, Easing } from './schema';

/** Packed curve: [time, value, inTangent, outTangent] per point, sorted by time. */
export type PackedCurve = Float64Array;
const STRIDE = 4;

export function packCurve(points: readonly CurvePoint[]): PackedCurve {
  const sorted = [...points].sort((a, b) => a.time - b.time);
  const packed = new Float64Array(sorted.length * STRIDE);
  sorted.forEach((p, i) => packed.set([p.time, p.value, p.inTangent, p.outTangent], i * STRIDE));
  return packed;
}

/** Evaluates the curve at `t`, holding the end values outside its time range. Allocation-free. */
export function evaluateCurve(curve: PackedCurve, t: number): number {
  const count = curve.length / STRIDE;
  if (t <= curve[0]!) return curve[1]!;
  const lastIndex = (count - 1) * STRIDE;
  if (t >= curve[lastIndex]!) return curve[lastIndex + 1]!;
  let k = 0;
  while (k < count - 2 && t >= curve[(k + 1) * STRIDE]!) k++;
  const a = k * STRIDE;
  const b = a + STRIDE;
  const t0 = curve[a]!;
  const dt = curve[b]! - t0;
  if (dt <= 0) return curve[b + 1]!;
  const s = (t - t0) / dt;
  const s2 = s * s;
  const s3 = s2 * s;
  const h00 = 2 * s3 - 3 * s2 + 1;
  const h10 = s3 - 2 * s2 + s;
  const h01 = -2 * s3 + 3 * s2;
  const h11 = s3 - s2;
  return h00 * curve[a + 1]! + h10 * dt * curve[a + 3]! + h01 * curve[b + 1]! + h11 * dt * curve[b + 2]!;
}

/** Slope of the curve at `t` (used for speeds, e.g. staging's trail length, paper §5.2). */
export function curveSlope(curve: PackedCurve, t: number, h = 1e-4): number {
  return (evaluateCurve(curve, t + h) - evaluateCurve(curve, t - h)) / (2 * h);
}

/**
 * paper §4.2.3 and §5.2: Easing sets the start point's outTangent and the end point's inTangent.
 * Slow-in eases the start (Start Speed 0) and exposes End Speed; Slow-out eases the end and
 * exposes Start Speed; None exposes both; Slow-in & Slow-out eases both (Figure 5a).
 */
export function easingTangents(easing: Easing): { start: number; end: number } {
  switch (easing.mode) {
    case 'slowInSlowOut':
      return { start: 0, end: 0 };
    case 'slowIn':
      return { start: 0, end: easing.endSpeed };
    case 'slowOut':
      return { start: easing.startSpeed, end: 0 };
    case 'none':
      return { start: easing.startSpeed, end: easing.endSpeed };
  }
}

/** The preset curve's points: the Animation node's points with the end tangents set by Easing. */
export function easedCurvePoints(points: readonly CurvePoint[], easing: Easing): CurvePoint[] {
  const { start, end } = easingTangents(easing);
  const sorted = [...points].sort((a, b) => a.time - b.time);
  return sorted.map((point, i) => ({
    ...point,
    outTangent: i === 0 ? start : point.outTangent,
    inTangent: i === sorted.length - 1 ? end : point.inTangent,
  }));
}

export const DEFAULT_CURVE: readonly CurvePoint[] = [
  { time: 0, value: 0, inTangent: 0, outTangent: 0 },
  { time: 1, value: 1, inTangent: 0, outTangent: 0 },
];
