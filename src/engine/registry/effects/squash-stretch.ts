// paper §4.2.3 and §5.2, Figures 2g–h and 5c: squash and stretch. A Scale Action node scales the
// object in a volume-preserving way: the Scale Axis by ScaleFactor, the other two by
// 1/√ScaleFactor, where ScaleFactor is the clip's Animation curve at its local time:
// - a stretch clip's curve runs (0, 1) → (1, Stretch Factor);
// - a squash clip's runs (0, Stretch Factor of the preceding stretch clip) → (0.5, Squash Factor)
//   → (1, Stretch Factor of the following stretch clip), 1 where there is none.
// A squash clip that overlaps a motion path clip of the same object (or group) pauses it: the
// motion path's curve gets a flat segment over the overlap (adjacent squash clips make one
// pause), and Bounce Off Speed sets the inTangent at the pause's start and the outTangent at its
// end (the blue handles of Figure 5c).
import { z } from 'zod/mini';
import { easingTangents, packCurve, evaluateCurve } from '../../curve';
import type { Clip, CurvePoint, Track } from '../../schema';
import { CENTERS, vec3 } from '../../schema-parts';
import { CENTER_OPTIONS, isFreeform } from '../options';
import { defineEffect, type CurveInput, type CurveSite } from '../types';

const params = z.object({
  squashOrStretch: z._default(z.enum(['squash', 'stretch']), 'squash'),
  scaleAxis: z._default(z.enum(['X', 'Y', 'Z']), 'Y'),
  scaleCenter: z._default(z.enum(CENTERS), 'bottomCenter'),
  scaleCenterPoint: z._default(vec3, [0, 0, 0]),
  stretchFactor: z._default(z.number().check(z.minimum(0.1), z.maximum(5)), 1.3),
  squashFactor: z._default(z.number().check(z.minimum(0.1), z.maximum(5)), 0.6),
  bounceOffSpeed: z._default(z.number().check(z.minimum(0), z.maximum(10)), 1.5),
});
type SquashParams = z.infer<typeof params>;

const isSquash = (clip: Clip) => clip.params.squashOrStretch !== 'stretch';
const stretchFactorOf = (clip: Clip | undefined) =>
  clip && clip.params.squashOrStretch === 'stretch' && typeof clip.params.stretchFactor === 'number' ? clip.params.stretchFactor : null;

/**
 * paper §5.2: "the Stretch Factor of the preceding stretch clip … This ensures smooth transitions":
 * the ScaleFactor a stretch clip has where it meets a squash, in scene time. A stretch runs from 1
 * to its factor, so Stretch » ends at its factor and starts at 1, and Stretch « the other way round.
 */
function stretchAt(clip: Clip | undefined, edge: 'start' | 'end'): number {
  const factor = stretchFactorOf(clip);
  if (factor === null) return 1;
  const reversed = clip!.direction === 'reverse';
  return (edge === 'end') !== reversed ? factor : 1;
}

/** paper §5.2: the ScaleFactor curve of a stretch or squash clip, with its ends eased by Easing. */
export function squashCurve({ clip, siblings, index }: CurveInput): CurvePoint[] {
  const p = clip.params as SquashParams;
  const { start, end } = easingTangents(clip.easing);
  if (!isSquash(clip)) {
    const rise = p.stretchFactor - 1;
    return [
      { time: 0, value: 1, inTangent: 0, outTangent: start * rise },
      { time: 1, value: p.stretchFactor, inTangent: end * rise, outTangent: 0 },
    ];
  }
  // Where the neighbours are in scene time; a Reverse squash runs its curve from its end.
  const previous = stretchAt(siblings[index - 1], 'end');
  const next = stretchAt(siblings[index + 1], 'start');
  const [before, after] = clip.direction === 'reverse' ? [next, previous] : [previous, next];
  return [
    { time: 0, value: before, inTangent: 0, outTangent: (start * (p.squashFactor - before)) / 0.5 },
    { time: 0.5, value: p.squashFactor, inTangent: 0, outTangent: 0 },
    { time: 1, value: after, inTangent: (end * (after - p.squashFactor)) / 0.5, outTangent: 0 },
  ];
}

