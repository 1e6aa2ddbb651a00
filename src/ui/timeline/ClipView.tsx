// One clip on a track lane: click to select (shift adds), drag the body to move (across tracks
// of the same stylization too), drag an edge to trim. Snaps unless Alt is held. A drag previews
// live and is one undo step; a drop that would overlap is refused and shown in red.
// By keyboard (issue 24): the timeline is one tab stop (a roving tabindex over its clips); with a
// clip focused, ← / → move it by a frame (Shift: a second), Alt + ← / → trim its start, Alt +
// Shift + ← / → its end, ↑ / ↓ go to the nearest clip on the track above or below, Ctrl + ← / →
// to the one before or after on its track, Enter selects it (the inspector shows it), Delete
// removes it. The status line says what each key did.
import { memo, useRef, useState, type PointerEvent as ReactPointerEvent } from 'react';
import { effectModule } from '../../engine/registry';
import { clipInactiveReason } from '../../engine/requirements';
import type { Clip, Track } from '../../engine/schema';
import { moveClips, trimClip } from '../../store/edits';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { markerTimes } from '../../store/contacts';
import { snapCandidates, snapSpan, snapTime } from '../../store/snap';
import { useUi } from '../../store/ui-store';
import { SNAP_PX, TRIM_HANDLE_PX } from './geometry';
import { fitTimeline } from './zoom';
import { clipKeyEdit } from '../../store/clip-keys';
import { targetName } from './rows';
import { clipCurveLine } from './clip-curve-line';

type Mode = 'move' | 'trim-start' | 'trim-end';

/** Narrower than this, a clip's trim handles sit just outside it (drawn by CSS), so it can still be moved. */
const TINY_PX = 3 * TRIM_HANDLE_PX;

function edgeAt(offset: number, width: number): Mode {
  if (width < TINY_PX) return offset < 0 ? 'trim-start' : offset > width ? 'trim-end' : 'move';
  return offset < TRIM_HANDLE_PX ? 'trim-start' : offset > width - TRIM_HANDLE_PX ? 'trim-end' : 'move';
}

interface DragState {
  mode: Mode;
  pointerX: number;
  clipIds: string[];
  start: number;
  duration: number;
  moved: boolean;
  /** Event marker times when the drag began: a dragged squash moves the contacts it pauses at. */
  markers: number[];
}

/** `name`: the track's name when it is not its preset's (a custom stylization's, paper §5.3). */
export function clipLabel(track: Track, clip: Clip, name?: string): string {
  const effect = effectModule(track.stylization);
  return `${effect.clipName?.(clip.params) ?? name ?? effect.label} ${clip.direction === 'forward' ? '»' : '«'}`;
}

const OVERLAP_MESSAGE = 'Clips in one track can’t overlap: the drop was refused.';

interface Props {
  track: Track;
  /** The track's label, as its row shows it. */
  trackName: string;
  clip: Clip;
  zoom: number;
  selected: boolean;
}

