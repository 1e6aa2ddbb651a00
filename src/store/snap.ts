// Timeline snapping: a time snaps to the nearest candidate (clip edges, the playhead, event
// markers) within a threshold, else to the nearest whole frame.
import type { SceneDoc } from '../engine/schema';

export interface SnapResult {
  time: number;
  /** The candidate snapped to, or null when only rounded to a frame. */
  target: number | null;
}

export function snapTime(time: number, candidates: readonly number[], threshold: number, fps: number): SnapResult {
  let best: number | null = null;
  for (const candidate of candidates) {
    if (Math.abs(candidate - time) <= threshold && (best === null || Math.abs(candidate - time) < Math.abs(best - time))) best = candidate;
  }
  if (best !== null) return { time: best, target: best };
  return { time: Math.round(time * fps) / fps, target: null };
}

/**
 * Snaps a moving span [start, start + duration): whichever of its edges lands nearer a candidate
 * wins; returns the snapped start.
 */
export function snapSpan(start: number, duration: number, candidates: readonly number[], threshold: number, fps: number): SnapResult {
  const head = snapTime(start, candidates, threshold, fps);
  const tail = snapTime(start + duration, candidates, threshold, fps);
  if (tail.target !== null && (head.target === null || Math.abs(tail.time - (start + duration)) < Math.abs(head.time - start))) {
    return { time: tail.time - duration, target: tail.target };
  }
  return head;
}

/** Edges of every clip not in `exclude`, plus the playhead and event marker times. */
export function snapCandidates(doc: SceneDoc, exclude: ReadonlySet<string>, playhead: number, markers: readonly number[] = []): number[] {
  const edges = doc.tracks.flatMap((t) => t.clips.filter((c) => !exclude.has(c.id)).flatMap((c) => [c.start, c.start + c.duration]));
  return [0, ...edges, playhead, ...markers];
}
