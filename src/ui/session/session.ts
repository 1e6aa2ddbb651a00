// The tab's working session: which scene it starts on (a link in the address bar beats the
// autosave, which beats the demo), autosaving the document, the recent scenes, copying a link and
// the one-tab-per-scene lock. Everything that reads a document goes through parseScene (in a worker).
import { create } from 'zustand';
import type { SceneDoc } from '../../engine/schema';
import { debounced, loadSceneRecord, newSceneId, recentScenes, saveScene, type RecentScene } from '../../io/autosave';
import { missingModels } from '../../io/model-store';
import { parseSceneOffThread } from '../../io/parse-off-thread';
import { decodeSceneHash, formatChars, isSceneHash, makeShareLink } from '../../io/share-link';
import { downloadScene } from '../../io/files';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { useToast } from '../panels/toast';
import { TabLock } from './tab-lock';

const AUTOSAVE_WAIT_MS = 500;

export type Conflict = null | 'open-elsewhere' | 'taken-over';

interface SessionState {
  sceneId: string;
  /** Whether this tab autosaves: it holds the scene's lock (or the browser has no Web Locks). */
  saving: boolean;
  conflict: Conflict;
  recent: RecentScene[];
  /** Where the first scene came from and how long restoring it took (the figure in the README). */
  boot: { source: 'link' | 'autosave' | 'demo'; ms: number } | null;
}

export const useSession = create<SessionState>()(() => ({
  sceneId: newSceneId(),
  saving: false,
  conflict: null,
  recent: [],
  boot: null,
}));

const lock = new TabLock(() => useSession.setState({ saving: false, conflict: 'taken-over' }));

const saver = debounced(() => {
  const { saving, sceneId } = useSession.getState();
  if (!saving) return;
  saveScene(sceneId, useScene.getState().doc).then(refreshRecent, () => undefined);
}, AUTOSAVE_WAIT_MS);

export function refreshRecent(): void {
  recentScenes().then((recent) => useSession.setState({ recent }), () => undefined);
}

/** Puts a restored document in place with no undo history (it is a new session of it). */
function replaceDocument(doc: SceneDoc): void {
  useScene.getState().commitGesture();
  useScene.setState({ doc, past: [], future: [], gestureBase: null, gestureStart: null });
  useUi.getState().selectObject(null);
}

/** Switches autosave to scene record `id`, warning if another tab is editing it. */
async function attach(id: string): Promise<void> {
  saver.flush();
  useSession.setState({ sceneId: id, saving: false, conflict: null });
  const outcome = await lock.acquire(id);
  if (useSession.getState().sceneId !== id) return;
  if (outcome === 'taken-elsewhere') useSession.setState({ conflict: 'open-elsewhere' });
  else useSession.setState({ saving: true });
}

/** The user's answer to "this scene is open in another tab". */
export async function resolveConflict(choice: 'take-over' | 'copy'): Promise<void> {
  const { sceneId } = useSession.getState();
  if (choice === 'copy') {
    await attach(newSceneId());
    saver.schedule();
    return;
  }
  await lock.acquire(sceneId, true);
  useSession.setState({ saving: true, conflict: null });
  saver.schedule();
}

// The document before the latest change: when that change was opening another scene, this is
// the last state of the scene it replaced, which its own record must keep.
let docBeforeLatestChange: SceneDoc | null = null;

/** A document just opened from a file or link starts a scene record of its own. */
export function startNewSceneRecord(): void {
  const { sceneId, saving } = useSession.getState();
  if (saver.pending) {
    saver.cancel();
    if (saving && docBeforeLatestChange) void saveScene(sceneId, docBeforeLatestChange).catch(() => undefined);
  }
  void attach(newSceneId()).then(() => saver.schedule());
}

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
  startNewSceneRecord();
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

export async function openRecent(id: string): Promise<void> {
  const record = await loadSceneRecord(id).catch(() => undefined);
  const source = record ? `“${record.name}” (autosaved)` : 'the autosaved scene';
  const result = record ? await parseSceneOffThread(record.text) : { ok: false as const, errors: ['(autosave): this scene is no longer stored'] };
  if (!result.ok) {
    useScene.setState({ loadReport: { source, errors: result.errors, warnings: [] } });
    return;
  }
  saver.flush();
  replaceDocument(result.doc);
  useScene.setState({ loadReport: result.warnings.length ? { source, errors: [], warnings: result.warnings } : null });
  await attach(id);
  await reportMissingModels(source);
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

  window.addEventListener('pagehide', () => saver.flush());
  document.addEventListener('visibilitychange', () => document.visibilityState === 'hidden' && saver.flush());
  window.addEventListener('hashchange', () => {
    if (isSceneHash(location.hash)) void openLink(location.hash).then(clearHash);
  });

  // The link wins; once read it leaves the address bar, so a reload restores the autosave
  // (which by then holds the linked scene and any edits) rather than the link's original.
  // A link that cannot be read is reported, and the tab goes on as if it had none.
  const linked = isSceneHash(location.hash) && (await openLink(location.hash, true));
  if (isSceneHash(location.hash)) clearHash();
  if (linked) {
    source = 'link';
  } else {
    const [latest] = await recentScenes().catch(() => []);
    const record = latest ? await loadSceneRecord(latest.id).catch(() => undefined) : undefined;
    const result = record ? await parseSceneOffThread(record.text) : null;
    if (record && result?.ok) {
      source = 'autosave';
      replaceDocument(result.doc);
      await attach(record.id);
      void reportMissingModels(`“${record.name}” (autosaved)`);
    } else {
      await attach(useSession.getState().sceneId);
    }
  }
  const ms = performance.now() - started;
  useSession.setState({ boot: { source, ms } });
  performance.mark('sway:scene-ready', { detail: { source, ms, sinceNavigation: performance.now() } });
  refreshRecent();

  useScene.subscribe((state, previous) => {
    if (state.doc === previous.doc) return;
    docBeforeLatestChange = previous.doc;
    saver.schedule();
  });
}

function clearHash(): void {
  history.replaceState(null, '', location.pathname + location.search);
}