export const ClipView = memo(function ClipView({ track, trackName, clip, zoom, selected }: Props) {
  const drag = useRef<DragState | null>(null);
  const [refused, setRefused] = useState<{ start: number; duration: number } | null>(null);

  const onPointerDown = (event: ReactPointerEvent<HTMLDivElement>) => {
    if (event.button !== 0) return;
    event.stopPropagation();
    const ui = useUi.getState();
    if (event.shiftKey) ui.selectClips([clip.id], true);
    else if (!ui.selectedClipIds.includes(clip.id)) ui.selectClips([clip.id]);
    // A click inside a selection makes this clip the one the inspector shows.
    else ui.activateClip(clip.id);
    const offset = event.clientX - event.currentTarget.getBoundingClientRect().left;
    const width = event.currentTarget.getBoundingClientRect().width;
    const mode = edgeAt(offset, width);
    const selectedIds = useUi.getState().selectedClipIds;
    const clipIds = mode === 'move' && selectedIds.includes(clip.id) ? selectedIds : [clip.id];
    drag.current = { mode, pointerX: event.clientX, clipIds, start: clip.start, duration: clip.duration, moved: false, markers: markerTimes() };
    event.currentTarget.setPointerCapture(event.pointerId);
    useScene.getState().beginGesture(mode === 'move' ? (clipIds.length > 1 ? 'move clips' : 'move clip') : 'trim clip');
  };

  const onPointerMove = (event: ReactPointerEvent<HTMLDivElement>) => {
    const state = drag.current;
    if (!state) return;
    const dx = event.clientX - state.pointerX;
    if (!state.moved && Math.abs(dx) < 3) return;
    state.moved = true;
    const scene = useScene.getState();
    const base = scene.gestureBase ?? scene.doc;
    const { fps } = base.settings;
    const snapping = !event.altKey;
    const candidates = snapping ? snapCandidates(base, new Set(state.clipIds), usePlayback.getState().time, state.markers) : [];
    const threshold = snapping ? SNAP_PX / zoom : 0;
    const raw = dx / zoom;
    if (state.mode === 'move') {
      const start = snapping ? snapSpan(state.start + raw, state.duration, candidates, threshold, fps).time : state.start + raw;
      const delta = Math.max(start, 0) - state.start;
      const overTrack = (document.elementFromPoint(event.clientX, event.clientY) as HTMLElement | null)?.closest<HTMLElement>('[data-track-id]')?.dataset.trackId;
      const toTrack = state.clipIds.length === 1 ? overTrack : undefined;
      const next = moveClips(base, state.clipIds, delta, toTrack);
      scene.preview(() => next);
      const isRefused = next === base && delta !== 0;
      setRefused(isRefused ? { start: state.start + delta, duration: state.duration } : null);
      useUi.getState().setStatus(isRefused ? OVERLAP_MESSAGE : null);
    } else {
      const edge = state.mode === 'trim-start' ? state.start : state.start + state.duration;
      const time = snapping ? snapTime(edge + raw, candidates, threshold, fps).time : edge + raw;
      scene.preview((doc) => trimClip(doc, clip.id, state.mode === 'trim-start' ? 'start' : 'end', time));
    }
  };

  const finish = (commit: boolean) => {
    if (!drag.current) return;
    drag.current = null;
    setRefused(null);
    if (commit) useScene.getState().commitGesture();
    else useScene.getState().cancelGesture();
  };

  const onKeyDown = (event: React.KeyboardEvent<HTMLDivElement>) => {
    if (event.key === 'Escape' && drag.current) return finish(false);
    if (drag.current) return;
    const ctrl = event.ctrlKey || event.metaKey;
    const handled = (() => {
      if ((event.key === 'ArrowLeft' || event.key === 'ArrowRight') && ctrl) return focusAlongTrack(event.currentTarget, event.key === 'ArrowLeft' ? -1 : 1);
      if (event.key === 'ArrowLeft' || event.key === 'ArrowRight') {
        const result = clipKeyEdit(useScene.getState().doc, clip.id, event.key, { shift: event.shiftKey, alt: event.altKey }, clipLabel(track, clip, trackName));
        if (!result) return false;
        if (result.doc !== useScene.getState().doc) useScene.getState().apply(() => result.doc, result.label);
        useUi.getState().setStatus(result.message);
        return true;
      }
      if (event.key === 'ArrowUp' || event.key === 'ArrowDown') return focusAcrossTracks(event.currentTarget, event.key === 'ArrowUp' ? -1 : 1);
      if (event.key === 'Enter') {
        useUi.getState().selectClips([clip.id]);
        return true;
      }
      // Delete: the focused clip, whatever was selected before (the shortcut deletes the selection).
      if ((event.key === 'Delete' || event.key === 'Backspace') && !useUi.getState().selectedClipIds.includes(clip.id)) useUi.getState().selectClips([clip.id]);
      return false;
    })();
    if (handled) {
      event.preventDefault();
      event.stopPropagation();
    }
  };

  const label = clipLabel(track, clip, trackName);
  const tabStop = useUi((state) => state.timelineFocus === clip.id);
  const targetLabel = useScene((state) => targetName(state.doc, track.target));
  const curveLine = useScene((state) => clipCurveLine(state.doc, track, clip));
  // A clip that cannot act (an arc with no motion path under it) is drawn faded, and says why.
  const inactive = useScene((state) => clipInactiveReason(state.doc, track, clip));
  const width = Math.max(2, clip.duration * zoom);
  return (
    <>
      <div
        role="button"
        tabIndex={tabStop ? 0 : -1}
        onFocus={() => useUi.getState().setTimelineFocus(clip.id)}
        aria-label={`${label}, ${targetLabel}, ${clip.start.toFixed(2)} to ${(clip.start + clip.duration).toFixed(2)} s`}
        aria-pressed={selected}
        data-clip-id={clip.id}
        className={`clip clip-${track.stylization}${selected ? ' selected' : ''}${track.muted ? ' muted' : ''}${inactive ? ' inactive' : ''}${width < TINY_PX ? ' tiny' : ''}`}
        style={{ left: clip.start * zoom, width, background: effectModule(track.stylization).color }}
        title={`${label} · ${clip.start.toFixed(2)}–${(clip.start + clip.duration).toFixed(2)} s${inactive ? ` · inactive: ${inactive}` : ''} · double-click to zoom to it`}
        onDoubleClick={() => fitTimeline(clip.start, clip.start + clip.duration)}
        onPointerDown={onPointerDown}
        onPointerMove={onPointerMove}
        onPointerUp={() => finish(true)}
        onPointerCancel={() => finish(false)}
        onLostPointerCapture={() => finish(true)}
        onKeyDown={onKeyDown}
      >
        <svg className="clip-curve" viewBox="0 -0.1 100 1.2" preserveAspectRatio="none" aria-hidden="true">
          <path d={curveLine} data-testid="clip-curve-line" vectorEffect="non-scaling-stroke" />
        </svg>
        <span className="clip-label">{label}</span>
      </div>
      {refused && (
        <div className="clip-refused" style={{ left: refused.start * zoom, width: refused.duration * zoom }} aria-hidden="true" />
      )}
    </>
  );
});

