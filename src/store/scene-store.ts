// The store is the only writer of the document. Historic state (the document) is undoable;
// ahistoric state (selection, messages) is not, and changing it never clears redo.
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

export interface SceneState {
  doc: SceneDoc;
  past: SceneDoc[];
  future: SceneDoc[];
  selectedObjectId: string | null;
  loadReport: LoadReport | null;
  /** Applies a document edit `(doc) => doc` as one undo step. */
  apply(edit: (doc: SceneDoc) => SceneDoc): void;
  undo(): void;
  redo(): void;
  select(objectId: string | null): void;
  /** Reads an untrusted document; on any error the current scene stays as it was. */
  load(input: unknown, source: string): boolean;
  dismissReport(): void;
}

export const useScene = create<SceneState>()((set, get) => ({
  doc: loadDemoScene(),
  past: [],
  future: [],
  selectedObjectId: null,
  loadReport: null,
  apply(edit) {
    const { doc, past } = get();
    const next = edit(doc);
    if (next === doc) return;
    set({ doc: next, past: [...past.slice(-HISTORY_LIMIT + 1), doc], future: [] });
  },
  undo() {
    const { doc, past, future } = get();
    const previous = past[past.length - 1];
    if (!previous) return;
    set({ doc: previous, past: past.slice(0, -1), future: [doc, ...future] });
  },
  redo() {
    const { doc, past, future } = get();
    const next = future[0];
    if (!next) return;
    set({ doc: next, past: [...past, doc], future: future.slice(1) });
  },
  select(objectId) {
    set({ selectedObjectId: objectId });
  },
  load(input, source) {
    const result = parseScene(input);
    if (!result.ok) {
      set({ loadReport: { source, errors: result.errors, warnings: [] } });
      return false;
    }
    const { doc, past } = get();
    set({
      doc: result.doc,
      past: [...past.slice(-HISTORY_LIMIT + 1), doc],
      future: [],
      selectedObjectId: null,
      loadReport: result.warnings.length ? { source, errors: [], warnings: result.warnings } : null,
    });
    return true;
  },
  dismissReport() {
    set({ loadReport: null });
  },
}));
