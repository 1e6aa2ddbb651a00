// paper §5.1.1: the Animation node's curve editor. Drag a point or a tangent handle; press on the
// plot away from the points to add one there (and drag it on), right-click an interior point to
// remove it. A preset's
// end points stay at (0, 0) and (1, 1) and their tangents follow the clip's Easing (drawn, not
// dragged); a custom curve's are free in value. A drag previews live and is one undo step.
// By keyboard (issue 24): each point it may move is a tab stop; ← / → move it in time, ↑ / ↓ in
// value, by 0.01 (Shift: 0.1), Delete removes an interior one; each key is one undo step.
import { memo, useMemo, useRef, type PointerEvent } from 'react';
import { sampleCurveValues } from '../../engine/curve';
import type { CurvePoint } from '../../engine/schema';
import { addCurvePoint, moveCurvePoint, removeCurvePoint, setCurveTangent, type CurveRules } from '../../store/curve-edits';
import { ownGraph, setAnimationCurve } from '../../store/graph-edits';
import { useScene } from '../../store/scene-store';

const WIDTH = 190;
const HEIGHT = 116;
const PAD = { left: 10, right: 10, top: 10, bottom: 10 };
const INNER_W = WIDTH - PAD.left - PAD.right;
const INNER_H = HEIGHT - PAD.top - PAD.bottom;
const SAMPLES = 64;
const HANDLE_PX = 24;

interface Range {
  low: number;
  high: number;
}

/** The plot's value range: the sampled curve's, with 0 and 1, padded. */
function paddedRange({ low, high }: Range): Range {
  const pad = (high - low) * 0.08;
  return { low: low - pad, high: high + pad };
}

const sx = (t: number) => PAD.left + t * INNER_W;
const sy = (v: number, r: Range) => PAD.top + ((r.high - v) / (r.high - r.low)) * INNER_H;

/** A tangent handle's end, HANDLE_PX from its point along the slope as drawn. */
function handleEnd(p: CurvePoint, slope: number, side: 1 | -1, r: Range): [number, number] {
  const dx = INNER_W;
  const dy = (-slope * INNER_H) / (r.high - r.low);
  const length = Math.hypot(dx, dy);
  return [sx(p.time) + (side * HANDLE_PX * dx) / length, sy(p.value, r) + (side * HANDLE_PX * dy) / length];
}

type Grab = { kind: 'point'; index: number } | { kind: 'tangent'; index: number; side: 'in' | 'out' };

interface Props {
  trackId: string;
  nodeId: string;
  points: readonly CurvePoint[];
  shown: readonly CurvePoint[];
  editable: boolean;
  rules: CurveRules;
}

