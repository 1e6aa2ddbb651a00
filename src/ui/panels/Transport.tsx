import { useEffect } from 'react';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';

export function formatTime(seconds: number, fps: number): string {
  return `${seconds.toFixed(2)} s · frame ${Math.round(seconds * fps)}`;
}

/** Play/pause, the time readout and the scrub slider (the full timeline is its own panel). */
export function Transport() {
  const time = usePlayback((state) => state.time);
  const playing = usePlayback((state) => state.playing);
  const { fps, duration } = useScene((state) => state.doc.settings);

  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      const target = event.target as HTMLElement | null;
      if (target?.closest('input, textarea, select, [contenteditable="true"]') && (target as HTMLInputElement).type !== 'range') return;
      if (event.code === 'Space') {
        event.preventDefault();
        usePlayback.getState().toggle();
      }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);

  return (
    <footer className="transport">
      <button type="button" onClick={() => usePlayback.getState().toggle()} aria-label={playing ? 'Pause' : 'Play'}>
        {playing ? '❚❚' : '▶'}
      </button>
      <output className="time-readout" aria-label="Current time">
        {formatTime(time, fps)} / {duration.toFixed(2)} s
      </output>
      <input
        type="range"
        aria-label="Time"
        min={0}
        max={duration}
        step={1 / fps}
        value={Math.min(time, duration)}
        onChange={(event) => usePlayback.getState().setTime(Number(event.currentTarget.value))}
      />
    </footer>
  );
}
