// paper §4.2.3 Staging ("a motion trail behind the object to draw the viewer's attention", Figure
// 3d) and §5.2: the Motion Trail node, its length from the smoothed copy of the motion path's
// Animation curve at the motion path's time (Figure 6; see actions/trail.ts). The clip's own
// curve is an envelope that fades the trail in and out at the clip's ends.
import { z } from 'zod/mini';
import { defineEffect } from '../types';
import { envelopeCurve } from './follow-through';

export const stagingEffect = defineEffect({
  type: 'staging',
  label: 'Staging',
  description: 'Leaves a trail behind it as it moves, to draw the eye.',
  icon: 'M11 10 m-4 0 a4 4 0 1 0 8 0 a4 4 0 1 0 -8 0 M7 8 H1 M7 10 H2 M7 12 H1',
  color: '#d2691e',
  action: 'trail',
  params: z.object({}),
  fields: [],
  needsMotionPath: true,
  curve: envelopeCurve,
});
