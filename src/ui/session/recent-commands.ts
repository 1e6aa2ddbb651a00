// What the Recent-scenes list does to a stored scene besides opening it: rename, duplicate, delete
// (undone from the menu or the notice, for the session) and saving the records kept aside. A
// scene another tab has open is left to that tab.
import type { SceneDoc } from '../../engine/schema';
import { parseSceneOffThread } from '../../io/parse-off-thread';
import { copyName, newSceneId } from '../../io/scene-records';
import { deleteScene, readScene, restoreDeletedScene, setAsideRecords, writeScene, type DeletedScene } from '../../io/scene-storage';
import { renameScene } from '../../store/scene-edits';
import { useScene } from '../../store/scene-store';
import { useToast } from '../panels/toast';
import { refreshRecent, storageRefused } from './autosave';
import { useSession } from './session-state';
import { withSceneLock } from './tab-lock';

const say = (message: string, tone: 'info' | 'warning' = 'info', action?: { label: string; run: () => void }) =>
  useToast.getState().show(message, { tone, action, seconds: action ? 10 : 5 });

const nameOf = (id: string) => useSession.getState().recent.find((entry) => entry.id === id)?.name ?? 'the scene';

/** The stored document of scene `id`, or why not, in words. */
async function storedDoc(id: string): Promise<{ doc: SceneDoc; revision: number } | string> {
  const stored = await readScene(id);
  if (stored.status === 'missing') return 'it is no longer stored';
  if (stored.status === 'damaged') return stored.reason;
  const result = await parseSceneOffThread(stored.scene.text);
  return result.ok ? { doc: result.doc, revision: stored.scene.revision } : result.errors[0]!;
}

/** Runs a change of a stored scene, reporting what stopped it; the list is read again after. */
async function changeStored(id: string, verb: string, change: () => Promise<string | null>): Promise<void> {
  const name = nameOf(id);
  try {
    const outcome = await withSceneLock(id, change);
    if (outcome === 'open-elsewhere') say(`“${name}” is open in another tab: ${verb} it there.`, 'warning');
    else if (outcome) say(`Could not ${verb} “${name}”: ${outcome}.`, 'warning');
  } catch (error) {
    storageRefused(error);
  }
  await refreshRecent();
}

export function renameRecent(id: string, name: string): Promise<void> {
  const trimmed = name.trim();
  if (!trimmed) return Promise.resolve();
  // The open scene is renamed as its name field does it: an undo step, then autosaved.
  if (id === useScene.getState().sceneId) {
    useScene.getState().apply((doc) => renameScene(doc, trimmed), 'rename scene');
    return Promise.resolve();
  }
  return changeStored(id, 'rename', async () => {
    const stored = await storedDoc(id);
    if (typeof stored === 'string') return stored;
    const renamed = renameScene(stored.doc, trimmed);
    if (renamed === stored.doc) return null;
    const outcome = await writeScene(id, renamed, stored.revision);
    return outcome.ok ? null : 'it changed while being renamed';
  });
}

/** Stores a copy of scene `id` (the open one as it is now) under a new id, next to it in Recent scenes. */
export async function duplicateRecent(id: string): Promise<void> {
  const { sceneId, doc } = useScene.getState();
  const source = id === sceneId ? doc : await storedDoc(id).then((stored) => (typeof stored === 'string' ? stored : stored.doc), (error) => String(error));
  if (typeof source === 'string') {
    say(`Could not duplicate “${nameOf(id)}”: ${source}.`, 'warning');
    return;
  }
  const name = copyName(source.name, useSession.getState().recent.map((entry) => entry.name));
  try {
    await writeScene(newSceneId(), { ...source, name }, 0);
    say(`Kept a copy, “${name}”, in Recent scenes.`);
  } catch (error) {
    storageRefused(error);
  }
  await refreshRecent();
}

export function deleteRecent(id: string): Promise<void> {
  if (id === useScene.getState().sceneId) return Promise.resolve(); // the open scene is not deleted from under the user
  const name = nameOf(id);
  return changeStored(id, 'delete', async () => {
    const deleted = await deleteScene(id);
    useSession.setState((state) => ({ deleted: [{ deleted, name }, ...state.deleted] }));
    say(`Deleted “${name}”.`, 'info', { label: 'Undo', run: () => void restoreDeleted(deleted) });
    return null;
  });
}

export async function restoreDeleted(deleted: DeletedScene): Promise<void> {
  const entry = useSession.getState().deleted.find((item) => item.deleted === deleted);
  try {
    const restored = await restoreDeletedScene(deleted);
    useSession.setState((state) => ({ deleted: state.deleted.filter((item) => item.deleted !== deleted) }));
    if (restored) say(`Restored “${entry?.name ?? 'the scene'}”.`);
  } catch (error) {
    storageRefused(error);
  }
  await refreshRecent();
}

/** Downloads every record kept aside (damaged or unreadable), as they were stored, in one JSON file. */
export async function saveSetAsideRecords(): Promise<void> {
  const records = await setAsideRecords().catch(() => []);
  if (!records.length) {
    say('No records are kept aside.');
    return;
  }
  const url = URL.createObjectURL(new Blob([JSON.stringify(records, null, 1)], { type: 'application/json' }));
  const link = document.createElement('a');
  link.href = url;
  link.download = 'sway-records-kept-aside.json';
  link.click();
  setTimeout(() => URL.revokeObjectURL(url), 0);
  say(`Saved ${records.length} record${records.length === 1 ? '' : 's'} kept aside to ${link.download}.`);
}
