// Timeline zoom that keeps a time in place: the time under the pointer (Ctrl+wheel), the playhead
// when it is in view (the Zoom slider, as After Effects does), else the middle of the view. The
// timeline scrolls inside its own pane; the anchor is applied once the new width is laid out.
import { usePlayback } from '../../store/playback';
import { MAX_ZOOM, MIN_ZOOM, useUi } from '../../store/ui-store';
import { HEADER_WIDTH } from './geometry';

const body = () => document.querySelector<HTMLElement>('.tl-body');

/**
 * The time at a pointer's clientX over the timeline body, and its offset from the body's left edge.
 * Wheel ticks can come faster than React lays out: while the last zoom's anchor is still pending,
 * the scroll position is stale, so the time is read from that anchor instead.
 */
function anchorAt(element: HTMLElement, clientX: number, zoom: number) {
  const offset = clientX - element.getBoundingClientRect().left;
  const pending = useUi.getState().zoomAnchor;
  const time = pending ? pending.time + (offset - pending.offset) / zoom : (element.scrollLeft + offset - HEADER_WIDTH) / zoom;
  return { time: Math.max(0, time), offset };
}

/** Zooms to `zoom` keeping the time at `clientX` (or the playhead, or the view's middle) in place. */
export function zoomTimeline(zoom: number, clientX?: number): void {
  const element = body();
  const ui = useUi.getState();
  if (!element) return ui.setZoom(zoom);
  if (clientX !== undefined) return ui.setZoom(zoom, anchorAt(element, clientX, ui.zoom));
  const pending = ui.zoomAnchor;
  const scrollLeft = pending ? HEADER_WIDTH + pending.time * ui.zoom - pending.offset : element.scrollLeft;
  const playheadOffset = HEADER_WIDTH + usePlayback.getState().time * ui.zoom - scrollLeft;
  if (playheadOffset >= HEADER_WIDTH && playheadOffset <= element.clientWidth) {
    return ui.setZoom(zoom, { time: usePlayback.getState().time, offset: playheadOffset });
  }
  const rect = element.getBoundingClientRect();
  ui.setZoom(zoom, anchorAt(element, rect.left + (HEADER_WIDTH + element.clientWidth) / 2, ui.zoom));
}

/** Zooms and scrolls so [start, end] fills the lanes' visible width, with a margin each side. */
export function fitTimeline(start: number, end: number): void {
  const element = body();
  const span = Math.max(end - start, 1e-3);
  const lanes = (element?.clientWidth ?? 800) - HEADER_WIDTH;
  const margin = Math.min(40, lanes * 0.1);
  const zoom = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, (lanes - 2 * margin) / span));
  // Centre the range when the zoom limit keeps it from filling the view.
  const offset = HEADER_WIDTH + Math.max(margin, (lanes - span * zoom) / 2);
  useUi.getState().setZoom(zoom, { time: start, offset });
}
