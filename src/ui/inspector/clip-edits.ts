// Inspector edits, built on the store's pure edits. Each reads the clip from the document it is
// given, so the same edit works on the live document (apply) and on a gesture's base (preview).
import type { ClipParams, Easing, SceneDoc } from '../../engine/schema';
import { findClip, setClipEasing, setClipParams, setClipTiming } from '../../store/edits';
import { useScene } from '../../store/scene-store';

export const OVERLAP_MESSAGE = 'That would overlap another clip on this track';

export function patchParams(doc: SceneDoc, clipId: string, patch: Partial<ClipParams>): SceneDoc {
  const found = findClip(doc, clipId);
  return found ? setClipParams(doc, clipId, { ...found.clip.params, ...patch } as ClipParams) : doc;
}

export function patchEasing(doc: SceneDoc, clipId: string, patch: Partial<Easing>): SceneDoc {
  const found = findClip(doc, clipId);
  return found ? setClipEasing(doc, clipId, { ...found.clip.easing, ...patch }) : doc;
}

export function applyParams(clipId: string, patch: Partial<ClipParams>): void {
  useScene.getState().apply((doc) => patchParams(doc, clipId, patch));
}

/** Applies a typed start or duration; returns the refusal message when it would overlap. */
export function applyTiming(clipId: string, timing: { start?: number; duration?: number }): string | null {
  let refused = false;
  useScene.getState().apply((doc) => {
    const found = findClip(doc, clipId);
    if (!found) return doc;
    const next = setClipTiming(doc, clipId, timing.start ?? found.clip.start, timing.duration ?? found.clip.duration);
    refused = next === doc;
    return next;
  });
  return refused ? OVERLAP_MESSAGE : null;
}
