// A focused clip edited from the keyboard (issue 24): ← / → move it by a frame (Shift: a second),
// Alt + ← / → trim its start by a frame, Alt + Shift + ← / → its end. The same rules as the mouse
// (no overlap, nothing before 0, at least a frame long); each edit is one document, with what to
// say about it.
import type { SceneDoc } from '../engine/schema';
import { findClip, moveClips, trimClip } from './edits';

export type ClipKey = 'ArrowLeft' | 'ArrowRight';

export interface ClipKeyResult {
  doc: SceneDoc;
  /** What happened, for the status line (read out by screen readers). */
  message: string;
  /** The undo step's name. */
  label: string;
}

const seconds = (t: number) => `${(Math.round(t * 1000) / 1000).toFixed(2)} s`;

export function clipKeyEdit(doc: SceneDoc, clipId: string, key: ClipKey, modifiers: { shift: boolean; alt: boolean }, name: string): ClipKeyResult | null {
  const found = findClip(doc, clipId);
  if (!found) return null;
  const { clip } = found;
  const frame = 1 / doc.settings.fps;
  const sign = key === 'ArrowLeft' ? -1 : 1;
  if (modifiers.alt) {
    const edge = modifiers.shift ? 'end' : 'start';
    const at = edge === 'start' ? clip.start + sign * frame : clip.start + clip.duration + sign * frame;
    const next = trimClip(doc, clipId, edge, Math.round(at * doc.settings.fps) / doc.settings.fps);
    if (next === doc) return { doc, label: 'trim clip', message: `${name} cannot be trimmed further that way (a clip keeps a frame, and never overlaps another).` };
    const trimmed = findClip(next, clipId)!.clip;
    return { doc: next, label: 'trim clip', message: edge === 'start' ? `${name} starts at ${seconds(trimmed.start)}.` : `${name} ends at ${seconds(trimmed.start + trimmed.duration)}.` };
  }
  const step = modifiers.shift ? 1 : frame;
  // To whole frames, as a drag lands.
  const target = Math.max(0, Math.round((clip.start + sign * step) * doc.settings.fps) / doc.settings.fps);
  const next = target === clip.start ? doc : moveClips(doc, [clipId], target - clip.start);
  if (next === doc) return { doc, label: 'move clip', message: clip.start === 0 && sign < 0 ? `${name} already starts at 0 s.` : `${name} cannot move there: clips in one track can’t overlap.` };
  return { doc: next, label: 'move clip', message: `${name} moved to ${seconds(target)}.` };
}
