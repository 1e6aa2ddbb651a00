// The clip schedule of one track: which clip is active at time t and its local time.
// A track holds its value outside its clips (before the first, between two, after the last), so
// nothing jumps. Like Theatre.js' trackValueAtTime, it remembers the interval t fell in last time.

export interface ClipTiming {
  start: number;
  duration: number;
  reverse: boolean;
}

export interface ScheduleCursor {
  /** Index of the clip found last time; a search starts from it. */
  index: number;
}

export interface ScheduleSample {
  clip: number;
  /** Local time in [0, 1], already flipped for Reverse clips (paper §4.2.1). */
  local: number;
}

/**
 * Finds the clip governing `t` among clips sorted by start and not overlapping. Writes into `out`
 * and returns false only when the track has no clips. Allocation-free.
 */
export function sampleSchedule(clips: readonly ClipTiming[], t: number, cursor: ScheduleCursor, out: ScheduleSample): boolean {
  const count = clips.length;
  if (count === 0) return false;
  let i = cursor.index < count ? cursor.index : count - 1;
  // Walk to the last clip starting at or before t (or the first clip when t precedes all).
  while (i > 0 && clips[i]!.start > t) i--;
  while (i < count - 1 && clips[i + 1]!.start <= t) i++;
  cursor.index = i;
  const clip = clips[i]!;
  let local: number;
  if (t <= clip.start) local = 0; // before the first clip: hold its start
  else if (t >= clip.start + clip.duration) local = 1; // after a clip: hold its end
  else local = (t - clip.start) / clip.duration;
  out.clip = i;
  out.local = clip.reverse ? 1 - local : local;
  return true;
}