export const CurveEditor = memo(function CurveEditor({ trackId, nodeId, points, shown, editable, rules }: Props) {
  const svg = useRef<SVGSVGElement>(null);
  const drag = useRef<{ grab: Grab; range: Range; base: readonly CurvePoint[] } | null>(null);
  const { range, d } = useMemo(() => {
    const sampled = sampleCurveValues(shown, SAMPLES);
    const r = paddedRange(sampled);
    const path = sampled.values.map((v, i) => `${i === 0 ? 'M' : 'L'}${sx(i / SAMPLES).toFixed(2)} ${sy(v, r).toFixed(2)}`).join('');
    return { range: r, d: path };
  }, [shown]);

  /** The pointer in the plot's data coordinates (time, value), under the flow's zoom. */
  const dataAt = (event: PointerEvent | React.MouseEvent, r: Range): [number, number] => {
    const rect = svg.current!.getBoundingClientRect();
    const x = ((event.clientX - rect.left) * WIDTH) / rect.width;
    const y = ((event.clientY - rect.top) * HEIGHT) / rect.height;
    return [(x - PAD.left) / INNER_W, r.high - ((y - PAD.top) / INNER_H) * (r.high - r.low)];
  };
  const commit = (next: CurvePoint[]) => useScene.getState().preview((doc) => setAnimationCurve(doc, trackId, nodeId, next));
  // A preset track gets its own graph once, as the drag starts, not at every pointer move: the
  // tracks then stay as they are through the drag, and only what draws the curve re-renders.
  const beginDrag = (label: string) => useScene.getState().beginGesture(label, (doc) => ownGraph(doc, trackId)?.doc ?? doc);

  const onGrab = (grab: Grab) => (event: PointerEvent<SVGElement>) => {
    if (!editable || event.button !== 0) return;
    event.stopPropagation();
    svg.current!.setPointerCapture(event.pointerId);
    drag.current = { grab, range, base: points };
    beginDrag(grab.kind === 'point' ? 'move curve point' : 'change curve tangent');
  };
  const onPointerMove = (event: PointerEvent<SVGSVGElement>) => {
    const state = drag.current;
    if (!state) return;
    const [t, v] = dataAt(event, state.range);
    const { grab, base } = state;
    if (grab.kind === 'point') return commit(moveCurvePoint(base, grab.index, t, v, rules));
    const p = base[grab.index]!;
    const dt = grab.side === 'out' ? Math.max(1e-3, t - p.time) : Math.min(-1e-3, t - p.time);
    commit(setCurveTangent(base, grab.index, grab.side, (v - p.value) / dt, event.altKey));
  };
  const onPointerUp = () => {
    if (!drag.current) return;
    drag.current = null;
    useScene.getState().commitGesture();
  };
  /** A press on the plot away from the points adds a point at that time, on the curve, and drags it (one undo step). */
  const onPlotPointerDown = (event: PointerEvent<SVGSVGElement>) => {
    if (!editable || event.button !== 0 || (event.target as Element).closest('[data-point], [data-tangent]')) return;
    event.stopPropagation();
    const [t, v] = dataAt(event, range);
    const { points: added, index } = addCurvePoint(points, t);
    if (index < 0) return;
    svg.current!.setPointerCapture(event.pointerId);
    beginDrag('add curve point');
    drag.current = { grab: { kind: 'point', index }, range, base: added };
    commit(moveCurvePoint(added, index, t, v, rules));
  };
  const removePoint = (index: number) => (event: React.MouseEvent) => {
    event.preventDefault();
    event.stopPropagation();
    if (editable && index > 0 && index < points.length - 1) useScene.getState().apply((doc) => setAnimationCurve(doc, trackId, nodeId, removeCurvePoint(points, index)), 'remove curve point');
  };

  /** Arrow keys move a focused point by 0.01 (Shift: 0.1); Delete removes an interior one. */
  const onPointKey = (index: number) => (event: React.KeyboardEvent<SVGCircleElement>) => {
    if (!editable) return;
    const step = event.shiftKey ? 0.1 : 0.01;
    const point = points[index];
    if (!point) return;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
    const move = moves[event.key];
    let next: CurvePoint[] | null = null;
    if (move) next = moveCurvePoint(points, index, point.time + move[0], point.value + move[1], rules);
    else if ((event.key === 'Delete' || event.key === 'Backspace') && index > 0 && index < points.length - 1) next = removeCurvePoint(points, index);
    if (!next) return;
    // The node graph's own arrow keys move nodes: this point's are the point's.
    event.preventDefault();
    event.stopPropagation();
    const edited = next;
    useScene.getState().apply((doc) => setAnimationCurve(ownGraph(doc, trackId)?.doc ?? doc, trackId, nodeId, edited), move ? 'move curve point' : 'remove curve point');
  };

  const last = shown.length - 1;
  return (
    <svg
      ref={svg}
      className={`curve-editor nodrag nopan${editable ? ' editable' : ''}`}
      width={WIDTH}
      height={HEIGHT}
      viewBox={`0 0 ${WIDTH} ${HEIGHT}`}
      role="img"
      aria-label="Animation curve editor"
      onPointerMove={onPointerMove}
      onPointerUp={onPointerUp}
      onPointerCancel={onPointerUp}
      onPointerDown={onPlotPointerDown}
    >
      <rect className="curve-frame" x={PAD.left} y={PAD.top} width={INNER_W} height={INNER_H} />
      <line className="curve-grid" x1={PAD.left} x2={PAD.left + INNER_W} y1={sy(0, range)} y2={sy(0, range)} />
      <line className="curve-grid" x1={PAD.left} x2={PAD.left + INNER_W} y1={sy(1, range)} y2={sy(1, range)} />
      <path className="curve-line" d={d} data-testid="node-curve-path" />
      {editable &&
        shown.map((p, i) => {
          const held = rules.holdEnds && (i === 0 || i === last);
          const sides: ('in' | 'out')[] = held ? [] : i === 0 ? ['out'] : i === last ? ['in'] : ['in', 'out'];
          return (
            <g key={i}>
              {sides.map((side) => {
                const [x, y] = handleEnd(p, side === 'in' ? p.inTangent : p.outTangent, side === 'in' ? -1 : 1, range);
                return (
                  <g key={side}>
                    <line className="tangent-line" x1={sx(p.time)} y1={sy(p.value, range)} x2={x} y2={y} />
                    <circle className="tangent-handle" cx={x} cy={y} r={4} data-tangent={`${i}-${side}`} onPointerDown={onGrab({ kind: 'tangent', index: i, side })} />
                  </g>
                );
              })}
              <circle
                className={`curve-point${held ? ' held' : ''}`}
                cx={sx(p.time)}
                cy={sy(p.value, range)}
                r={5}
                data-point={i}
                tabIndex={held ? undefined : 0}
                role={held ? undefined : 'button'}
                aria-label={held ? undefined : `Curve point ${i + 1} of ${shown.length}: time ${p.time.toFixed(2)}, value ${p.value.toFixed(2)}`}
                onKeyDown={held ? undefined : onPointKey(i)}
                onPointerDown={held ? undefined : onGrab({ kind: 'point', index: i })}
                onContextMenu={removePoint(i)}
              >
                <title>{held ? 'End point (held for presets)' : i === 0 || i === last ? 'End point: drag up or down' : 'Drag to move; right-click to remove'}</title>
              </circle>
            </g>
          );
        })}
    </svg>
  );
});
