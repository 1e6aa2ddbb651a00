// paper §4.2.1, Figure 5: the Animation Curve, progress over a clip's local time, sampled from
// the same packed curve the engine evaluates.
import { useMemo } from 'react';
import { DEFAULT_CURVE, sampleCurveValues } from '../../engine/curve';
import { clipCurve } from '../../engine/evaluate';
import type { Clip, CurvePoint } from '../../engine/schema';
import { findClip } from '../../store/edits';
import { useSceneValue } from '../hooks/useSceneValue';

const WIDTH = 220;
const HEIGHT = 120;
const PAD = { left: 22, right: 8, top: 8, bottom: 18 };
const SAMPLES = 96;

export function curvePath(points: readonly CurvePoint[]): { d: string; low: number; high: number } {
  const { values, low, high } = sampleCurveValues(points, SAMPLES);
  const x = (t: number) => PAD.left + t * (WIDTH - PAD.left - PAD.right);
  const y = (v: number) => PAD.top + ((high - v) / (high - low)) * (HEIGHT - PAD.top - PAD.bottom);
  const d = values.map((v, i) => `${i === 0 ? 'M' : 'L'}${x(i / SAMPLES).toFixed(2)} ${y(v).toFixed(2)}`).join(' ');
  return { d, low, high };
}

export function CurvePlot({ points, direction }: { points: readonly CurvePoint[]; direction: Clip['direction'] }) {
  const { d, low, high } = useMemo(() => curvePath(points), [points]);
  const reverse = direction === 'reverse';
  const innerW = WIDTH - PAD.left - PAD.right;
  const innerH = HEIGHT - PAD.top - PAD.bottom;
  const y = (v: number) => PAD.top + ((high - v) / (high - low)) * innerH;
  const arrowY = HEIGHT - 5;
  return (
    <figure className="curve-plot">
      <svg width={WIDTH} height={HEIGHT} viewBox={`0 0 ${WIDTH} ${HEIGHT}`} role="img" data-direction={direction}>
        <title>Progress over local time</title>
        <rect className="curve-frame" x={PAD.left} y={PAD.top} width={innerW} height={innerH} />
        <line className="curve-grid" x1={PAD.left} x2={PAD.left + innerW} y1={y(1)} y2={y(1)} />
        <line className="curve-grid" x1={PAD.left} x2={PAD.left + innerW} y1={y(0)} y2={y(0)} />
        <text className="curve-tick" x={PAD.left - 4} y={y(1) + 3} textAnchor="end">1</text>
        <text className="curve-tick" x={PAD.left - 4} y={y(0) + 3} textAnchor="end">0</text>
        <path className="curve-line" d={d} data-testid="curve-path" />
        {/* The direction local time runs in: reverse plays the curve from its end back to its start. */}
        <line className="curve-arrow" x1={PAD.left + 30} x2={PAD.left + innerW - 30} y1={arrowY} y2={arrowY} />
        <path
          className="curve-arrowhead"
          d={reverse ? `M${PAD.left + 30} ${arrowY} l6 -3.5 v7 z` : `M${PAD.left + innerW - 30} ${arrowY} l-6 -3.5 v7 z`}
        />
      </svg>
      <figcaption>
        Progress over local time · {reverse ? 'plays in reverse «' : 'plays forward »'}
      </figcaption>
    </figure>
  );
}

/**
 * A clip's Animation curve as it runs (engine clipCurve: its graph's curve, Easing, pauses from
 * squash clips), following the document by itself: a curve drag in the node graph re-renders the
 * plot, not the inspector around it.
 */
export function ClipCurvePlot({ clipId, direction }: { clipId: string; direction: Clip['direction'] }) {
  const points = useSceneValue((doc) => {
    const found = findClip(doc, clipId);
    return found ? clipCurve(doc, found.track, found.clip) : DEFAULT_CURVE;
  });
  return <CurvePlot points={points} direction={direction} />;
}
