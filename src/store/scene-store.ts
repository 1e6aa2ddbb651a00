// The store is the only writer of the document. Historic state (the document) is undoable;
// everything else (selection, zoom, messages: see ui-store) is not, and changing it never clears
// redo. A gesture (a drag) previews edits live and lands in the history as one step.
import { create } from 'zustand';
import { sameCamera, type SavedCamera, type SceneDoc } from '../engine/schema';
import { loadDemoScene } from '../io/demo';
import { parseScene, type ParseResult } from '../io/restore';
import { newSceneId } from '../io/scene-records';

const HISTORY_LIMIT = 200;

export interface LoadReport {
  /** Where the document came from, e.g. a file name. */
  source: string;
  errors: string[];
  warnings: string[];
  /** How many repairs there were (the warnings list stops at 1,000), when it is not the list's length. */
  repairs?: number;
}

export type Edit = (doc: SceneDoc) => SceneDoc;

/**
 * One undo step: the document before it, the scene record that document belongs to, and what the
 * step did ("move clip"). Opening another scene is a step too, so undo brings back the scene and
 * its record together: the autosave writes a document only under the id it travels with.
 */
export interface HistoryEntry {
  doc: SceneDoc;
  sceneId: string;
  label: string;
}

/** A scene to open: the document, and its record's id when it has one already (a recent scene). */
export interface OpenScene {
  doc: SceneDoc;
  sceneId?: string;
  label: string;
}

const DEFAULT_LABEL = 'edit';

export interface SceneState {
  doc: SceneDoc;
  /** The id of the scene record `doc` is autosaved as. Changes only with the document it belongs to. */
  sceneId: string;
  /** Steps to undo, oldest first; each holds the document before it. */
  past: HistoryEntry[];
  /** Steps to redo, next first; each holds the document after it. */
  future: HistoryEntry[];
  /** The document when the running gesture began (what its undo step restores); null outside gestures. */
  gestureBase: SceneDoc | null;
  /** What the gesture's previews edit: the base, or the base once prepared (see beginGesture). */
  gestureStart: SceneDoc | null;
  gestureLabel: string;
  loadReport: LoadReport | null;
  /** Applies a document edit as one undo step named `label`. */
  apply(edit: Edit, label?: string): void;
  /**
   * Starts a gesture; `preview` then shows edits of the document as it was at this moment, after
   * `prepare` if given: a change every preview needs (a preset's cluster made the track's own
   * graph), made once rather than at every pointer move, so what it changes keeps its identity
   * through the drag. It shows with the first preview and is part of the gesture's one undo step.
   */
  beginGesture(label?: string, prepare?: Edit): void;
  preview(edit: Edit): void;
  /** Ends the gesture: its last preview becomes one undo step (none if nothing changed). */
  commitGesture(): void;
  cancelGesture(): void;
  /** Undoes one step; returns its label, or null when there was none. */
  undo(): string | null;
  redo(): string | null;
  /** Reads an untrusted document; on any error the current scene stays as it was. */
  load(input: unknown, source: string): boolean;
  /** `load` for a document already read (by parseSceneOffThread, say). */
  loadResult(result: ParseResult, source: string): boolean;
  /** Opens another scene as one undo step: a new record unless `sceneId` names one. */
  open(scene: OpenScene): void;
  /** Starts over on a scene with no history (the scene a tab starts on). */
  reset(doc: SceneDoc, sceneId: string): void;
  /**
   * Makes this tab's line of work on record `fromId` the work of a new record `toId` (named `name`):
   * the document and every history step of `fromId`. For when `fromId` cannot be written (another
   * tab took it over), so the work goes on as a copy.
   */
  retarget(fromId: string, toId: string, name: string): void;
  /**
   * Keeps where the viewport's camera looks in the document (settings.camera), outside history: a
   * view is not an edit, so undo and redo keep the camera where it is.
   */
  setCamera(camera: SavedCamera): void;
  dismissReport(): void;
}

/** Undo within one scene keeps the camera the scene has now (undo across scenes brings back that scene's own). */
function cameraCarried(target: SceneDoc, targetId: string, current: SceneDoc, currentId: string): SceneDoc {
  if (targetId !== currentId || target.settings.camera === current.settings.camera) return target;
  const settings = { ...target.settings };
  if (current.settings.camera) settings.camera = current.settings.camera;
  else delete settings.camera;
  return { ...target, settings };
}

