// The clip schedule of one track: which clip governs time t and its local time. Like Theatre.js'
// trackValueAtTime, it remembers the interval t fell in last time.
//
// Hold policy (each Action declares its own, registry/types.ts): before the first clip a track
// contributes nothing; inside a clip it plays it; after a clip, until the next one starts, it
// holds that clip's end state ('hold') or contributes nothing ('rest').
import type { HoldPolicy } from './registry/types';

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
  /** d local / dt: ±1 / duration inside the clip, 0 while its end is held. */
  localRate: number;
}

/**
 * Finds the clip governing `t` among clips sorted by start and not overlapping, and writes it to
 * `out`. Returns false when the track contributes nothing at `t`. Allocation-free.
 */
export function sampleSchedule(clips: readonly ClipTiming[], t: number, cursor: ScheduleCursor, out: ScheduleSample, hold: HoldPolicy): boolean {
  const count = clips.length;
  if (count === 0 || t < clips[0]!.start) return false;
  let i = cursor.index < count ? cursor.index : count - 1;
  // Walk to the last clip starting at or before t.
  while (i > 0 && clips[i]!.start > t) i--;
  while (i < count - 1 && clips[i + 1]!.start <= t) i++;
  cursor.index = i;
  const clip = clips[i]!;
  const end = clip.start + clip.duration;
  let local: number;
  let rate: number;
  if (t < end) {
    local = (t - clip.start) / clip.duration;
    rate = 1 / clip.duration;
  } else {
    if (hold.after === 'rest' && t > end) return false;
    local = 1;
    rate = 0;
  }
  out.clip = i;
  out.local = clip.reverse ? 1 - local : local;
  out.localRate = clip.reverse && rate !== 0 ? -rate : rate;
  return true;
}
