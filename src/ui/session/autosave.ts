// Autosave: the open scene is written to its own record (the id the document travels with in the
// scene store), only after it changed; switching scenes first saves the one left. Every write and
// lock change runs through one queue, in the order asked. A write this tab may not make (another
// tab has the scene, or saved it since, or its record is damaged) is never forced: the work goes
// to a copy of its own, and the user is told.
import type { SceneDoc } from '../../engine/schema';
import { parseSceneOffThread } from '../../io/parse-off-thread';
import { autosavePlan, copyName, hasUnsavedChanges, newSceneId, type KnownRecord } from '../../io/scene-records';
import { listScenes, readScene, setAside, writeScene } from '../../io/scene-storage';
import { useScene } from '../../store/scene-store';
import { useToast } from '../panels/toast';
import { addNotice, useSession } from './session-state';
import { debounced } from './debounced';
import { TabLock } from './tab-lock';

const AUTOSAVE_WAIT_MS = 500;
/** This tab's open scene, in sessionStorage: what a reload of this tab reopens. */
export const TAB_SCENE_KEY = 'sway:tab-scene';

/** What this tab knows of each record it read or wrote: the document it holds and its revision. */
const known = new Map<string, KnownRecord>();

/** The records this tab has read or written: the scenes a reload of the tab can come back to. */
const storedIds = new Set<string>();

/**
 * Notes that record `sceneId` holds `doc` at `revision` (it was just read), so opening it writes
 * nothing; `inStorage` false for the demo a tab starts on, which is no record until it changes.
 */
export function rememberRecord(sceneId: string, doc: SceneDoc, revision: number, inStorage = true): void {
  known.set(sceneId, { doc, revision });
  if (inStorage) storedIds.add(sceneId);
}

let queue: Promise<unknown> = Promise.resolve();
function enqueue<T>(job: () => Promise<T>): Promise<T> {
  const run = queue.then(job);
  queue = run.catch(() => undefined);
  return run;
}

/** Resolves once every write and lock change asked for so far has run. */
export const settled = () => enqueue(async () => undefined);

const lock = new TabLock((sceneId) => void enqueue(() => onLockLost(sceneId)));
const locksSupported = () => typeof navigator !== 'undefined' && !!navigator.locks;
const mayWrite = (sceneId: string) => !locksSupported() || lock.current === sceneId;

function rememberTabScene(sceneId: string): void {
  try {
    sessionStorage.setItem(TAB_SCENE_KEY, sceneId);
  } catch {
    // No sessionStorage: a reload opens the last saved scene instead.
  }
}

export function tabScene(): string | null {
  try {
    return sessionStorage.getItem(TAB_SCENE_KEY);
  } catch {
    return null;
  }
}

let refusalSaid = false;

/** Why the browser refused to store, in words. */
export function describeStorageError(error: unknown): string {
  const name = (error as DOMException | undefined)?.name;
  if (name === 'QuotaExceededError') return 'its storage for this site is full';
  if (name === 'SecurityError' || name === 'InvalidStateError') return 'storage is turned off for this site (a private window does this)';
  const message = error instanceof Error ? error.message : String(error);
  return message ? `the browser said: ${message.slice(0, 200)}` : 'for no reason it gave';
}

/** Says once per session that storage refused the work, and offers Save file. */
export function storageRefused(error: unknown): void {
  if (refusalSaid) return;
  refusalSaid = true;
  addNotice(`This browser is not keeping your work: ${describeStorageError(error)}. Save file keeps the scene; Sway goes on trying to store it.`, 'save-file');
}

export function refreshRecent(): Promise<void> {
  return listScenes().then(
    ({ entries, problems }) => {
      useSession.setState({ recent: entries });
      for (const problem of problems) addNotice(problem, 'save-set-aside');
    },
    () => undefined,
  );
}

async function attach(sceneId: string): Promise<void> {
  useSession.setState({ saving: false, conflict: null });
  const outcome = await lock.acquire(sceneId);
  if (useScene.getState().sceneId !== sceneId) return; // switched again: the next job attaches
  if (storedIds.has(sceneId)) rememberTabScene(sceneId);
  if (outcome === 'taken-elsewhere') useSession.setState({ conflict: 'open-elsewhere' });
  else useSession.setState({ saving: true });
}

async function writeRecord(sceneId: string, doc: SceneDoc): Promise<void> {
  if (!hasUnsavedChanges(known, sceneId, doc)) return;
  if (!mayWrite(sceneId)) return keepAsCopy(sceneId, doc, useSession.getState().conflict === 'taken-over' ? 'taken-over' : 'open-elsewhere');
  let outcome;
  try {
    outcome = await writeScene(sceneId, doc, known.get(sceneId)?.revision ?? 0);
  } catch (error) {
    storageRefused(error);
    return;
  }
  if (!outcome.ok) return keepAsCopy(sceneId, doc, outcome.why);
  rememberRecord(sceneId, doc, outcome.revision);
  if (useScene.getState().sceneId === sceneId) rememberTabScene(sceneId);
  void refreshRecent();
}

type CopyReason = 'open-elsewhere' | 'taken-over' | 'newer' | 'damaged' | 'before-take-over' | 'chosen';

const COPY_NOTICES: Record<Exclude<CopyReason, 'chosen'>, (name: string, copy: string) => string> = {
  'open-elsewhere': (name, copy) => `“${name}” is open in another tab, so your changes here went into a copy, “${copy}”, which this tab saves from now on.`,
  'taken-over': (name, copy) => `“${name}” is now being edited in another tab. This tab's unsaved changes were kept as a copy, “${copy}”, which it goes on saving.`,
  newer: (name, copy) => `“${name}” was saved in another tab after this tab read it, so this tab did not write over it: its changes were kept as a copy, “${copy}”.`,
  'before-take-over': (name, copy) => `Before taking “${name}” over, this tab's unsaved changes were kept as a copy, “${copy}”.`,
  damaged: (name, copy) => `The stored “${name}” could not be read, so it was left as it is and this tab's work was saved as a copy, “${copy}”.`,
};

