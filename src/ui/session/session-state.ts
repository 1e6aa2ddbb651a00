// The tab's session state (ahistoric: none of it is undone): whether it saves, the two-tab
// conflict, the Recent-scenes list, what storage could not keep or restore, the scenes deleted.
import { create } from 'zustand';
import type { SceneEntry } from '../../io/scene-records';
import type { DeletedScene } from '../../io/scene-storage';

export type Conflict = null | 'open-elsewhere' | 'taken-over';

/** Something about keeping work the user must know: what could not be restored or saved, and where it went. */
export interface StorageNotice {
  id: number;
  message: string;
  /** The notice offers Save file (storage refused) or saving the records kept aside. */
  offer?: 'save-file' | 'save-set-aside';
}

export interface DeletedEntry {
  deleted: DeletedScene;
  name: string;
}

interface SessionState {
  /** Whether this tab saves the open scene: it holds the scene's lock (or the browser has no Web Locks). */
  saving: boolean;
  conflict: Conflict;
  recent: SceneEntry[];
  notices: StorageNotice[];
  /** Scenes deleted from Recent in this session, newest first: each can be put back. */
  deleted: DeletedEntry[];
  /** Where the first scene came from and how long restoring it took (the figure in the README). */
  boot: { source: 'link' | 'autosave' | 'demo'; ms: number } | null;
}

export const useSession = create<SessionState>()(() => ({
  saving: false,
  conflict: null,
  recent: [],
  notices: [],
  deleted: [],
  boot: null,
}));

let nextNotice = 1;

export function addNotice(message: string, offer?: StorageNotice['offer']): void {
  useSession.setState((state) => ({ notices: [...state.notices, { id: nextNotice++, message, offer }] }));
}

export function dismissNotice(id: number): void {
  useSession.setState((state) => ({ notices: state.notices.filter((notice) => notice.id !== id) }));
}
