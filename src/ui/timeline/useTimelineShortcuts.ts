import { useEffect } from 'react';
import { usePlayback } from '../../store/playback';
import { copySelectedClips, deleteSelectedClips, duplicateSelectedClips, jumpToStart, pasteClipsAtPlayhead, stepFrames } from './commands';

const isTyping = (target: EventTarget | null) =>
  target instanceof HTMLElement && (target.isContentEditable || /^(INPUT|TEXTAREA|SELECT)$/.test(target.tagName)) && (target as HTMLInputElement).type !== 'range';

/** Space, Delete, Ctrl+D/C/V, Home and the arrow keys, unless a text field has the focus. */
export function useTimelineShortcuts(): void {
  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (isTyping(event.target) || event.defaultPrevented) return;
      const ctrl = event.ctrlKey || event.metaKey;
      const key = event.key.toLowerCase();
      let handled = true;
      if (event.code === 'Space' && !ctrl) usePlayback.getState().toggle();
      else if ((event.key === 'Delete' || event.key === 'Backspace') && !ctrl) deleteSelectedClips();
      else if (ctrl && key === 'd') duplicateSelectedClips();
      else if (ctrl && key === 'c') copySelectedClips();
      else if (ctrl && key === 'v') pasteClipsAtPlayhead();
      else if (event.key === 'Home') jumpToStart();
      else if (event.key === 'ArrowLeft' && !ctrl) stepFrames(-1);
      else if (event.key === 'ArrowRight' && !ctrl) stepFrames(1);
      else handled = false;
      if (handled) event.preventDefault();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);
}
