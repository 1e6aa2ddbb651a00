import { useRef } from 'react';
import { useStoreSubscription } from '../hooks/useStoreSubscription';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';

export function formatTime(seconds: number, fps: number): string {
  return `${seconds.toFixed(2)} s · frame ${Math.round(seconds * fps)}`;
}

/** The time as seconds and frames; written by subscription, so playback re-renders nothing. */
export function TimeReadout() {
  const output = useRef<HTMLOutputElement>(null);
  useStoreSubscription(() => {
    const { settings } = useScene.getState().doc;
    if (output.current) output.current.textContent = `${formatTime(usePlayback.getState().time, settings.fps)} / ${settings.duration.toFixed(2)} s`;
  }, [usePlayback, useScene]);
  return <output ref={output} className="time-readout" aria-label="Current time" />;
}
