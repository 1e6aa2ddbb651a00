// paper §5.1.1: the Animation node's time warp, a cubic Hermite curve with Unity AnimationCurve
// semantics (each point has a value, an inTangent and an outTangent, slopes in value per time).
import type { CurvePoint, Easing } from './schema';

/** Packed curve: [time, value, inTangent, outTangent] per point, sorted by time. */
export type PackedCurve = Float64Array;
const STRIDE = 4;

export function packCurve(points: readonly CurvePoint[]): PackedCurve {
  const sorted = [...points].sort((a, b) => a.time - b.time);
  const packed = new Float64Array(sorted.length * STRIDE);
  for (let i = 0, w = 0; i < sorted.length; i++, w += STRIDE) {
    const point = sorted[i]!;
    packed[w] = point.time;
    packed[w + 1] = point.value;
    packed[w + 2] = point.inTangent;
    packed[w + 3] = point.outTangent;
  }
  return packed;
}

/** What sampleCurve reads (`local`) and writes: the value there and, when asked, the slope. */
export interface CurveSample {
  local: number;
  progress: number;
  progressRate: number;
}

/**
 * The curve's value at `out.local` (its end values held outside its time range) and, with
 * `withSlope`, its slope d value / d t there (0 outside the range, where the ends are held).
 * Allocation-free: numbers travel in `out`, since a double passed to or returned from a call the
 * engine does not inline is boxed, an allocation per call.
 */
export function sampleCurve(curve: PackedCurve, out: CurveSample, withSlope: boolean): void {
  sampleCurveIn(curve, 0, curve.length, out, withSlope);
}

/** sampleCurve on the packed curve at data[begin … end) (compile packs a scene's curves in a row). */
export function sampleCurveIn(data: Float64Array, begin: number, end: number, out: CurveSample, withSlope: boolean): void {
  const t = out.local;
  const first = begin, last = end - STRIDE;
  if (t <= data[first]! || t >= data[last]!) {
    out.progress = t <= data[first]! ? data[first + 1]! : data[last + 1]!;
    // At an end point itself the curve is still defined one-sidedly: its slope is the end tangent.
    out.progressRate = !withSlope ? 0 : t === data[first]! ? data[first + 3]! : t === data[last]! ? data[last + 2]! : 0;
    return;
  }
  // The segment [a, b] holding t, indices stepped by the stride (no division on the way).
  let a = first;
  while (a < last - STRIDE && t >= data[a + STRIDE]!) a += STRIDE;
  const b = a + STRIDE;
  const t0 = data[a]!;
  const dt = data[b]! - t0;
  if (dt <= 0) {
    out.progress = data[b + 1]!;
    out.progressRate = 0;
    return;
  }
  const p0 = data[a + 1]!, m0 = data[a + 3]!, p1 = data[b + 1]!, m1 = data[b + 2]!;
  const s = (t - t0) / dt;
  const rise = p1 - p0;
  if (overshoots(rise, m0 * dt, m1 * dt)) {
    sampleMonotoneSegment(s, p0, rise, dt, (m0 * dt) / rise, (m1 * dt) / rise, out, withSlope);
    return;
  }
  const s2 = s * s;
  const s3 = s2 * s;
  out.progress = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * dt * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * dt * m1;
  // The Hermite basis differentiated, d/dt = (1/dt) d/ds.
  out.progressRate = withSlope ? ((6 * s2 - 6 * s) * (p0 - p1)) / dt + (3 * s2 - 4 * s + 1) * m0 + (3 * s2 - 2 * s) * m1 : 0;
}

/**
 * Whether a segment rising by `rise` (either way) with end tangents k0, k1 (in value per segment)
 * that both go the way it rises leaves its end values: a Hermite segment does once a tangent passes
 * three times its secant (Fritsch & Carlson 1980). Easing's Start and End Speed reach 10.
 */
function overshoots(rise: number, k0: number, k1: number): boolean {
  if (rise > 0) return k0 >= 0 && k1 >= 0 && (k0 > 3 * rise || k1 > 3 * rise);
  if (rise < 0) return k0 <= 0 && k1 <= 0 && (k0 < 3 * rise || k1 < 3 * rise);
  return false;
}

/** The unit Hermite segment from 0 to 1 with end slopes m0 and m1, at s ∈ [0, 1]. */
const unitHermite = (s: number, m0: number, m1: number) => s * s * (3 - 2 * s) + s * (1 - s) * ((1 - s) * m0 - s * m1);
/** Its slope. */
const unitHermiteSlope = (s: number, m0: number, m1: number) => 6 * s * (1 - s) + (1 - s) * (1 - 3 * s) * m0 + s * (3 * s - 2) * m1;

