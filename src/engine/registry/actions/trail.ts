// paper §5.1.3 Motion Trail: "updates the Direction vector of a custom motion trail shader ... to
// draw the trail in the opposite direction of the object's movement". The shader itself
// (src/shaders/trail.glsl.ts) shrinks the mesh slightly and extrudes it along Direction with Perlin
// noise; this node gives it the direction, the length and the look, in the pose.
//
// paper §5.2: the trail's length is Staging Factor × the slope at t of the smoothed copy (every
// tangent 0) of the motion path clip's Animation curve; t is the motion path's own local time, as
// staging's Animation node takes its input from the motion path's (Figure 6). The slope is d
// progress / d local time, so it is 1 on average over a clip whatever the clip's length; we
// measure the trail in object lengths (the largest side of the object's box, in the world), so a
// factor means the same on a small and a large object. The clip's own curve fades it in and out.
import { z } from 'zod/mini';
import { boxSize } from '../../ffd';
import { sampleSmoothedCurve, type CurveSample } from '../../curve';
import { TRAIL_TEXTURES, type TrailAppearance } from '../../pose';
import { hexColor } from '../../schema-parts';
import { defineAction } from '../types';

export const trailParams = z.object({
  stagingFactor: z._default(z.number().check(z.minimum(0), z.maximum(10)), 1),
  trailColor: z._default(hexColor, '#ff6a3d'),
  trailTransparency: z._default(z.number().check(z.minimum(0), z.maximum(1)), 0.45),
  trailTexture: z._default(z.enum(TRAIL_TEXTURES), 'none'),
});

const TEXTURE_LABELS: Record<(typeof TRAIL_TEXTURES)[number], string> = { none: 'None', streaks: 'Streaks', dots: 'Dots', smoke: 'Smoke' };

interface PreparedTrail {
  factor: number;
  appearance: TrailAppearance;
  /** The sides of the object's box (model units), xyz. */
  size: Float64Array;
}

const smoothed: CurveSample = { local: 0.5, progress: 0.5, progressRate: 0.5 };
const MIN_SPEED = 1e-9;

export const trailAction = defineAction({
  type: 'trail',
  label: 'Motion Trail',
  phase: 'shader',
  hold: { after: 'rest' },
  params: trailParams,
  fields: [
    { key: 'stagingFactor', label: 'Staging Factor', kind: 'slider', step: 0.05, unit: '×' },
    { key: 'trailColor', label: 'Trail Color', kind: 'color' },
    { key: 'trailTransparency', label: 'Trail Transparency', kind: 'slider', step: 0.01 },
    { key: 'trailTexture', label: 'Trail Texture', kind: 'select', options: TRAIL_TEXTURES.map((value) => ({ value, label: TEXTURE_LABELS[value] })) },
  ],
  help: 'Needs a motion path clip of the same object over it. The trail is Staging Factor × the slope of the motion path’s curve smoothed (all tangents 0) long, in object lengths: it grows and shrinks with the motion and vanishes at its pauses.',
  prepare: (p, target): PreparedTrail => ({
    factor: p.stagingFactor,
    appearance: { color: p.trailColor, opacity: 1 - p.trailTransparency, texture: p.trailTexture },
    size: Float64Array.of(boxSize(target.box, 0), boxSize(target.box, 1), boxSize(target.box, 2)),
  }),
  apply(prepared, sample, frame) {
    const motion = frame.motion;
    if (!motion.curve || sample.progress === 0) return;
    smoothed.local = motion.local;
    sampleSmoothedCurve(motion.curve, smoothed);
    const slope = Math.abs(smoothed.progressRate);
    if (slope === 0) return;
    const trail = frame.pose.trail;
    // Opposite to the motion: against the velocity (a Reverse clip runs against the tangent);
    // where the curve is flat for an instant, against the tangent, as the motion path set it.
    // Field by field: three's length and multiplyScalar pass doubles across calls (engine/unboxed.ts).
    const v = motion.velocity, d = trail.direction;
    const speed = Math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (speed > MIN_SPEED) {
      d.x = -v.x / speed;
      d.y = -v.y / speed;
      d.z = -v.z / speed;
    } else if (d.x === 0 && d.y === 0 && d.z === 0) return; // a path of one point: no motion to trail
    // In object lengths: the largest side of its box in the world (times its own scale).
    const size = prepared.size, scale = frame.baseScale;
    const length = Math.max(size[0]! * Math.abs(scale.x), size[1]! * Math.abs(scale.y), size[2]! * Math.abs(scale.z));
    trail.length = sample.progress * prepared.factor * slope * length;
    trail.appearance = prepared.appearance;
  },
});
