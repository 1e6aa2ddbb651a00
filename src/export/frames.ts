// Which frames an export draws: frame n of a range is the scene at t = start + n / fps, never a
// wall-clock sample, so a slow machine makes a slower export and never a different one.
export interface FrameRange {
  /** Seconds into the scene. */
  start: number;
  end: number;
  fps: number;
}

/** Frames that fill the range, each 1 / fps long (a 4 s scene at 30 fps is 120 frames, 0 to 3.967 s). */
export function frameCount(range: FrameRange): number {
  return Math.max(1, Math.round((range.end - range.start) * range.fps));
}

export function frameTime(range: FrameRange, n: number): number {
  return range.start + n / range.fps;
}

/**
 * GIF delays are whole hundredths of a second: each frame's delay (ms, a multiple of 10) is the
 * step between rounded frame edges, so a 15 fps GIF runs 70, 60, 70 ms … and never drifts.
 */
export function gifDelayMs(n: number, fps: number): number {
  return (Math.round(((n + 1) * 100) / fps) - Math.round((n * 100) / fps)) * 10;
}

export interface ExportProgress {
  done: number;
  total: number;
  elapsedMs: number;
}

/** "about 12 s left", from the frames done so far (null until there is a rate to go by). */
export function timeLeft(progress: ExportProgress): string | null {
  if (progress.done < 2 || progress.done >= progress.total) return null;
  const seconds = ((progress.total - progress.done) * progress.elapsedMs) / progress.done / 1000;
  if (seconds < 1) return 'under a second left';
  return seconds < 90 ? `about ${Math.ceil(seconds)} s left` : `about ${Math.ceil(seconds / 60)} min left`;
}

/** Lets the page paint and take a click (Cancel) between frames. */
export function yieldToPage(): Promise<void> {
  const scheduler = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  if (scheduler?.yield) return scheduler.yield();
  return new Promise((resolve) => setTimeout(resolve, 0));
}

export class ExportCancelled extends Error {
  constructor() {
    super('Export cancelled');
    this.name = 'ExportCancelled';
  }
}
