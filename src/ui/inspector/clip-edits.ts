// Inspector edits, built on the store's pure edits. Each applies to every clip the inspector edits
// (the active clip and the selected clips of its kind) in one step; the same edit works on the
// live document (apply) and on a gesture's base (preview).
import { patchClipsEasing, setClipsParam, setClipsTiming } from '../../store/multi-clip-edits';
import { useScene } from '../../store/scene-store';

export const OVERLAP_MESSAGE = 'That would overlap another clip on this track';

const subject = (count: number) => (count > 1 ? ` of ${count} clips` : '');

export function applyParam(clipIds: readonly string[], key: string, label: string, value: unknown | ((old: unknown) => unknown)): void {
  useScene.getState().apply((doc) => setClipsParam(doc, clipIds, key, value), `change ${label}${subject(clipIds.length)}`);
}

export { patchClipsEasing, setClipsParam };

/** Applies a typed start or duration to every edited clip; returns the refusal message when one would overlap. */
export function applyTiming(clipIds: readonly string[], timing: { start?: number; duration?: number }): string | null {
  let refused = false;
  const label = `change ${timing.start !== undefined ? 'start' : 'duration'}${subject(clipIds.length)}`;
  useScene.getState().apply((doc) => {
    const next = setClipsTiming(doc, clipIds, timing);
    refused = next === doc;
    return next;
  }, label);
  return refused ? OVERLAP_MESSAGE : null;
}
