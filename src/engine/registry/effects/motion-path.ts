import { easedCurve } from './basic';
import { defineEffect, type CurveInput } from '../types';
import { physicalCurve } from '../../physical-timing';
import { z } from 'zod/mini';

/** Easing as for any clip, or Physical: the path's hops timed by gravity (physical-timing.ts). */
function motionPathCurve(input: CurveInput) {
  if (input.clip.easing.mode !== 'physical') return easedCurve(input);
  const path = input.pathOf(input.clip.params.pathId);
  return (path && physicalCurve(path)) ?? easedCurve(input);
}

export const motionPathEffect = defineEffect({
  type: 'motionPath',
  label: 'Motion Path',
  description: 'Moves the object along a 3D spline.',
  icon: 'M2 16 C 6 2, 10 2, 12 10 S 17 16, 18 4',
  color: '#3b82c4',
  action: 'motionPath',
  params: z.object({}),
  fields: [],
  curve: motionPathCurve,
  curveFromNode: true,
});
