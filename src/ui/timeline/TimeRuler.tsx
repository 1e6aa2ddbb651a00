import { useRef, type KeyboardEvent, type PointerEvent } from 'react';
import { useStoreSubscription } from '../hooks/useStoreSubscription';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { formatTime } from './TimeReadout';
import { HEADER_WIDTH, timeAtClientX } from './geometry';
import type { TimeWindow } from './time-window';

interface Props {
  zoom: number;
  duration: number;
  fps: number;
  /** How many seconds the timeline shows (past the end, to the last clip and a little more). */
  shownSeconds: number;
  /** The time the timeline draws: ticks outside it are left out. */
  timeWindow: TimeWindow;
}

/** Seconds between labelled ticks, so labels stay about 60 px apart or more. */
function tickStep(zoom: number): number {
  return [0.1, 0.25, 0.5, 1, 2, 5, 10, 30, 60].find((step) => step * zoom >= 60) ?? 120;
}

/**
 * The ruler: click or drag to scrub (to whole frames); as a slider it takes the arrow keys
 * (a frame), Page Up/Down (a second), Home and End.
 */
export function TimeRuler({ zoom, duration, fps, shownSeconds, timeWindow }: Props) {
  const ruler = useRef<HTMLDivElement>(null);
  const scrubbing = useRef(false);

  useStoreSubscription(() => {
    const { time } = usePlayback.getState();
    ruler.current?.setAttribute('aria-valuenow', time.toFixed(3));
    ruler.current?.setAttribute('aria-valuetext', formatTime(time, useScene.getState().doc.settings.fps));
  }, [usePlayback]);

  const seek = (clientX: number) => {
    const lane = ruler.current!.getBoundingClientRect().left + HEADER_WIDTH;
    const time = Math.min(timeAtClientX(clientX, lane, zoom), duration);
    usePlayback.getState().setTime(Math.round(time * fps) / fps);
  };
  const onPointerDown = (event: PointerEvent<HTMLDivElement>) => {
    if (event.button !== 0) return;
    scrubbing.current = true;
    event.currentTarget.setPointerCapture(event.pointerId);
    usePlayback.getState().setPlaying(false);
    seek(event.clientX);
  };
  const onKeyDown = (event: KeyboardEvent<HTMLDivElement>) => {
    const { time, setTime } = usePlayback.getState();
    const frame = 1 / fps;
    const moves: Record<string, number> = { ArrowLeft: time - frame, ArrowRight: time + frame, PageDown: time - 1, PageUp: time + 1, Home: 0, End: duration };
    const next = moves[event.key];
    if (next === undefined) return;
    event.preventDefault();
    event.stopPropagation();
    setTime(Math.min(duration, Math.max(0, Math.round(next * fps) / fps)));
  };

  const step = tickStep(zoom);
  const ticks = [];
  const last = Math.min(shownSeconds, timeWindow.end);
  for (let i = Math.floor(timeWindow.start / step); i * step <= last + 1e-9; i++) ticks.push(Number((i * step).toFixed(3)));
  return (
    <div
      ref={ruler}
      className="ruler"
      role="slider"
      tabIndex={0}
      aria-label="Time"
      aria-valuemin={0}
      aria-valuemax={duration}
      onPointerDown={onPointerDown}
      onPointerMove={(event) => scrubbing.current && seek(event.clientX)}
      onPointerUp={() => (scrubbing.current = false)}
      onKeyDown={onKeyDown}
    >
      <div className="ruler-corner" />
      {ticks.map((t) => (
        <span key={t} className={`tick${t > duration ? ' past-end' : ''}`} style={{ left: HEADER_WIDTH + t * zoom }}>
          {Number.isInteger(t) ? `${t}s` : t.toFixed(2).replace(/0$/, '')}
        </span>
      ))}
      <div className="ruler-after-end" style={{ left: HEADER_WIDTH + duration * zoom }} aria-hidden="true" />
      <div className="scene-end" style={{ left: HEADER_WIDTH + duration * zoom }} title={`End of the scene (${Number(duration.toFixed(3))} s)`} />
    </div>
  );
}
