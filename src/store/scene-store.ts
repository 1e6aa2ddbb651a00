// The store is the only writer of the document. Historic state (the document) is undoable;
// everything else (selection, zoom, messages: see ui-store) is not, and changing it never clears
// redo. A gesture (a drag) previews edits live and lands in the history as one step.
import { create } from 'zustand';
import type { SceneDoc } from '../engine/schema';
import { loadDemoScene } from '../io/demo';
import { parseScene } from '../io/restore';

const HISTORY_LIMIT = 200;

export interface LoadReport {
  /** Where the document came from, e.g. a file name. */
  source: string;
  errors: string[];
  warnings: string[];
}

export type Edit = (doc: SceneDoc) => SceneDoc;

export interface SceneState {
  doc: SceneDoc;
  past: SceneDoc[];
  future: SceneDoc[];
  /** The document when the running gesture began; null outside gestures. */
  gestureBase: SceneDoc | null;
  loadReport: LoadReport | null;
  /** Applies a document edit as one undo step. */
  apply(edit: Edit): void;
  /** Starts a gesture; `preview` then shows edits of the document as it was at this moment. */
  beginGesture(): void;
  preview(edit: Edit): void;
  /** Ends the gesture: its last preview becomes one undo step (none if nothing changed). */
  commitGesture(): void;
  cancelGesture(): void;
  undo(): void;
  redo(): void;
  /** Reads an untrusted document; on any error the current scene stays as it was. */
  load(input: unknown, source: string): boolean;
  dismissReport(): void;
}

const pushed = (past: SceneDoc[], doc: SceneDoc) => [...past.slice(-HISTORY_LIMIT + 1), doc];

export const useScene = create<SceneState>()((set, get) => ({
  doc: loadDemoScene(),
  past: [],
  future: [],
  gestureBase: null,
  loadReport: null,
  apply(edit) {
    get().commitGesture();
    const { doc, past } = get();
    const next = edit(doc);
    if (next === doc) return;
    set({ doc: next, past: pushed(past, doc), future: [] });
  },
  beginGesture() {
    if (!get().gestureBase) set({ gestureBase: get().doc });
  },
  preview(edit) {
    const { gestureBase } = get();
    if (gestureBase) set({ doc: edit(gestureBase) });
  },
  commitGesture() {
    const { gestureBase, doc, past } = get();
    if (!gestureBase) return;
    if (doc === gestureBase) set({ gestureBase: null });
    else set({ gestureBase: null, past: pushed(past, gestureBase), future: [] });
  },
  cancelGesture() {
    const { gestureBase } = get();
    if (gestureBase) set({ doc: gestureBase, gestureBase: null });
  },
  undo() {
    get().commitGesture();
    const { doc, past, future } = get();
    const previous = past[past.length - 1];
    if (!previous) return;
    set({ doc: previous, past: past.slice(0, -1), future: [doc, ...future] });
  },
  redo() {
    get().commitGesture();
    const { doc, past, future } = get();
    const next = future[0];
    if (!next) return;
    set({ doc: next, past: [...past, doc], future: future.slice(1) });
  },
  load(input, source) {
    const result = parseScene(input);
    if (!result.ok) {
      set({ loadReport: { source, errors: result.errors, warnings: [] } });
      return false;
    }
    get().commitGesture();
    const { doc, past } = get();
    set({
      doc: result.doc,
      past: pushed(past, doc),
      future: [],
      loadReport: result.warnings.length ? { source, errors: [], warnings: result.warnings } : null,
    });
    return true;
  },
  dismissReport() {
    set({ loadReport: null });
  },
}));
