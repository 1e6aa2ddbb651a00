import { useEffect } from 'react';
import { usePlayback } from '../../store/playback';
import { useUi } from '../../store/ui-store';
import {
  copySelectedClips, deleteSelection, duplicateSelection, fitScene, jumpToEnd, jumpToStart, pasteClipsAtPlayhead, stepFrames, toggleSelectedHidden,
} from './commands';

const isTyping = (target: EventTarget | null) =>
  target instanceof HTMLElement && (target.isContentEditable || /^(INPUT|TEXTAREA|SELECT)$/.test(target.tagName)) && (target as HTMLInputElement).type !== 'range';

/**
 * The app's single-key shortcuts, unless a text field has the focus; the list the Keyboard
 * shortcuts panel shows (SHORTCUTS) is kept beside them.
 */
export function useTimelineShortcuts(): void {
  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (isTyping(event.target) || event.defaultPrevented) return;
      const ctrl = event.ctrlKey || event.metaKey;
      const key = event.key.toLowerCase();
      let handled = true;
      if (event.code === 'Space' && !ctrl) usePlayback.getState().toggle();
      else if ((event.key === 'Delete' || event.key === 'Backspace') && !ctrl) deleteSelection();
      else if (ctrl && key === 'd') duplicateSelection();
      else if (ctrl && key === 'c') copySelectedClips();
      else if (ctrl && key === 'v') pasteClipsAtPlayhead();
      else if (event.key === 'Home') jumpToStart();
      else if (event.key === 'End') jumpToEnd();
      else if ((event.key === 'ArrowLeft' || event.key === ',') && !ctrl) stepFrames(-1);
      else if ((event.key === 'ArrowRight' || event.key === '.') && !ctrl) stepFrames(1);
      else if (key === 'f' && !ctrl && !event.altKey) fitScene();
      else if (key === 'h' && !ctrl && !event.altKey) toggleSelectedHidden();
      else if (event.key === '?') useUi.getState().setShowShortcuts(!useUi.getState().showShortcuts);
      else if (event.key === 'Escape' && useUi.getState().showShortcuts) useUi.getState().setShowShortcuts(false);
      else handled = false;
      if (handled) event.preventDefault();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);
}

/** What the Keyboard shortcuts panel lists. */
export const SHORTCUTS: readonly { keys: string; what: string }[] = [
  { keys: 'Space', what: 'Play / pause' },
  { keys: 'Home / End', what: 'Jump to the start / the end of the scene' },
  { keys: '← → or , .', what: 'Step back / forward one frame' },
  { keys: 'F', what: 'Fit the scene in the timeline' },
  { keys: 'Ctrl+wheel', what: 'Zoom the timeline around the pointer' },
  { keys: 'Double-click a clip', what: 'Zoom the timeline to the clip' },
  { keys: 'Delete', what: 'Delete the selected clips (or, with none, the selected objects)' },
  { keys: 'Ctrl+D', what: 'Duplicate the selected clips (or, with none, the selected objects)' },
  { keys: 'Ctrl+C / Ctrl+V', what: 'Copy clips / paste them at the playhead' },
  { keys: 'Alt while dragging', what: 'Place a clip without snapping' },
  { keys: 'Tab', what: 'Reach the timeline (one stop: the last clip focused)' },
  { keys: '← → on a clip', what: 'Move it a frame (Shift: a second)' },
  { keys: 'Alt+← → / Alt+Shift+← → on a clip', what: 'Trim its start / its end by a frame' },
  { keys: '↑ ↓, Ctrl+← → on a clip', what: 'Go to the nearest clip on the track above or below / the one before or after' },
  { keys: 'Enter on a clip / a preset', what: 'Select the clip / add the preset to the selected object at the playhead' },
  { keys: 'W / E / R', what: 'Move / rotate / scale the selected object with the gizmo' },
  { keys: 'H', what: 'Hide or show the selected objects' },
  { keys: 'Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y', what: 'Undo / redo' },
  { keys: 'Ctrl+S', what: 'Save the scene as a file' },
  { keys: 'Ctrl+Shift+C', what: 'Copy a link to the scene' },
  { keys: '?', what: 'Show or hide this list' },
];
