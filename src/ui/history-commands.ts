// Undo and Redo as the user runs them (buttons, keys): each says what it undid or redid.
import { useScene } from '../store/scene-store';
import { useToast } from './panels/toast';

export function undoStep(): void {
  const label = useScene.getState().undo();
  if (label) useToast.getState().show(`Undo: ${label}`, { seconds: 3 });
}

export function redoStep(): void {
  const label = useScene.getState().redo();
  if (label) useToast.getState().show(`Redo: ${label}`, { seconds: 3 });
}
