// paper §4.2.3 Arc ("deforming the object along its motion path") and §5.2: the Arc Deformation
// node, its time taken from the motion path's Animation node (Figure 6). The clip's own curve is
// an envelope that fades the deformation in and out.
import { z } from 'zod/mini';
import { defineEffect } from '../types';
import { envelopeCurve } from './follow-through';

export const arcEffect = defineEffect({
  type: 'arc',
  label: 'Arc',
  description: 'Curves its body along the path it follows.',
  icon: 'M2 14 C 6 4, 14 4, 18 14 M5 15 C 8 9, 12 9, 15 15',
  color: '#5b8f2d',
  action: 'arc',
  params: z.object({}),
  fields: [],
  needsMotionPath: true,
  curve: envelopeCurve,
});
