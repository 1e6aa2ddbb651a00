// Ahistoric UI state: selection, timeline zoom, clipboard, collapsed rows, a status message.
// None of it is undone, and changing it never touches the document's history.
import { create } from 'zustand';
import type { ClipboardEntry } from './edits';

export const MIN_ZOOM = 20;
export const MAX_ZOOM = 600;
const STATUS_SECONDS = 6;

/** The plane a dragged vertex or path moves on, through the point dragged (paper §4.1 vertex editing). */
export type WorkingPlane = 'xz' | 'xy' | 'yz';

export interface PathVertex {
  pathId: string;
  index: number;
}

export interface UiState {
  /** Selected objects (several, for grouping); the first is the one the inspector shows. */
  selectedObjectIds: string[];
  selectedClipIds: string[];
  /** Timeline zoom, pixels per second. */
  zoom: number;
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
  selectClips(ids: string[], additive?: boolean): void;
  setZoom(zoom: number): void;
  toggleRow(rowId: string): void;
  setClipboard(entries: ClipboardEntry[]): void;
  setStatus(status: string | null): void;
}

const toggled = (list: string[], id: string) => (list.includes(id) ? list.filter((x) => x !== id) : [...list, id]);

export const useUi = create<UiState>()((set, get) => ({
  selectedObjectIds: [],
  selectedClipIds: [],
  zoom: 120,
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
    if (id === null) set({ selectedObjectIds: [], selectedClipIds: [], selectedVertex: null });
    else if (additive) set({ selectedObjectIds: toggled(get().selectedObjectIds, id) });
    else set({ selectedObjectIds: [id], selectedClipIds: [] });
  },
  selectClips(ids, additive = false) {
    if (!additive) set({ selectedClipIds: ids });
    else set({ selectedClipIds: ids.reduce(toggled, get().selectedClipIds) });
  },
  setZoom(zoom) {
    set({ zoom: Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, zoom)) });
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
}));
