// paper §4.2.3 and §5.2, Figures 3e and 8d: anticipation, "pulling on a spring, holding it there
// for a bit before releasing it". By default a Bend Deformation node bends the object backwards
// (a stationary follow through); its Action can be switched to Scale (a crouch before a jump:
// squashed down about its bottom, wider as it gets lower, so its volume is kept) or Rotate (a
// wind-up before a turn). Whatever the Action, the curve pulls back
// over the first three quarters of the clip (eased by the clip's Easing), holds, and releases at
// the end, so the motion that follows starts from rest.
import { z } from 'zod/mini';
import { easingTangents } from '../../curve';
import { defineEffect, type CurveInput } from '../types';

/** Where the pull ends and the release starts, in the clip's local time. */
export const PULL_END = 0.75;
export const RELEASE_START = 0.9;

export function anticipationCurve({ clip }: CurveInput) {
  const { start, end } = easingTangents(clip.easing);
  return [
    { time: 0, value: 0, inTangent: 0, outTangent: start / PULL_END },
    { time: PULL_END, value: 1, inTangent: end / PULL_END, outTangent: 0 },
    { time: RELEASE_START, value: 1, inTangent: 0, outTangent: 0 },
    { time: 1, value: 0, inTangent: 0, outTangent: 0 },
  ];
}

export const anticipationEffect = defineEffect({
  type: 'anticipation',
  label: 'Anticipation',
  description: 'Pulls back, holds, then lets go, before a move.',
  icon: 'M4 17 C 4 11, 2 7, 5 3 M9 17 C 9 12, 8 8, 10 4 M13 10 h5 M15.5 7.5 l2.5 2.5 l-2.5 2.5',
  color: '#7a5bd1',
  action: 'bend',
  actions: ['bend', 'scale', 'rotate'],
  params: z.object({}),
  // 1.15 × 0.75 × 1.15 ≈ 0.99: the crouch keeps the volume.
  defaults: { bendCenter: 'bottomCenter', bendDirection: '-X', bendFactor: 0.35, endScale: [1.15, 0.75, 1.15], scaleCenter: 'bottomCenter', endRotation: [0, -30, 0] },
  fields: [],
  help: 'Pulls back over the first three quarters of the clip, holds, and releases at its end. Put it just before the move it prepares. Its bend never bends tighter than the object’s thickness allows: past that, a larger Bend Factor pulls it back no further.',
  curve: anticipationCurve,
});
