// Playback state: the playhead and whether it runs. Per-frame consumers (viewport, readouts)
// subscribe to it directly instead of re-rendering React trees.
import { create } from 'zustand';

export interface PlaybackState {
  time: number;
  playing: boolean;
  loop: boolean;
  setTime(time: number): void;
  setPlaying(playing: boolean): void;
  setLoop(loop: boolean): void;
  toggle(): void;
}

export const usePlayback = create<PlaybackState>()((set, get) => ({
  time: 0,
  playing: false,
  loop: true,
  setTime(time) {
    set({ time: Number.isFinite(time) ? Math.max(0, time) : 0 });
  },
  setPlaying(playing) {
    set({ playing });
  },
  setLoop(loop) {
    set({ loop });
  },
  toggle() {
    set({ playing: !get().playing });
  },
}));

/** Advances the playhead by `delta` seconds of wall time within a scene of `duration` seconds. */
export function advancePlayhead(delta: number, duration: number): void {
  const { time, loop, playing, setTime, setPlaying } = usePlayback.getState();
  if (!playing) return;
  let next = time + delta;
  if (next >= duration) {
    if (loop) next %= duration;
    else {
      next = duration;
      setPlaying(false);
    }
  }
  setTime(next);
}
