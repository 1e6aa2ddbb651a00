// Ahistoric UI state: selection, timeline zoom, clipboard, collapsed rows, a status message.
// None of it is undone, and changing it never touches the document's history. The view
// preferences (the lattice checkbox, the node graph panel, the timeline's height) are kept in
// localStorage by zustand's persist middleware, so they survive a reload.
import { create } from 'zustand';
import { createJSONStorage, persist } from 'zustand/middleware';
import type { ClipboardEntry } from './edits';

export const MIN_ZOOM = 20;
/** Up to 80 px a frame at 30 fps, so a double-click can fit even a few frames' clip. */
export const MAX_ZOOM = 2400;
const STATUS_SECONDS = 6;
/** The timeline pane's height (px) the splitter allows. */
export const TIMELINE_HEIGHT = { min: 160, max: 900 } as const;

/** The plane a dragged vertex or path moves on, through the point dragged (paper §4.1 vertex editing). */
export type WorkingPlane = 'xz' | 'xy' | 'yz';

export interface PathVertex {
  pathId: string;
  index: number;
}

/** A time that a zoom keeps in place: `time` stays `offset` px from the timeline body's left edge. */
export interface ZoomAnchor {
  time: number;
  offset: number;
}

export type GizmoMode = 'translate' | 'rotate' | 'scale';

export interface UiState {
  /** Selected objects (several, for grouping); the first is the one the inspector shows. */
  selectedObjectIds: string[];
  selectedClipIds: string[];
  /** The group whose row was selected in the timeline (its clusters show in the node graph); null once an object is selected. */
  selectedGroupId: string | null;
  /** The track whose cluster was selected in the node graph (its clips are selected with it); null after any other selection. */
  selectedTrackId: string | null;
  /** Whether the node graph panel is open beside the timeline. */
  showGraph: boolean;
  setShowGraph(show: boolean): void;
  /** The timeline's one tab stop: the clip Tab reaches (a roving tabindex; null before there are clips). */
  timelineFocus: string | null;
  setTimelineFocus(clipId: string | null): void;
  /** The height of the timeline pane (with the node graph beside it), in CSS pixels; null until the user sets it (40 % of the window). */
  timelineHeight: number | null;
  setTimelineHeight(height: number): void;
  /** Selects a track: its clips, and its cluster in the node graph. */
  selectTrack(trackId: string, clipIds: string[]): void;
  /** Timeline zoom, pixels per second. */
  zoom: number;
  /** Where the timeline scrolls to after the last zoom; consumed by the timeline once laid out. */
  zoomAnchor: ZoomAnchor | null;
  /** Whether the keyboard shortcuts panel is open. */
  showShortcuts: boolean;
  /** What the viewport's gizmo does to the selected object. */
  gizmoMode: GizmoMode;
  setGizmoMode(mode: GizmoMode): void;
  setShowShortcuts(show: boolean): void;
  collapsedRows: Record<string, true>;
  clipboard: ClipboardEntry[];
  /** A short message about the last refused or notable action, shown in the timeline. */
  status: string | null;
  /** Whether the viewport draws the selected object's FFD lattice. */
  showLattice: boolean;
  /** The motion path vertex selected in the viewport (Delete removes it). */
  selectedVertex: PathVertex | null;
  workingPlane: WorkingPlane;
  setShowLattice(show: boolean): void;
  selectVertex(vertex: PathVertex | null): void;
  setWorkingPlane(plane: WorkingPlane): void;
  selectObject(id: string | null, additive?: boolean): void;
  /** Selects a group's row: no objects or clips, and the group's clusters in the node graph. */
  selectGroup(id: string): void;
  /** Selected clips; the first is the active one, which the inspector shows. */
  selectClips(ids: string[], additive?: boolean): void;
  /** Makes a selected clip the active one without changing the selection. */
  activateClip(id: string): void;
  setZoom(zoom: number, anchor?: ZoomAnchor): void;
  toggleRow(rowId: string): void;
  setClipboard(entries: ClipboardEntry[]): void;
  setStatus(status: string | null): void;
}

const toggled = (list: string[], id: string) => (list.includes(id) ? list.filter((x) => x !== id) : [...list, id]);
// A clip shift-clicked into the selection becomes the active one, as in After Effects and Blender.
const toggledToFront = (list: string[], id: string) => (list.includes(id) ? list.filter((x) => x !== id) : [id, ...list]);

