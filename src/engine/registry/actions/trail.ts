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
import { z } from 'zod';
import { boxSize, type LatticeBox } from '../../ffd';
import { sampleSmoothedCurve, type CurveSample } from '../../curve';
import { TRAIL_TEXTURES, type TrailAppearance } from '../../pose';
import { hexColor } from '../../schema-parts';
import { defineAction, type ObjectFrame } from '../types';

export const trailParams = z.object({
  stagingFactor: z.number().min(0).max(10).default(1),
  trailColor: hexColor.default('#ff6a3d'),
  trailTransparency: z.number().min(0).max(1).default(0.45),
  trailTexture: z.enum(TRAIL_TEXTURES).default('none'),
});

const TEXTURE_LABELS: Record<(typeof TRAIL_TEXTURES)[number], string> = { none: 'None', streaks: 'Streaks', dots: 'Dots', smoke: 'Smoke' };

interface PreparedTrail {
  factor: number;
  appearance: TrailAppearance;
  box: LatticeBox;
}

const smoothed: CurveSample = { local: 0.5, progress: 0.5, progressRate: 0.5 };
const MIN_SPEED = 1e-9;

/** The object's length in the world: its box's largest side, times its own scale. */
export function objectLength(box: LatticeBox, frame: Pick<ObjectFrame, 'baseScale'>): number {
  const s = frame.baseScale;
  return Math.max(boxSize(box, 0) * Math.abs(s.x), boxSize(box, 1) * Math.abs(s.y), boxSize(box, 2) * Math.abs(s.z));
}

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
    box: target.box,
  }),
  apply(prepared, sample, frame) {
    const motion = frame.motion;
    if (!motion.curve || sample.progress === 0) return;
    smoothed.local = motion.local;
    sampleSmoothedCurve(motion.curve, smoothed);
    const slope = Math.abs(smoothed.progressRate);
    if (slope === 0) return;
    const trail = frame.pose.trail;
    trail.length = sample.progress * prepared.factor * slope * objectLength(prepared.box, frame);
    // Opposite to the motion: against the velocity (a Reverse clip runs against the tangent).
    const v = motion.velocity;
    const speed = v.length();
    if (speed > MIN_SPEED) trail.direction.copy(v).multiplyScalar(-1 / speed);
    trail.appearance = prepared.appearance;
  },
});
