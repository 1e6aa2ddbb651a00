// The tab's working session: which scene it starts on (a link in the address bar beats the scene
// this tab last had open, which beats the last saved scene, which beats the demo), opening recent
// scenes, copying a link. Everything that reads a document goes through parseScene (in a worker);
// autosave.ts keeps the work.
import { missingModels } from '../../io/model-store';
import { openDb } from '../../io/idb';
import { parseSceneOffThread } from '../../io/parse-off-thread';
import { bootCandidates } from '../../io/scene-records';
import { listScenes, readScene, setAside } from '../../io/scene-storage';
import { decodeSceneHash, formatChars, isSceneHash, makeShareLink } from '../../io/share-link';
import { downloadScene } from '../../io/files';
import type { SceneDoc } from '../../engine/schema';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { useToast } from '../panels/toast';
import { attachFirst, flushAutosave, refreshRecent, rememberRecord, storageRefused, tabScene, watchScene } from './autosave';
import { addNotice, useSession } from './session-state';

export { refreshRecent } from './autosave';
export { resolveConflict } from './autosave';

/** How many saved scenes a tab tries at start before it settles for the demo. */
const BOOT_TRIES = 10;

/** Reads a `#scene=…` link through the one restore path; on any error the scene stays. */
export async function openLink(hash: string, atBoot = false): Promise<boolean> {
  const started = performance.now();
  const decoded = decodeSceneHash(hash);
  // The figure for a refused bomb: decoding is synchronous, so this is all it costs the page.
  performance.mark('sway:link-read', { detail: { ok: decoded.ok, chars: hash.length, ms: performance.now() - started } });
  if (!decoded.ok) {
    useScene.setState({ loadReport: { source: 'the link', errors: [decoded.error], warnings: [] } });
    return false;
  }
  if (!useScene.getState().loadResult(await parseSceneOffThread(decoded.text), 'the link')) return false;
  if (atBoot) useScene.setState({ past: [] });
  await reportMissingModels('the link');
  return true;
}

/** Adds to the load report which custom models this browser lacks (they show as boxes). */
export async function reportMissingModels(source: string): Promise<void> {
  const doc = useScene.getState().doc;
  const missing = await missingModels(doc).catch(() => []);
  if (!missing.length) return;
  const lines = missing.map(
    ({ index, file }) => `objects[${index}].custom: the model “${file}” is not in this browser; it shows as a grey box of its size (add the file with Add model… to see it)`,
  );
  const report = useScene.getState().loadReport;
  if (report?.errors.length) return; // a refused link or file is the news; the scene shown is unchanged
  useScene.setState({ loadReport: { source, errors: [], warnings: [...(report?.warnings ?? []), ...lines] } });
}

/** A record read for opening, or why it cannot be: missing, damaged (then it is set aside). */
async function readForOpening(id: string): Promise<{ ok: true; doc: SceneDoc; revision: number; warnings: string[] } | { ok: false; missing: boolean; reason: string }> {
  const stored = await readScene(id).catch((error: unknown) => {
    storageRefused(error);
    return null;
  });
  if (!stored) return { ok: false, missing: false, reason: 'the browser would not read its storage' };
  if (stored.status === 'missing') return { ok: false, missing: true, reason: 'it is no longer stored (deleted, perhaps in another tab)' };
  const result = stored.status === 'ok' ? await parseSceneOffThread(stored.scene.text) : { ok: false as const, errors: [stored.reason] };
  if (!result.ok) {
    const reason = result.errors.slice(0, 3).join('; ');
    await setAside(id, reason).catch(() => false);
    void refreshRecent();
    return { ok: false, missing: false, reason: `${reason}. The record is kept aside as it was, not overwritten` };
  }
  return { ok: true, doc: result.doc, revision: stored.status === 'ok' ? stored.scene.revision : 0, warnings: result.warnings };
}

/** Opens a Recent-scenes entry as one undo step; the scene left is saved first. */
export async function openRecent(id: string): Promise<void> {
  const name = useSession.getState().recent.find((entry) => entry.id === id)?.name ?? 'the saved scene';
  const source = `“${name}” (autosaved)`;
  const read = await readForOpening(id);
  if (!read.ok) {
    useScene.setState({ loadReport: { source, errors: [`(autosave): ${read.reason}`], warnings: [] } });
    if (read.missing) void refreshRecent();
    return;
  }
  rememberRecord(id, read.doc, read.revision);
  useScene.getState().open({ doc: read.doc, sceneId: id, label: `open “${name}”` });
  useUi.getState().selectObject(null);
  useScene.setState({ loadReport: read.warnings.length ? { source, errors: [], warnings: read.warnings } : null });
  await reportMissingModels(source);
}