interface Pause {
  start: number;
  end: number;
  /** Bounce Off Speed of the first and of the last squash clip of the run. */
  speedIn: number;
  speedOut: number;
}

const TOUCH = 1e-6;

/** The squash clips of one target, in scene time, adjacent ones merged into one pause. */
export function pausesOf(squashes: readonly Clip[]): Pause[] {
  const sorted = squashes.filter(isSquash).sort((a, b) => a.start - b.start);
  const pauses: Pause[] = [];
  for (const clip of sorted) {
    const speed = (clip.params as SquashParams).bounceOffSpeed;
    const last = pauses[pauses.length - 1];
    if (last && clip.start <= last.end + TOUCH) {
      last.end = Math.max(last.end, clip.start + clip.duration);
      last.speedOut = speed;
    } else {
      pauses.push({ start: clip.start, end: clip.start + clip.duration, speedIn: speed, speedOut: speed });
    }
  }
  return pauses;
}

/**
 * The motion path curve `points` (sorted) with flat segments over `pauses`, given in the clip's
 * local time (sorted, disjoint). Each pause holds the progress the curve had at the pause's
 * middle (at its start or end when it touches the clip's), so an impact stays where the path
 * put it; Bounce Off Speed scales the slope into and out of the pause, relative to the average
 * slope of the segment before and after it.
 */
export function insertPauses(points: readonly CurvePoint[], pauses: readonly Pause[]): CurvePoint[] {
  if (pauses.length === 0) return [...points];
  const original = packCurve(points);
  const first = points[0]!.time, last = points[points.length - 1]!.time;
  const out: CurvePoint[] = [];
  let k = 0;
  for (const pause of pauses) {
    while (k < points.length && points[k]!.time < pause.start - TOUCH) out.push({ ...points[k++]! });
    while (k < points.length && points[k]!.time <= pause.end + TOUCH) k++;
    const at = pause.start <= first + TOUCH ? first : pause.end >= last - TOUCH ? last : (pause.start + pause.end) / 2;
    const value = evaluateCurve(original, at);
    const previous = out[out.length - 1];
    const startSlope = previous ? (pause.speedIn * (value - previous.value)) / Math.max(pause.start - previous.time, TOUCH) : 0;
    out.push({ time: Math.max(first, pause.start), value, inTangent: startSlope, outTangent: 0 });
    out.push({ time: Math.min(last, pause.end), value, inTangent: 0, outTangent: 0 });
    (out[out.length - 1] as { speedOut?: number }).speedOut = pause.speedOut;
  }
  while (k < points.length) out.push({ ...points[k++]! });
  // The slope out of each pause, now that the point after it is known.
  for (let i = 0; i < out.length; i++) {
    const point = out[i] as CurvePoint & { speedOut?: number };
    if (point.speedOut === undefined) continue;
    const next = out[i + 1];
    point.outTangent = next ? (point.speedOut * (next.value - point.value)) / Math.max(next.time - point.time, TOUCH) : 0;
    delete point.speedOut;
  }
  return out;
}

/** A scene-time interval as local time of a clip (flipped for Reverse), or null outside it. */
function toLocal(clip: Clip, start: number, end: number): { start: number; end: number } | null {
  const a = Math.max(start, clip.start), b = Math.min(end, clip.start + clip.duration);
  if (b - a < TOUCH) return null;
  const u = (t: number) => (t - clip.start) / clip.duration;
  return clip.direction === 'reverse' ? { start: 1 - u(b), end: 1 - u(a) } : { start: u(a), end: u(b) };
}

const targetKey = (target: Track['target']) => `${target.kind}:${target.id}`;

/** The index of the first of `pauses` (sorted, disjoint, so their ends sorted too) that ends after `time`. */
function firstEndingAfter(pauses: readonly Pause[], time: number): number {
  let low = 0, high = pauses.length;
  while (low < high) {
    const middle = (low + high) >> 1;
    if (pauses[middle]!.end - TOUCH <= time) low = middle + 1;
    else high = middle;
  }
  return low;
}

