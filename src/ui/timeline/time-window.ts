// The stretch of time the timeline draws: what is in view and one view's width either side. A
// scene at the clip limit has 16,000 clips; drawing them all costs the browser seconds of style
// and layout on every change, drawing those near the view a few milliseconds. Scrolling re-renders
// only when the view comes within half a width of the drawn window's edge.
import { useLayoutEffect, useState, type RefObject } from 'react';
import { HEADER_WIDTH } from './geometry';

export interface TimeWindow {
  start: number;
  end: number;
}

/** Whether [start, end] reaches into the window. */
export function inWindow(timeWindow: TimeWindow, start: number, end: number): boolean {
  return end >= timeWindow.start && start <= timeWindow.end;
}

/** The window of `body` (the scrolling timeline) at `zoom` px per second, kept up to date on scroll and resize. */
export function useTimeWindow(body: RefObject<HTMLElement | null>, zoom: number): TimeWindow {
  // Set from the element's size before the first paint (the layout effect below); until then,
  // nothing is drawn rather than a guess (a guess wider than the view would stay drawn: the window
  // moves only when the view nears its edge).
  const [timeWindow, setWindow] = useState<TimeWindow>({ start: 0, end: 0 });
  useLayoutEffect(() => {
    const element = body.current;
    if (!element) return;
    const update = () => {
      const span = Math.max(200, element.clientWidth - HEADER_WIDTH) / zoom;
      const start = Math.max(0, (element.scrollLeft - HEADER_WIDTH) / zoom);
      const end = start + span;
      setWindow((drawn) =>
        Math.max(0, start - span / 2) >= drawn.start && end + span / 2 <= drawn.end ? drawn : { start: Math.max(0, start - span), end: end + span },
      );
    };
    update();
    element.addEventListener('scroll', update, { passive: true });
    const resize = new ResizeObserver(update);
    resize.observe(element);
    return () => {
      element.removeEventListener('scroll', update);
      resize.disconnect();
    };
  }, [body, zoom]);
  return timeWindow;
}