export const useUi = create<UiState>()(persist((set, get) => ({
  selectedObjectIds: [],
  selectedClipIds: [],
  selectedGroupId: null,
  selectedTrackId: null,
  showGraph: false,
  setShowGraph(showGraph) {
    set({ showGraph });
  },
  timelineFocus: null,
  setTimelineFocus(timelineFocus) {
    if (get().timelineFocus !== timelineFocus) set({ timelineFocus });
  },
  timelineHeight: null,
  setTimelineHeight(height) {
    if (Number.isFinite(height)) set({ timelineHeight: Math.round(Math.min(TIMELINE_HEIGHT.max, Math.max(TIMELINE_HEIGHT.min, height))) });
  },
  selectTrack(selectedTrackId, clipIds) {
    set({ selectedTrackId, selectedClipIds: clipIds });
  },
  zoom: 120,
  zoomAnchor: null,
  showShortcuts: false,
  gizmoMode: 'translate',
  setGizmoMode(gizmoMode) {
    set({ gizmoMode });
  },
  setShowShortcuts(showShortcuts) {
    set({ showShortcuts });
  },
  collapsedRows: {},
  clipboard: [],
  status: null,
  showLattice: true,
  selectedVertex: null,
  workingPlane: 'xz',
  setShowLattice(showLattice) {
    set({ showLattice });
  },
  selectVertex(selectedVertex) {
    set({ selectedVertex });
  },
  setWorkingPlane(workingPlane) {
    set({ workingPlane });
  },
  selectObject(id, additive = false) {
    if (id === null) set({ selectedObjectIds: [], selectedClipIds: [], selectedVertex: null, selectedTrackId: null, selectedGroupId: null });
    else if (additive) set({ selectedObjectIds: toggled(get().selectedObjectIds, id), selectedGroupId: null, selectedVertex: null });
    else set({ selectedObjectIds: [id], selectedClipIds: [], selectedTrackId: null, selectedGroupId: null, selectedVertex: null });
  },
  selectGroup(selectedGroupId) {
    set({ selectedGroupId, selectedObjectIds: [], selectedClipIds: [], selectedVertex: null, selectedTrackId: null });
  },
  selectClips(ids, additive = false) {
    // What was selected last is what Delete, Copy and Duplicate act on: a path vertex picked
    // earlier is let go.
    const vertex = ids.length ? { selectedVertex: null } : {};
    if (!additive) set({ selectedClipIds: ids, selectedTrackId: null, ...vertex });
    else set({ selectedClipIds: ids.reduce(toggledToFront, get().selectedClipIds), selectedTrackId: null, ...vertex });
  },
  activateClip(id) {
    const { selectedClipIds, selectedVertex } = get();
    if (selectedVertex && selectedClipIds.includes(id)) set({ selectedVertex: null });
    if (selectedClipIds[0] === id || !selectedClipIds.includes(id)) return;
    set({ selectedClipIds: [id, ...selectedClipIds.filter((x) => x !== id)] });
  },
  setZoom(zoom, anchor) {
    const next = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, zoom));
    // An unchanged zoom lays nothing out, so it leaves no anchor waiting (except a fit's, which scrolls).
    if (next === get().zoom && !anchor) return;
    set({ zoom: next, zoomAnchor: anchor ?? null });
  },
  toggleRow(rowId) {
    const collapsed = { ...get().collapsedRows };
    if (collapsed[rowId]) delete collapsed[rowId];
    else collapsed[rowId] = true;
    set({ collapsedRows: collapsed });
  },
  setClipboard(entries) {
    set({ clipboard: entries });
  },
  setStatus(status) {
    set({ status });
    // A status is news, not state: it fades after a while unless replaced.
    if (status !== null) setTimeout(() => get().status === status && set({ status: null }), STATUS_SECONDS * 1000);
  },
}), {
  name: 'sway-view',
  version: 1,
  // localStorage when there is one (not in Node's unit tests): without it, kept for the session only.
  storage: createJSONStorage(() => (typeof localStorage === 'undefined' ? NO_STORAGE : localStorage)),
  partialize: (state) => ({ showLattice: state.showLattice, showGraph: state.showGraph, timelineHeight: state.timelineHeight }),
  // A hand-edited or foreign value is ignored rather than trusted.
  merge: (kept, current) => ({ ...current, ...viewPreferences(kept) }),
}));

const NO_STORAGE = { getItem: () => null, setItem: () => {}, removeItem: () => {} };

function viewPreferences(kept: unknown): Partial<Pick<UiState, 'showLattice' | 'showGraph' | 'timelineHeight'>> {
  if (typeof kept !== 'object' || kept === null) return {};
  const { showLattice, showGraph, timelineHeight } = kept as Record<string, unknown>;
  return {
    ...(typeof showLattice === 'boolean' ? { showLattice } : {}),
    ...(typeof showGraph === 'boolean' ? { showGraph } : {}),
    ...(typeof timelineHeight === 'number' && timelineHeight >= TIMELINE_HEIGHT.min && timelineHeight <= TIMELINE_HEIGHT.max ? { timelineHeight } : {}),
  };
}