/**
 * Each target's squash pauses are found once, and each motion path clip looks up the few that
 * overlap it: linear in clips (a ball with 2,000 bounces compiles as fast as 2,000 Scale clips).
 */
function addPauses(mine: readonly CurveSite[], all: readonly CurveSite[]): void {
  const squashesByTarget = new Map<string, Clip[]>();
  for (const site of mine) {
    const key = targetKey(site.track.target);
    const list = squashesByTarget.get(key);
    if (list) list.push(site.clip);
    else squashesByTarget.set(key, [site.clip]);
  }
  const pausesByTarget = new Map([...squashesByTarget].map(([key, clips]) => [key, pausesOf(clips)]));
  for (const site of all) {
    if (site.action !== 'motionPath') continue;
    const pauses = pausesByTarget.get(targetKey(site.track.target));
    if (!pauses?.length) continue;
    const end = site.clip.start + site.clip.duration;
    // In a Reverse clip the curve runs against scene time: into the pause is out of it.
    const reverse = site.clip.direction === 'reverse';
    const local: Pause[] = [];
    for (let k = firstEndingAfter(pauses, site.clip.start); k < pauses.length && pauses[k]!.start < end; k++) {
      const pause = pauses[k]!;
      const span = toLocal(site.clip, pause.start, pause.end);
      if (span) local.push({ ...span, speedIn: reverse ? pause.speedOut : pause.speedIn, speedOut: reverse ? pause.speedIn : pause.speedOut });
    }
    if (reverse) local.reverse();
    if (local.length) site.points = insertPauses(site.points, local);
  }
}

export const squashStretchEffect = defineEffect({
  type: 'squashStretch',
  label: 'Squash & Stretch',
  description: 'Stretches it as it moves, squashes it on impact, keeping its volume.',
  icon: 'M3 15 h14 M5 15 C 5 9, 15 9, 15 15 M8 7 C 8 2, 12 2, 12 7',
  color: '#c2543a',
  action: 'scale',
  params,
  clipName: (p) => (p.squashOrStretch === 'stretch' ? 'Stretch' : 'Squash'),
  fields: [
    { key: 'squashOrStretch', label: 'Squash or Stretch', kind: 'select', options: [{ value: 'squash', label: 'Squash' }, { value: 'stretch', label: 'Stretch' }] },
    { key: 'scaleAxis', label: 'Scale Axis', kind: 'select', options: [{ value: 'X', label: 'X' }, { value: 'Y', label: 'Y' }, { value: 'Z', label: 'Z' }] },
    { key: 'scaleCenter', label: 'Scale Center', kind: 'select', options: CENTER_OPTIONS },
    { key: 'scaleCenterPoint', label: 'Center Point', kind: 'vec3', when: isFreeform('scaleCenter') },
    { key: 'stretchFactor', label: 'Stretch Factor', kind: 'slider', step: 0.01, unit: '×', when: (p) => p.squashOrStretch === 'stretch' },
    { key: 'squashFactor', label: 'Squash Factor', kind: 'slider', step: 0.01, unit: '×', when: (p) => p.squashOrStretch !== 'stretch' },
    { key: 'bounceOffSpeed', label: 'Bounce Off Speed', kind: 'slider', step: 0.05, unit: '×', when: (p) => p.squashOrStretch !== 'stretch' },
  ],
  help:
    'Volume is kept: the other two axes scale by 1/√ of the Scale Axis. A squash clip starts and ends at the Stretch Factor of the stretch clips beside it on its track, and pauses the motion path clips of the same object it overlaps; Bounce Off Speed sets how fast the object comes into and out of the pause (1 = the speed of the path around it). Factors below 0.05 are held at 0.05 so the mesh never turns inside out.',
  curve: squashCurve,
  // The Scale node, volume-preserving along the Scale Axis, reads the curve's value as ScaleFactor.
  actionParams: (p) => ({ startScale: [0, 0, 0], endScale: [1, 1, 1], scaleCenter: p.scaleCenter, scaleCenterPoint: p.scaleCenterPoint, preserveVolume: p.scaleAxis }),
  rewriteCurves: addPauses,
});
