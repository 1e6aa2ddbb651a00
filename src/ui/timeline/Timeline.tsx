// The timeline sequencer (paper §4.1, Figure 1c): a row per object and per group with its tracks
// of clips, a ruler to scrub, the playhead, zoom and marquee selection. It re-renders when the
// document, the selection or the zoom change, never when the playhead moves.
import { useEffect, useLayoutEffect, useMemo, useRef, useState, type PointerEvent } from 'react';
import { effectModule } from '../../engine/registry';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { TAIL_SECONDS, HEADER_WIDTH } from './geometry';
import { ContactMarkers } from './ContactMarkers';
import { Playhead } from './Playhead';
import { RowHeader } from './RowHeader';
import { timelineRows } from './rows';
import { TimeRuler } from './TimeRuler';
import { inWindow, useTimeWindow } from './time-window';
import { TrackLane } from './TrackLane';
import { useTimelineShortcuts } from './useTimelineShortcuts';
import { zoomTimeline } from './zoom';

interface Marquee {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  additive: boolean;
  base: string[];
}

function clipsInRect(root: HTMLElement, m: Marquee): string[] {
  const left = Math.min(m.x0, m.x1), right = Math.max(m.x0, m.x1);
  const top = Math.min(m.y0, m.y1), bottom = Math.max(m.y0, m.y1);
  return [...root.querySelectorAll<HTMLElement>('[data-clip-id]')]
    .filter((el) => {
      const r = el.getBoundingClientRect();
      return r.right >= left && r.left <= right && r.bottom >= top && r.top <= bottom;
    })
    .map((el) => el.dataset.clipId!);
}