const pushed = (past: HistoryEntry[], doc: SceneDoc, sceneId: string, label: string) => [...past.slice(-HISTORY_LIMIT + 1), { doc, sceneId, label }];

export const useScene = create<SceneState>()((set, get) => ({
  doc: loadDemoScene(),
  sceneId: newSceneId(),
  past: [],
  future: [],
  gestureBase: null,
  gestureStart: null,
  gestureLabel: DEFAULT_LABEL,
  loadReport: null,
  apply(edit, label = DEFAULT_LABEL) {
    get().commitGesture();
    const { doc, sceneId, past } = get();
    const next = edit(doc);
    if (next === doc) return;
    set({ doc: next, past: pushed(past, doc, sceneId, label), future: [] });
  },
  beginGesture(label = DEFAULT_LABEL, prepare) {
    if (get().gestureBase) return;
    const { doc } = get();
    set({ gestureBase: doc, gestureStart: prepare ? prepare(doc) : doc, gestureLabel: label });
  },
  preview(edit) {
    const { gestureStart } = get();
    if (gestureStart) set({ doc: edit(gestureStart) });
  },
  commitGesture() {
    const { gestureBase, gestureLabel, doc, sceneId, past } = get();
    if (!gestureBase) return;
    if (doc === gestureBase) set({ gestureBase: null, gestureStart: null });
    else set({ gestureBase: null, gestureStart: null, past: pushed(past, gestureBase, sceneId, gestureLabel), future: [] });
  },
  cancelGesture() {
    const { gestureBase } = get();
    if (gestureBase) set({ doc: gestureBase, gestureBase: null, gestureStart: null });
  },
  undo() {
    get().commitGesture();
    const { doc, sceneId, past, future } = get();
    const previous = past[past.length - 1];
    if (!previous) return null;
    set({ doc: cameraCarried(previous.doc, previous.sceneId, doc, sceneId), sceneId: previous.sceneId, past: past.slice(0, -1), future: [{ doc, sceneId, label: previous.label }, ...future] });
    return previous.label;
  },
  redo() {
    get().commitGesture();
    const { doc, sceneId, past, future } = get();
    const next = future[0];
    if (!next) return null;
    set({ doc: cameraCarried(next.doc, next.sceneId, doc, sceneId), sceneId: next.sceneId, past: [...past, { doc, sceneId, label: next.label }], future: future.slice(1) });
    return next.label;
  },
  load(input, source) {
    return get().loadResult(parseScene(input), source);
  },
  loadResult(result, source) {
    if (!result.ok) {
      set({ loadReport: { source, errors: result.errors, warnings: [] } });
      return false;
    }
    get().open({ doc: result.doc, label: `open ${source}` });
    set({ loadReport: result.warnings.length ? { source, errors: [], warnings: result.warnings, repairs: result.repairs } : null });
    return true;
  },
  open({ doc: opened, sceneId: openedId, label }) {
    get().commitGesture();
    const { doc, sceneId, past } = get();
    set({ doc: opened, sceneId: openedId ?? newSceneId(), past: pushed(past, doc, sceneId, label), future: [] });
  },
  reset(doc, sceneId) {
    get().commitGesture();
    set({ doc, sceneId, past: [], future: [], gestureBase: null, gestureStart: null });
  },
  retarget(fromId, toId, name) {
    get().commitGesture();
    const move = (entry: HistoryEntry) => (entry.sceneId === fromId ? { ...entry, sceneId: toId } : entry);
    const { doc, sceneId, past, future } = get();
    set({
      ...(sceneId === fromId ? { doc: { ...doc, name }, sceneId: toId } : {}),
      past: past.map(move),
      future: future.map(move),
    });
  },
  setCamera(camera) {
    const { doc, gestureBase } = get();
    if (gestureBase) return; // never in the middle of an edit's gesture
    const saved = doc.settings.camera;
    if (saved && sameCamera(saved, camera)) return;
    set({ doc: { ...doc, settings: { ...doc.settings, camera } } });
  },
  dismissReport() {
    set({ loadReport: null });
  },
}));
