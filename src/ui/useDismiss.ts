import { useEffect, useRef, type RefObject } from 'react';

/** While `open`, a pointer press outside `root` or the Escape key calls `close`, as menus do. */
export function useDismiss(open: boolean, root: RefObject<HTMLElement | null>, close: () => void): void {
  const latest = useRef(close);
  latest.current = close;
  useEffect(() => {
    if (!open) return;
    const onPointerDown = (event: PointerEvent) => !root.current?.contains(event.target as Node) && latest.current();
    const onKeyDown = (event: KeyboardEvent) => event.key === 'Escape' && latest.current();
    window.addEventListener('pointerdown', onPointerDown);
    window.addEventListener('keydown', onKeyDown);
    return () => {
      window.removeEventListener('pointerdown', onPointerDown);
      window.removeEventListener('keydown', onKeyDown);
    };
  }, [open, root]);
}
