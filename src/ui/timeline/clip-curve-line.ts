// paper §9 (participant P1): the timeline clip draws its Animation curve as a thin line inside it,
// so timing and curve are read together. The line is an SVG path in a 0–100 × 0–1 box stretched
// over the clip; as a string it changes only when the clip's curve does, so a curve edit
// re-renders only the clips it changes.
import { sampleCurveValues } from '../../engine/curve';
import { clipCurve } from '../../engine/evaluate';
import type { Clip, CurvePoint, SceneDoc, Track } from '../../engine/schema';

const SAMPLES = 40;

/**
 * Lines by curve and direction: every mounted clip's line is asked for again after each edit (its
 * selector runs on every change of the scene), and most clips of a track share one curve, so a
 * scene at the clip limit samples a few curves, not a few hundred.
 */
const lines = new Map<string, string>();
const MAX_LINES = 4096;

export function clipCurveLine(doc: SceneDoc, track: Track, clip: Clip): string {
  const curve = clipCurve(doc, track, clip);
  let key = clip.direction;
  for (const point of curve) key += `|${point.time},${point.value},${point.inTangent},${point.outTangent}`;
  let line = lines.get(key);
  if (line === undefined) {
    if (lines.size >= MAX_LINES) lines.clear();
    line = sampledLine(curve, clip.direction);
    lines.set(key, line);
  }
  return line;
}

function sampledLine(curve: readonly CurvePoint[], direction: Clip['direction']): string {
  const { values, low, high } = sampleCurveValues(curve, SAMPLES);
  // Scene time runs left to right; a Reverse clip plays its curve from the end (paper §4.2.1).
  const at = (i: number) => values[direction === 'reverse' ? SAMPLES - i : i]!;
  const span = high - low || 1;
  let d = '';
  for (let i = 0; i <= SAMPLES; i++) d += `${i === 0 ? 'M' : 'L'}${((i / SAMPLES) * 100).toFixed(1)} ${((high - at(i)) / span).toFixed(3)}`;
  return d;
}