/** The clips of the timeline's track rows, row by row (document order). */
function clipRows(from: HTMLElement): HTMLElement[][] {
  const root = from.closest('.tl-body') ?? document;
  return [...root.querySelectorAll<HTMLElement>('[data-track-id]')].map((row) => [...row.querySelectorAll<HTMLElement>('[data-clip-id]')]).filter((row) => row.length > 0);
}

const centreOf = (element: HTMLElement) => {
  const box = element.getBoundingClientRect();
  return box.left + box.width / 2;
};

/** Focuses the clip before or after this one on its track; false when there is none. */
function focusAlongTrack(from: HTMLElement, direction: -1 | 1): boolean {
  const row = clipRows(from).find((clips) => clips.includes(from));
  const sorted = row ? [...row].sort((a, b) => centreOf(a) - centreOf(b)) : [];
  const next = sorted[sorted.indexOf(from) + direction];
  next?.focus();
  return true;
}

/** Focuses the clip nearest in time on the next track with clips above or below; false when there is none. */
function focusAcrossTracks(from: HTMLElement, direction: -1 | 1): boolean {
  const rows = clipRows(from);
  const index = rows.findIndex((clips) => clips.includes(from));
  const row = rows[index + direction];
  if (!row) return true;
  const x = centreOf(from);
  row.reduce((best, clip) => (Math.abs(centreOf(clip) - x) < Math.abs(centreOf(best) - x) ? clip : best)).focus();
  return true;
}
