// Clips past the scene's end do not play. When an edit leaves one there (a drop, a move, a trim,
// a paste, an opened file), say so and offer to extend the scene to the last clip's end.
import { lastClipEnd, setSceneDuration } from '../../store/scene-edits';
import { useScene, type SceneState } from '../../store/scene-store';
import { useToast } from '../panels/toast';

const EPSILON = 1e-6;

/** The last clip's end rounded up to a whole frame. */
export function extendedDuration(end: number, fps: number): number {
  return Math.ceil(end * fps - EPSILON) / fps;
}

export function extendSceneToClips(): void {
  useScene.getState().apply((doc) => setSceneDuration(doc, Number(extendedDuration(lastClipEnd(doc), doc.settings.fps).toFixed(6))), 'extend scene');
}

function offerWhenPastEnd(state: SceneState, previous: SceneState): void {
  // Only a new step (not undo or redo, not a gesture still running) makes the offer; a gesture's
  // commit adds the step without changing the document, which its previews already did.
  if (state.gestureBase || state.future.length > 0) return;
  const step = state.past[state.past.length - 1];
  if (!step || step === previous.past[previous.past.length - 1]) return;
  const end = lastClipEnd(state.doc);
  const { duration, fps } = state.doc.settings;
  if (end <= duration + EPSILON) return;
  // Already past the end before this step, and no further: said before.
  const before = lastClipEnd(step.doc);
  if (before > step.doc.settings.duration + EPSILON && end <= before + EPSILON) return;
  const to = Number(extendedDuration(end, fps).toFixed(2));
  useToast.getState().show(`A clip runs past the scene’s end (${Number(duration.toFixed(2))} s) and will not play there.`, {
    tone: 'warning',
    seconds: 10,
    action: { label: `Extend scene to ${to} s`, run: extendSceneToClips },
  });
}

export function watchSceneEnd(): () => void {
  return useScene.subscribe(offerWhenPastEnd);
}
