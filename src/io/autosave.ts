// Autosave: every scene a user works on is kept in IndexedDB under its own record, so a reload
// restores it and older ones stay reachable from "Recent scenes". The text goes back through
// parseScene when restored, like any file.
import type { SceneDoc } from '../engine/schema';
import { idbDeleteTogether, idbGet, idbGetAll, idbPutTogether, SCENE_LIST, SCENES } from './idb';

export interface SceneRecord {
  id: string;
  name: string;
  /** Epoch milliseconds of the last save. */
  savedAt: number;
  /** The document as JSON text. */
  text: string;
}

export type RecentScene = Omit<SceneRecord, 'text'>;

/** How many autosaved scenes are kept; older ones are dropped. */
export const MAX_RECENT = 20;

export const newSceneId = () => `s-${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`;

export async function saveScene(id: string, doc: SceneDoc): Promise<void> {
  const listed: RecentScene = { id, name: doc.name, savedAt: Date.now() };
  await idbPutTogether([
    [SCENES, { ...listed, text: JSON.stringify(doc) } satisfies SceneRecord],
    [SCENE_LIST, listed],
  ]);
}

export const loadSceneRecord = (id: string) => idbGet<SceneRecord>(SCENES, id);

/** Autosaved scenes, newest first (their text left out); prunes past MAX_RECENT. */
export async function recentScenes(): Promise<RecentScene[]> {
  const all = (await idbGetAll<RecentScene>(SCENE_LIST)).sort((a, b) => b.savedAt - a.savedAt);
  await Promise.all(all.slice(MAX_RECENT).map((record) => idbDeleteTogether([SCENES, SCENE_LIST], record.id)));
  return all.slice(0, MAX_RECENT).map(({ id, name, savedAt }) => ({ id, name, savedAt }));
}

/** Runs `save` at most once per `wait` ms after the last call; `flush` runs a pending one now. */
export function debounced(save: () => void, wait: number) {
  let timer: ReturnType<typeof setTimeout> | null = null;
  return {
    schedule() {
      if (timer) clearTimeout(timer);
      timer = setTimeout(() => {
        timer = null;
        save();
      }, wait);
    },
    flush() {
      if (!timer) return;
      clearTimeout(timer);
      timer = null;
      save();
    },
    cancel() {
      if (timer) clearTimeout(timer);
      timer = null;
    },
    get pending() {
      return timer !== null;
    },
  };
}
