// Scene-wide commands of the top bar and the Scene menu.
import { usePlayback } from '../../store/playback';
import { emptyScene } from '../../store/scene-edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';

/** A new, empty scene with a floor; the scene it replaces stays in Recent scenes, and Undo brings it back. */
export function newScene(): void {
  useScene.getState().open({ doc: emptyScene(), label: 'new scene' });
  useUi.getState().selectObject(null);
  usePlayback.getState().setPlaying(false);
  usePlayback.getState().setTime(0);
}