/** Reopens the scene this tab last had open, else the last saved one that can be read; false if none. */
async function restoreSavedScene(): Promise<boolean> {
  const { entries, problems } = await listScenes().catch((error: unknown) => {
    storageRefused(error);
    return { entries: [], problems: [] };
  });
  useSession.setState({ recent: entries });
  for (const problem of problems) addNotice(problem, 'save-set-aside');
  const tabId = tabScene();
  for (const id of bootCandidates(tabId, entries).slice(0, BOOT_TRIES)) {
    const name = entries.find((entry) => entry.id === id)?.name ?? 'the scene this tab had open';
    const read = await readForOpening(id);
    if (!read.ok) {
      if (!read.missing) addNotice(`Sway could not restore “${name}”: ${read.reason}.`, 'save-set-aside');
      else if (id === tabId) addNotice(`The scene this tab had open is no longer stored (deleted, perhaps in another tab), so Sway opened the last one saved.`);
      continue;
    }
    rememberRecord(id, read.doc, read.revision);
    useScene.getState().reset(read.doc, id);
    void reportMissingModels(`“${read.doc.name}” (autosaved)`);
    return true;
  }
  return false;
}

export async function copyLink(): Promise<void> {
  const doc = useScene.getState().doc;
  const toast = useToast.getState();
  const link = makeShareLink(doc, location.href);
  if (!link.ok) {
    toast.show(link.error, { tone: 'warning', seconds: 10, action: { label: 'Save file', run: () => downloadScene(doc) } });
    return;
  }
  const customs = doc.objects.filter((o) => o.model === 'custom').length;
  const note = customs ? ` Models you added travel by file: the receiver sees ${customs === 1 ? 'one as a box' : `${customs} as boxes`} unless they add ${customs === 1 ? 'it' : 'them'} too.` : '';
  try {
    await navigator.clipboard.writeText(link.url);
    toast.show(`Link copied: ${formatChars(link.url.length)}.${note}`, { seconds: note ? 8 : 5 });
  } catch {
    toast.show(`The clipboard refused the link (${formatChars(link.url.length)}); copy it from here.${note}`, { tone: 'warning', detail: link.url, seconds: 20 });
  }
}

let booted = false;

/** Starts the session once: picks the first scene, then autosaves every change. */
export async function bootSession(): Promise<void> {
  if (booted) return;
  booted = true;
  const started = performance.now();
  let source: 'link' | 'autosave' | 'demo' = 'demo';

  window.addEventListener('pagehide', flushAutosave);
  document.addEventListener('visibilitychange', () => document.visibilityState === 'hidden' && flushAutosave());
  window.addEventListener('hashchange', () => {
    if (isSceneHash(location.hash)) void openLink(location.hash).then(clearHash);
  });

  // The demo a tab starts on is not a record until it changes.
  const first = useScene.getState();
  rememberRecord(first.sceneId, first.doc, 0, false);
  watchScene();

  const storage = await openDb().catch((error: unknown) => {
    storageRefused(error);
    return null;
  });
  if (storage?.newerVersion) {
    addNotice(
      `This browser holds scenes saved by a newer version of Sway (storage version ${storage.newerVersion}), which this version cannot read. They are left untouched for that version; work made here is kept apart from them.`,
    );
  }
  // The link wins; once read it leaves the address bar, so a reload reopens the linked scene's own
  // record (with any edits) rather than the link's original.
  const linked = isSceneHash(location.hash) && (await openLink(location.hash, true));
  if (isSceneHash(location.hash)) clearHash();
  if (linked) source = 'link';
  else if (storage && (await restoreSavedScene())) source = 'autosave';
  if (useScene.getState().sceneId === first.sceneId) await attachFirst(first.sceneId);

  const ms = performance.now() - started;
  useSession.setState({ boot: { source, ms } });
  performance.mark('sway:scene-ready', { detail: { source, ms, sinceNavigation: performance.now() } });
  void refreshRecent();
}

function clearHash(): void {
  history.replaceState(null, '', location.pathname + location.search);
}
