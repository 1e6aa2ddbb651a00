// paper §4.2.2 and §5.2: the basic manipulations (Motion path, Scale, Rotate, Bend) "use their
// corresponding Action nodes" as they are, with the Animation curve eased by the clip's Easing.
import { z } from 'zod/mini';
import { easedCurvePoints } from '../../curve';
import { defineEffect, type CurveInput } from '../types';

/** paper §5.2 Slow-in and slow-out: the preset curve with its end tangents set by the clip's Easing. */
export const easedCurve = ({ points, clip }: CurveInput) => easedCurvePoints(points, clip.easing);

export function basicEffect(type: string, label: string, description: string, icon: string, color: string) {
  return defineEffect({ type, label, description, icon, color, action: type, params: z.object({}), fields: [], curve: easedCurve, curveFromNode: true });
}