export function Timeline() {
  const objects = useScene((state) => state.doc.objects);
  const groups = useScene((state) => state.doc.groups);
  const tracks = useScene((state) => state.doc.tracks);
  const { duration, fps } = useScene((state) => state.doc.settings);
  const zoom = useUi((state) => state.zoom);
  const zoomAnchor = useUi((state) => state.zoomAnchor);
  const selectedClipIds = useUi((state) => state.selectedClipIds);
  const selectedObjectIds = useUi((state) => state.selectedObjectIds);
  const selectedGroupId = useUi((state) => state.selectedGroupId);
  const collapsed = useUi((state) => state.collapsedRows);
  const rows = useMemo(() => timelineRows({ objects, groups, tracks }), [objects, groups, tracks]);
  const body = useRef<HTMLDivElement>(null);
  const [marquee, setMarquee] = useState<Marquee | null>(null);
  useTimelineShortcuts();

  // Ctrl+wheel zooms around the pointer. Registered by hand as non-passive (React's onWheel is
  // passive), so preventDefault keeps the browser from zooming the whole page.
  useEffect(() => {
    const element = body.current!;
    const onWheel = (event: globalThis.WheelEvent) => {
      if (!(event.ctrlKey || event.metaKey)) return;
      event.preventDefault();
      zoomTimeline(useUi.getState().zoom * Math.exp(-event.deltaY * 0.002), event.clientX);
    };
    element.addEventListener('wheel', onWheel, { passive: false });
    return () => element.removeEventListener('wheel', onWheel);
  }, []);
  // After a zoom, scroll so its anchor time is where it was (the content's new width is laid out).
  useLayoutEffect(() => {
    if (!zoomAnchor || !body.current) return;
    const scrollLeft = Math.max(0, HEADER_WIDTH + zoomAnchor.time * zoom - zoomAnchor.offset);
    // Room to scroll that far even when the content would end sooner (zooming in near its end).
    (body.current.firstElementChild as HTMLElement).style.minWidth = `${scrollLeft + body.current.clientWidth}px`;
    body.current.scrollLeft = scrollLeft;
    useUi.setState({ zoomAnchor: null });
  }, [zoom, zoomAnchor]);
  // The timeline's one tab stop (ClipView): kept on a clip that is drawn, else the first one.
  useEffect(() => {
    const root = body.current;
    const { timelineFocus, setTimelineFocus } = useUi.getState();
    if (!root || (timelineFocus && root.querySelector(`[data-clip-id="${CSS.escape(timelineFocus)}"]`))) return;
    setTimelineFocus(root.querySelector<HTMLElement>('[data-clip-id]')?.dataset.clipId ?? null);
  }, [tracks, zoom]);
  // After the zoom anchor's scroll, so the window is where the view now is.
  const timeWindow = useTimeWindow(body, zoom);

  const onPointerDown = (event: PointerEvent<HTMLDivElement>) => {
    const target = event.target as HTMLElement;
    // A lane, or the empty space below and after the tracks: a click there clears the selection.
    const empty = target === event.currentTarget || target.classList.contains('tl-content') || target.classList.contains('after-end');
    if (event.button !== 0 || !(empty || target.closest('[data-lane]')) || target.closest('[data-clip-id]')) return;
    event.currentTarget.setPointerCapture(event.pointerId);
    const base = event.shiftKey ? useUi.getState().selectedClipIds : [];
    setMarquee({ x0: event.clientX, y0: event.clientY, x1: event.clientX, y1: event.clientY, additive: event.shiftKey, base });
    if (!event.shiftKey) useUi.getState().selectClips([]);
    if (empty) useUi.getState().selectVertex(null);
  };
  const onPointerMove = (event: PointerEvent<HTMLDivElement>) => {
    if (!marquee || !body.current) return;
    const next = { ...marquee, x1: event.clientX, y1: event.clientY };
    setMarquee(next);
    const hit = clipsInRect(body.current, next);
    useUi.getState().selectClips([...new Set([...next.base, ...hit])]);
  };

  const lastEnd = useMemo(() => Math.max(0, ...tracks.flatMap((t) => t.clips.map((c) => c.start + c.duration))), [tracks]);
  const shownSeconds = Math.max(duration, lastEnd) + TAIL_SECONDS;
  const width = HEADER_WIDTH + shownSeconds * zoom;
  return (
    <section className="timeline" aria-label="Timeline">
      <div
        className="tl-body"
        ref={body}
        data-zoom={zoom}
        onPointerDown={onPointerDown}
        onPointerMove={onPointerMove}
        onPointerUp={() => setMarquee(null)}
      >
        <div className="tl-content" style={{ width }}>
          <TimeRuler zoom={zoom} duration={duration} fps={fps} shownSeconds={shownSeconds} timeWindow={timeWindow} />
          {/* After the scene's end: outside the animation, drawn as such. */}
          <div className="after-end" style={{ left: HEADER_WIDTH + duration * zoom }} aria-hidden="true" />
          {rows.map((row) => {
            const isCollapsed = Boolean(collapsed[row.id]);
            return (
              <div key={`${row.target.kind}:${row.id}`} className={`tl-group ${row.target.kind}-group`}>
                <div className="tl-row object-row" data-drop-row={row.id} data-target-kind={row.target.kind}>
                  <RowHeader row={row} collapsed={isCollapsed} selected={row.target.kind === 'object' ? selectedObjectIds.includes(row.id) : selectedGroupId === row.id} />
                  <div className="tl-lane summary" data-lane>
                    {row.target.kind === 'object' && <ContactMarkers objectId={row.id} zoom={zoom} />}
                    {isCollapsed &&
                      row.tracks.flatMap((track) =>
                        track.clips.filter((clip) => inWindow(timeWindow, clip.start, clip.start + clip.duration)).map((clip) => (
                          <div key={clip.id} className={`clip-summary clip-${track.stylization}`} style={{ left: clip.start * zoom, width: clip.duration * zoom, background: effectModule(track.stylization).color }} />
                        )),
                      )}
                  </div>
                </div>
                {!isCollapsed &&
                  row.tracks.map((track) => <TrackLane key={track.id} row={row} track={track} zoom={zoom} selectedClipIds={selectedClipIds} windowStart={timeWindow.start} windowEnd={timeWindow.end} />)}
              </div>
            );
          })}
          <Playhead />
        </div>
      </div>
      {marquee && (
        <div
          className="marquee"
          style={{
            left: Math.min(marquee.x0, marquee.x1),
            top: Math.min(marquee.y0, marquee.y1),
            width: Math.abs(marquee.x1 - marquee.x0),
            height: Math.abs(marquee.y1 - marquee.y0),
          }}
        />
      )}
    </section>
  );
}
