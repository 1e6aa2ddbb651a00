// The bar between the workspace and the timeline pane: drag it (or focus it and press ↑/↓) to give
// the timeline more or less height; the height is a view preference that survives a reload.
import type { KeyboardEvent, PointerEvent } from 'react';
import { TIMELINE_HEIGHT, useUi } from '../../store/ui-store';

const KEY_STEP = 24;

export function PaneSplitter() {
  const stored = useUi((state) => state.timelineHeight);
  // Until the user sets it, the pane is 40 % of the window (the layout's own rule).
  const height = stored ?? Math.round(window.innerHeight * 0.4);
  const onPointerDown = (event: PointerEvent<HTMLDivElement>) => {
    if (event.button !== 0) return;
    event.preventDefault();
    const startY = event.clientY, startHeight = height;
    const onMove = (move: globalThis.PointerEvent) => useUi.getState().setTimelineHeight(startHeight - (move.clientY - startY));
    const onUp = () => {
      window.removeEventListener('pointermove', onMove);
      window.removeEventListener('pointerup', onUp);
    };
    window.addEventListener('pointermove', onMove);
    window.addEventListener('pointerup', onUp);
  };
  const onKeyDown = (event: KeyboardEvent<HTMLDivElement>) => {
    const step = event.key === 'ArrowUp' ? KEY_STEP : event.key === 'ArrowDown' ? -KEY_STEP : 0;
    if (!step) return;
    event.preventDefault();
    useUi.getState().setTimelineHeight(height + step);
  };
  return (
    <div
      className="pane-splitter"
      role="separator"
      aria-orientation="horizontal"
      aria-label="Timeline height"
      aria-valuemin={TIMELINE_HEIGHT.min}
      aria-valuemax={TIMELINE_HEIGHT.max}
      aria-valuenow={height}
      tabIndex={0}
      title="Drag to resize the timeline (or ↑/↓)"
      onPointerDown={onPointerDown}
      onKeyDown={onKeyDown}
    />
  );
}