/** Past this many secants a tangent is held: the warps below stay monotone up to it. */
const MAX_SECANTS = 12;

/**
 * A segment whose end slopes α, β (in secants) would overshoot, drawn monotone with those end
 * slopes: the Hermite with slopes clipped to 3 (monotone) after two warps that each multiply one
 * end's slope back up — unit Hermites with slopes (r, 1) and (1, r), monotone for r ≤ 4. Below 3
 * the warps are the identity, so the curve is continuous in α and β; high speeds mean a fast start
 * or a fast finish, never running past the end.
 */
function sampleMonotoneSegment(s: number, p0: number, rise: number, dt: number, alpha: number, beta: number, out: CurveSample, withSlope: boolean): void {
  const a = Math.min(alpha, MAX_SECANTS), b = Math.min(beta, MAX_SECANTS);
  const a3 = Math.min(a, 3), b3 = Math.min(b, 3);
  const r0 = a3 > 0 ? a / a3 : 1, r1 = b3 > 0 ? b / b3 : 1;
  const u1 = unitHermite(s, r0, 1);
  const u2 = unitHermite(u1, 1, r1);
  out.progress = p0 + rise * unitHermite(u2, a3, b3);
  out.progressRate = withSlope ? (rise * unitHermiteSlope(u2, a3, b3) * unitHermiteSlope(u1, 1, r1) * unitHermiteSlope(s, r0, 1)) / dt : 0;
}

const scratch: CurveSample = { local: 0.5, progress: 0.5, progressRate: 0.5 };

/** The curve's value at `t`, holding the end values outside its time range. */
export function evaluateCurve(curve: PackedCurve, t: number): number {
  scratch.local = t;
  sampleCurve(curve, scratch, false);
  return scratch.progress;
}

/**
 * The curve's values at `samples` + 1 even steps of [0, 1], for drawing it, and their range
 * widened to keep 0 and 1 in view (a curve drawn in the graph may leave them).
 */
export function sampleCurveValues(points: readonly CurvePoint[], samples: number): { values: number[]; low: number; high: number } {
  const packed = packCurve(points);
  const values = Array.from({ length: samples + 1 }, (_, i) => evaluateCurve(packed, i / samples));
  return { values, low: Math.min(0, ...values), high: Math.max(1, ...values) };
}

/** Slope d value / d t at `t` (0 outside the curve's range; the end tangent at an end point). */
export function curveSlope(curve: PackedCurve, t: number): number {
  scratch.local = t;
  sampleCurve(curve, scratch, true);
  return scratch.progressRate;
}

/**
 * paper §4.2.3 and §5.2: Easing sets the start point's outTangent and the end point's inTangent.
 * Slow-in eases the start (Start Speed 0) and exposes End Speed; Slow-out eases the end and
 * exposes Start Speed; None exposes both; Slow-in & Slow-out eases both (Figure 5a).
 */
export function easingTangents(easing: Easing): { start: number; end: number } {
  switch (easing.mode) {
    case 'slowInSlowOut':
    case 'physical':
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

/**
 * paper §5.2 staging, Figure 6: the curve's smoothed copy ("setting all point tangents to 0") at
 * `out.local`: its value into `out.progress` and its slope d value / d t into `out.progressRate`.
 * The copy is never built: a Hermite segment whose tangents are 0 is p0 + (p1 − p0)(3s² − 2s³),
 * so its slope is 6s(1 − s)(p1 − p0) / Δt. Ends held and 0 slope outside the range, as the copy's
 * end tangents are 0 too. Allocation-free.
 */
export function sampleSmoothedCurve(curve: PackedCurve, out: CurveSample): void {
  const t = out.local;
  const count = curve.length / STRIDE;
  const lastIndex = (count - 1) * STRIDE;
  out.progressRate = 0;
  if (t <= curve[0]! || t >= curve[lastIndex]!) {
    out.progress = t <= curve[0]! ? curve[1]! : curve[lastIndex + 1]!;
    return;
  }
  let k = 0;
  while (k < count - 2 && t >= curve[(k + 1) * STRIDE]!) k++;
  const a = k * STRIDE;
  const b = a + STRIDE;
  const dt = curve[b]! - curve[a]!;
  const rise = curve[b + 1]! - curve[a + 1]!;
  if (dt <= 0) {
    out.progress = curve[b + 1]!;
    return;
  }
  const s = (t - curve[a]!) / dt;
  out.progress = curve[a + 1]! + rise * s * s * (3 - 2 * s);
  out.progressRate = (6 * s * (1 - s) * rise) / dt;
}
