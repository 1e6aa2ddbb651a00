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

/**
 * Clip timings packed for the per-frame search: [start, duration, reverse (1 or 0)] per clip, a
 * track's clips in a row sorted by start (compile packs every track of a scene into one). In V8
 * a double in an object's field is a heap number of its own, a load away and wherever the heap
 * put it; here a frame reads the timings unboxed and in order.
 */
export type PackedTimings = Float64Array;
export const TIMING_STRIDE = 3;

export function packTimings(clips: readonly ClipTiming[]): PackedTimings {
  const packed = new Float64Array(clips.length * TIMING_STRIDE);
  clips.forEach((clip, i) => packed.set([clip.start, clip.duration, clip.reverse ? 1 : 0], i * TIMING_STRIDE));
  return packed;
}

/** One track's clips within packed timings: `count` clips from clip `first`. */
export interface ScheduleCursor {
  first: number;
  count: number;
  /** Index of the clip found last time, within the track; a search starts from it. */
  index: number;
}

export interface ScheduleSample {
  /** Index of the clip within its track. */
  clip: number;
  /** Local time in [0, 1], already flipped for Reverse clips (paper §4.2.1). */
  local: number;
  /** d local / dt: ±1 / duration inside the clip, 0 while its end is held. */
  localRate: number;
}

/**
 * Finds the clip governing `t` among a track's clips (sorted by start, not overlapping) and
 * writes it to `out`. Returns false when the track contributes nothing at `t`. Allocation-free.
 */
export function sampleSchedule(timings: PackedTimings, t: number, cursor: ScheduleCursor, out: ScheduleSample, hold: HoldPolicy): boolean {
  const count = cursor.count;
  const base = cursor.first * TIMING_STRIDE;
  if (count === 0 || t < timings[base]!) return false;
  let i = cursor.index < count ? cursor.index : count - 1;
  // Walk to the last clip starting at or before t.
  while (i > 0 && timings[base + i * TIMING_STRIDE]! > t) i--;
  while (i < count - 1 && timings[base + (i + 1) * TIMING_STRIDE]! <= t) i++;
  cursor.index = i;
  const at = base + i * TIMING_STRIDE;
  const start = timings[at]!, duration = timings[at + 1]!;
  const reverse = timings[at + 2] === 1;
  let local: number;
  let rate: number;
  if (t < start + duration) {
    local = (t - start) / duration;
    rate = 1 / duration;
  } else {
    if (hold.after === 'rest' && t > start + duration) return false;
    local = 1;
    rate = 0;
  }
  out.clip = i;
  out.local = reverse ? 1 - local : local;
  out.localRate = reverse && rate !== 0 ? -rate : rate;
  return true;
}
