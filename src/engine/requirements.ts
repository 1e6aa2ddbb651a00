// What a clip needs from the rest of the scene to do anything, so the timeline and inspector can
// say so instead of letting it be a silent no-op.
import { resolveTrackCluster, runningCluster } from './cluster';
import { needsMotionPath } from './registry';
import type { Clip, SceneDoc, Track } from './schema';

/** Why the clip has no effect, or null. paper §5.2: arc and staging read the motion path's clip. */
export function clipInactiveReason(doc: SceneDoc, track: Track, clip: Clip): string | null {
  const resolution = resolveTrackCluster(doc, track);
  if (!resolution.ok) return `Its node graph's cluster is incomplete: ${resolution.problem}.`;
  if (!needsMotionPath(track.stylization, resolution.cluster.action)) return null;
  const overlapped = doc.tracks.some(
    (other) =>
      !other.muted &&
      other.target.kind === track.target.kind &&
      other.target.id === track.target.id &&
      runningCluster(doc, other)?.action === 'motionPath' &&
      other.clips.some((c) => c.start < clip.start + clip.duration && c.start + c.duration > clip.start),
  );
  return overlapped ? null : `No motion path clip of ${track.target.kind === 'group' ? 'this group' : 'this object'} runs during this clip, so it has nothing to follow.`;
}
