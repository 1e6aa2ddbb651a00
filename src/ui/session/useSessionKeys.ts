import { useEffect } from 'react';
import { bootSession, copyLink } from './session';

/** Boots the session once and binds Ctrl+Shift+C (Copy link). */
export function useSessionKeys(): void {
  useEffect(() => {
    void bootSession();
    const onKey = (event: KeyboardEvent) => {
      if (!(event.ctrlKey || event.metaKey) || !event.shiftKey || event.key.toLowerCase() !== 'c') return;
      if ((event.target as HTMLElement | null)?.closest('input[type="text"], textarea')) return;
      event.preventDefault(); // before the timeline's Ctrl+C, which skips handled keys
      void copyLink();
    };
    // Capture, so it runs before the bubbling listeners of the timeline.
    window.addEventListener('keydown', onKey, true);
    return () => window.removeEventListener('keydown', onKey, true);
  }, []);
}
