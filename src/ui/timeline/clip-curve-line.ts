// paper §9 (participant P1): the timeline clip draws its Animation curve as a thin line inside it,
// so timing and curve are read together. The line is an SVG path in a 0–100 × 0–1 box stretched
// over the clip; as a string it changes only when the clip's curve does, so a curve edit
// re-renders only the clips it changes.
import { sampleCurveValues } from '../../engine/curve';
import { clipCurve } from '../../engine/evaluate';
import type { Clip, SceneDoc, Track } from '../../engine/schema';

const SAMPLES = 40;

export function clipCurveLine(doc: SceneDoc, track: Track, clip: Clip): string {
  const { values, low, high } = sampleCurveValues(clipCurve(doc, track, clip), SAMPLES);
  // Scene time runs left to right; a Reverse clip plays its curve from the end (paper §4.2.1).
  const at = (i: number) => values[clip.direction === 'reverse' ? SAMPLES - i : i]!;
  const span = high - low || 1;
  let d = '';
  for (let i = 0; i <= SAMPLES; i++) d += `${i === 0 ? 'M' : 'L'}${((i / SAMPLES) * 100).toFixed(1)} ${((high - at(i)) / span).toFixed(3)}`;
  return d;
}
