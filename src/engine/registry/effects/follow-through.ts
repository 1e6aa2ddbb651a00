// paper §4.2.3 and §5.2, Figure 3b: follow through. A Bend Deformation node whose amount also
// scales with the object's current speed (from the motion context: zero when it is stationary),
// bending from Bend Center (default Bottom Center, "where the object touches the ground") against
// the motion, so the top lags behind. Speed is normalised by the object's size (bend.ts
// speedAmount), so a Bend Factor means the same on a small and a large object. The clip's curve
// is an envelope: it fades the effect in over its first tenth and out over its last (the ends
// eased by Easing), so the object is at rest after the clip.
import { z } from 'zod/mini';
import { easingTangents } from '../../curve';
import { BEND_FIELDS, bendParams } from '../actions/bend';
import { defineEffect, type CurveInput } from '../types';

const FADE = 0.1;

const params = z.extend(z.omit(bendParams, { bySpeed: true, againstMotion: true }), {
  bendCenter: z._default(bendParams.shape.bendCenter, 'bottomCenter'),
  bendFactor: z._default(bendParams.shape.bendFactor, 0.8),
  againstMotion: z._default(z.boolean(), true),
});

export function envelopeCurve({ clip }: CurveInput) {
  const { start, end } = easingTangents(clip.easing);
  return [
    { time: 0, value: 0, inTangent: 0, outTangent: start / FADE },
    { time: FADE, value: 1, inTangent: 0, outTangent: 0 },
    { time: 1 - FADE, value: 1, inTangent: 0, outTangent: 0 },
    { time: 1, value: 0, inTangent: end / FADE, outTangent: 0 },
  ];
}

export const followThroughEffect = defineEffect({
  type: 'followThrough',
  label: 'Follow Through',
  description: 'Its top lags behind as it moves, more the faster it goes.',
  icon: 'M10 18 C 10 12, 8 7, 3 4 M14 18 C 14 12, 12 7, 7 4 M13 3 h5',
  color: '#3a9bb0',
  action: 'bend',
  params,
  fields: [
    BEND_FIELDS[0],
    BEND_FIELDS[1],
    { key: 'againstMotion', label: 'Bend Against the Motion', kind: 'checkbox' },
    { ...BEND_FIELDS[2], when: (p) => p.againstMotion !== true },
    { ...BEND_FIELDS[3], when: (p) => p.againstMotion !== true && p.bendDirection === 'freeform' },
    BEND_FIELDS[4],
  ],
  help: 'The bend follows the object’s speed: none at rest, half the Bend Factor at one object length per second, never more than the full factor. Against the motion, the far end trails the way the object moves, and only motion across the object’s length counts: moving straight along it (a duck going straight up) does not bend it. Like every bend, it never bends tighter than the object’s thickness allows: past that, more speed bends it no further.',
  curve: envelopeCurve,
  actionParams: (p) => ({ ...p, bySpeed: true }),
});
