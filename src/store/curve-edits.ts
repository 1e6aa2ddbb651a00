// Edits of an Animation node's curve (paper §5.1.1), pure functions over its points, sorted by
// time. The end points stay at times 0 and 1; a preset's are held at (0, 0) and (1, 1), since its
// Effect sets their tangents from the clip's Easing; a custom curve's ends may take any value.
import { curveSlope, evaluateCurve, packCurve } from '../engine/curve';
import { LIMITS, type CurvePoint } from '../engine/schema';

/** Closest two points may come in time, so the curve stays a function of time. */
export const MIN_POINT_GAP = 0.01;
const VALUE_LIMIT = 1000;
const TANGENT_LIMIT = 1e4;

const clamp = (x: number, low: number, high: number) => Math.min(high, Math.max(low, x));

export interface CurveRules {
  /** A preset's curve: end points held at (0, 0) and (1, 1). */
  holdEnds: boolean;
}

export function moveCurvePoint(points: readonly CurvePoint[], index: number, time: number, value: number, rules: CurveRules): CurvePoint[] {
  const point = points[index];
  if (!point || !Number.isFinite(time) || !Number.isFinite(value)) return [...points];
  const last = points.length - 1;
  const isEnd = index === 0 || index === last;
  const nextTime = isEnd ? point.time : clamp(time, points[index - 1]!.time + MIN_POINT_GAP, points[index + 1]!.time - MIN_POINT_GAP);
  const nextValue = isEnd && rules.holdEnds ? point.value : clamp(value, -VALUE_LIMIT, VALUE_LIMIT);
  return points.map((p, i) => (i === index ? { ...p, time: nextTime, value: nextValue } : p));
}

/** Sets one side's slope (value per unit time); a point's two sides are edited together unless `broken`. */
export function setCurveTangent(points: readonly CurvePoint[], index: number, side: 'in' | 'out', slope: number, broken = false): CurvePoint[] {
  if (!points[index] || !Number.isFinite(slope)) return [...points];
  const s = clamp(slope, -TANGENT_LIMIT, TANGENT_LIMIT);
  return points.map((p, i) => {
    if (i !== index) return p;
    if (broken) return side === 'in' ? { ...p, inTangent: s } : { ...p, outTangent: s };
    return { ...p, inTangent: s, outTangent: s };
  });
}

/** A point on the curve at `time` (its value and slope there, so the shape does not change), or the same points when there is no room. */
export function addCurvePoint(points: readonly CurvePoint[], time: number): { points: CurvePoint[]; index: number } {
  const sorted = [...points];
  const index = sorted.findIndex((p) => p.time > time);
  if (points.length >= LIMITS.curvePoints || index <= 0) return { points: sorted, index: -1 };
  if (time - sorted[index - 1]!.time < MIN_POINT_GAP || sorted[index]!.time - time < MIN_POINT_GAP) return { points: sorted, index: -1 };
  const packed = packCurve(points);
  const slope = curveSlope(packed, time);
  sorted.splice(index, 0, { time, value: evaluateCurve(packed, time), inTangent: slope, outTangent: slope });
  return { points: sorted, index };
}

/** Removes an interior point (the end points stay). */
export function removeCurvePoint(points: readonly CurvePoint[], index: number): CurvePoint[] {
  if (index <= 0 || index >= points.length - 1) return [...points];
  return points.filter((_, i) => i !== index);
}