// While the store retargets the open scene to its copy, the subscription leaves the switch alone
// (the scene "left" is the one that may not be written).
let retargeting = false;

/**
 * Keeps `doc` (the work on record `sceneId`, which this tab may not write) as a new record. If it
 * is the open scene, the tab goes on working on the copy unless `stay`; otherwise the copy is only stored.
 */
async function keepAsCopy(sceneId: string, doc: SceneDoc, why: CopyReason, stay = false): Promise<void> {
  // A scene renamed since it was stored keeps the user's name, unless another scene has it.
  const taken = new Set(useSession.getState().recent.map((entry) => entry.name));
  const storedName = known.get(sceneId)?.doc.name ?? doc.name;
  taken.add(storedName);
  const name = taken.has(doc.name) ? copyName(doc.name, taken) : doc.name;
  const copyId = newSceneId();
  if (!stay && useScene.getState().sceneId === sceneId) {
    retargeting = true;
    try {
      useScene.getState().retarget(sceneId, copyId, name);
    } finally {
      retargeting = false;
    }
    await attach(copyId);
    const { sceneId: open, doc: copy } = useScene.getState();
    if (open === copyId) await writeRecord(copyId, copy);
  } else {
    const copy = { ...doc, name };
    try {
      const outcome = await writeScene(copyId, copy, 0);
      if (outcome.ok) rememberRecord(copyId, copy, outcome.revision);
    } catch (error) {
      storageRefused(error);
      return;
    }
    void refreshRecent();
  }
  if (why === 'chosen') useToast.getState().show(`Working on a copy, “${name}”.`);
  else addNotice(COPY_NOTICES[why](storedName, name));
}

async function onLockLost(sceneId: string): Promise<void> {
  const { sceneId: open, doc } = useScene.getState();
  if (open !== sceneId) return;
  useSession.setState({ saving: false, conflict: 'taken-over' });
  if (hasUnsavedChanges(known, sceneId, doc)) {
    saver.cancel();
    await keepAsCopy(sceneId, doc, 'taken-over');
  }
}

const saveOpenScene = () =>
  enqueue(() => {
    const { sceneId, doc } = useScene.getState();
    return writeRecord(sceneId, doc);
  });

const saver = debounced(() => void saveOpenScene(), AUTOSAVE_WAIT_MS);

/** Writes the open scene now if a save is waiting (the page is being hidden or closed). */
export const flushAutosave = () => saver.flush();

/** Autosaves every change of the open scene from now on; returns the unsubscribe. */
export function watchScene(): () => void {
  return useScene.subscribe((state, previous) => {
    if (retargeting || (state.doc === previous.doc && state.sceneId === previous.sceneId)) return;
    const plan = autosavePlan(previous, state, known);
    if (plan.attach) {
      const { saveLeft, attach: next } = plan;
      saver.cancel();
      if (saveLeft) void enqueue(() => writeRecord(saveLeft.sceneId, saveLeft.doc));
      // What a reload reopens is the scene this tab switched to, at once: not only once the writes
      // queued before it (the scene left) have landed.
      if (storedIds.has(next)) rememberTabScene(next);
      void enqueue(() => attach(next));
    }
    if (plan.schedule) saver.schedule();
  });
}

/** Attaches the tab to the scene it starts on (the subscription is not yet watching). */
export const attachFirst = (sceneId: string) => enqueue(() => attach(sceneId));

/** The user's answer to "this scene is open in another tab". */
export function resolveConflict(choice: 'take-over' | 'copy'): Promise<void> {
  saver.cancel();
  return enqueue(async () => {
    const { sceneId, doc } = useScene.getState();
    if (choice === 'copy') return keepAsCopy(sceneId, doc, 'chosen');
    if (hasUnsavedChanges(known, sceneId, doc)) await keepAsCopy(sceneId, doc, 'before-take-over', true);
    await lock.acquire(sceneId, true);
    useSession.setState({ saving: true, conflict: null });
    await loadNewestSaved(sceneId);
  });
}

/** Taking a scene over: the other tab may have saved it since this tab read it; show that version. */
async function loadNewestSaved(sceneId: string): Promise<void> {
  const stored = await readScene(sceneId).catch(() => null);
  if (!stored || stored.status === 'missing') return;
  if (stored.status === 'damaged') return keepDamagedAside(sceneId, stored.reason);
  if (stored.scene.revision === known.get(sceneId)?.revision) return;
  const result = await parseSceneOffThread(stored.scene.text);
  if (!result.ok) return keepDamagedAside(sceneId, result.errors.join('; '));
  rememberRecord(sceneId, result.doc, stored.scene.revision);
  if (useScene.getState().sceneId !== sceneId) return;
  useScene.getState().apply(() => result.doc, 'load the version saved in the other tab');
  useToast.getState().show('Loaded the latest version saved in the other tab (Undo shows this tab’s).', { seconds: 6 });
}

async function keepDamagedAside(sceneId: string, reason: string): Promise<void> {
  await setAside(sceneId, reason).catch(() => false);
  known.delete(sceneId);
  saver.schedule();
  addNotice(`The stored version of this scene could not be read (${reason}); it is kept aside, and this tab's version is saved in its place.`, 'save-set-aside');
}
