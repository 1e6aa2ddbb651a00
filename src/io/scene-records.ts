// The rules of keeping work (shared/DESIGN.md, "Keeping work"), as pure functions: what a stored
// scene record and its Recent-scenes entry look like, when a write goes ahead and when it is
// refused, which record a tab reopens. scene-storage.ts runs them inside IndexedDB transactions;
// the session decides with them which record to write. Nothing here touches a browser API.
import { z } from 'zod/mini';
import { issueText } from './issue-messages';
import { LIMITS, type SceneDoc } from '../engine/schema';
import { MAX_DOCUMENT_BYTES } from './restore';

/** A scene's Recent-scenes entry: what the menu shows, without the document's text. */
export interface SceneEntry {
  id: string;
  name: string;
  /** Epoch milliseconds of the last save (this browser's clock: shown, never used for order). */
  savedAt: number;
  /** Grows by one at every write of this record; a write based on an older one is refused. */
  revision: number;
  /** The database's write counter at the last save: the order of Recent scenes, whatever the clock says. */
  seq: number;
  objects?: number;
  clips?: number;
}

export const newSceneId = () => `s-${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`;

const count = z.int().check(z.minimum(0), z.maximum(1e7));
// Records written before revisions existed (database version 2) have neither revision nor seq.
const entrySchema = z.object({
  id: z.string().check(z.minLength(1), z.maxLength(200)),
  name: z.string().check(z.maxLength(LIMITS.nameLength * 4)),
  savedAt: z.number().check(z.refine(Number.isFinite, 'expected a finite number')),
  revision: z._default(count, 0),
  seq: z._default(count, 0),
  objects: z.optional(count),
  clips: z.optional(count),
});

export type Checked<T> = { ok: true; value: T } | { ok: false; reason: string };

const describe = (value: unknown) =>
  value === null ? 'null' : Array.isArray(value) ? 'a list' : typeof value === 'string' ? 'text' : typeof value === 'object' ? 'an object' : `${typeof value} ${String(value).slice(0, 40)}`;

const FIELD_WORDS: Record<string, string> = { id: 'its id', name: 'its name', savedAt: 'its save time', revision: 'its revision', seq: 'its save order', objects: 'its object count', clips: 'its clip count' };

/** A Recent-scenes entry read from storage, validated like a scene file (it may be anything). */
export function checkEntry(raw: unknown): Checked<SceneEntry> {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return { ok: false, reason: `the entry is ${describe(raw)}, not a scene entry` };
  const parsed = entrySchema.safeParse(raw, { reportInput: true });
  if (parsed.success) return { ok: true, value: stripUnknown(parsed.data) };
  const issue = parsed.error.issues[0]!;
  const field = String(issue.path[0] ?? '');
  const value = (raw as Record<string, unknown>)[field];
  return { ok: false, reason: `${FIELD_WORDS[field] ?? field} is ${value === undefined ? 'missing' : describe(value)} (${issueText(issue)})` };
}

function stripUnknown(entry: z.infer<typeof entrySchema>): SceneEntry {
  const { id, name, savedAt, revision, seq, objects, clips } = entry;
  return { id, name, savedAt, revision, seq, ...(objects === undefined ? {} : { objects }), ...(clips === undefined ? {} : { clips }) };
}

/** What a tab needs of a stored record to open it: its text (of a size a scene may be) and revision. */
export interface StoredScene {
  text: string;
  revision: number;
  name: string | null;
}

/**
 * A scene record read from storage. Only its text must be sound to open it: a record whose other
 * fields are damaged still opens (its writes then go to a copy, see decideWrite).
 */
export function checkRecord(raw: unknown): Checked<StoredScene> {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return { ok: false, reason: `the record is ${describe(raw)}, not a scene record` };
  const { text, revision, name } = raw as { text?: unknown; revision?: unknown; name?: unknown };
  if (typeof text !== 'string') return { ok: false, reason: `its document is ${text === undefined ? 'missing' : describe(text)}, not JSON text` };
  // A UTF-16 length over the byte limit is over it in UTF-8 as well.
  if (text.length > MAX_DOCUMENT_BYTES) return { ok: false, reason: `its document is ${(text.length / 1048576).toFixed(1)} MB, more than the ${MAX_DOCUMENT_BYTES / 1048576} MB a scene may be` };
  return { ok: true, value: { text, revision: count.safeParse(revision).data ?? 0, name: typeof name === 'string' ? name.slice(0, LIMITS.nameLength) : null } };
}

/**
 * A Recent-scenes entry that failed checkEntry, rebuilt from its scene record where that record
 * can be opened: each field from whichever of the two holds a sound one.
 */
export function repairEntry(rawEntry: unknown, rawRecord: unknown, id: string): Checked<SceneEntry> {
  const record = checkRecord(rawRecord);
  if (!record.ok) return record;
  const field = <T>(key: keyof typeof entrySchema.shape, fallback: T): T => {
    for (const source of [rawEntry, rawRecord]) {
      const value = typeof source === 'object' && source !== null ? (source as Record<string, unknown>)[key] : undefined;
      if (value === undefined) continue;
      const parsed = entrySchema.shape[key].safeParse(value);
      if (parsed.success && parsed.data !== undefined) return parsed.data as T;
    }
    return fallback;
  };
  return {
    ok: true,
    value: stripUnknown({ id, name: field('name', 'Untitled (name lost)'), savedAt: field('savedAt', 0), revision: field('revision', 0), seq: field('seq', 0), objects: field('objects', undefined), clips: field('clips', undefined) }),
  };
}

export type WriteDecision = { write: true; revision: number } | { write: false; why: 'newer' | 'damaged'; storedRevision?: number };

/**
 * Whether a tab that last read or wrote revision `baseRevision` of a record may write it now, given
 * what is stored: never over a newer revision (another tab saved since), never over a record that
 * cannot be read (it is kept for the user, not replaced). A record that is gone (deleted elsewhere)
 * is written again: the tab's work is the only copy.
 */
export function decideWrite(stored: unknown, baseRevision: number): WriteDecision {
  if (stored === undefined) return { write: true, revision: baseRevision + 1 };
  const checked = checkEntry(stored);
  if (!checked.ok) return { write: false, why: 'damaged' };
  if (checked.value.revision > baseRevision) return { write: false, why: 'newer', storedRevision: checked.value.revision };
  return { write: true, revision: checked.value.revision + 1 };
}

/** Recent scenes, last saved first: by the database's write order, then (for old records) by time. */
export function recentOrder<T extends Pick<SceneEntry, 'seq' | 'savedAt'>>(entries: readonly T[]): T[] {
  return [...entries].sort((a, b) => b.seq - a.seq || b.savedAt - a.savedAt);
}

/** The records a tab tries at start, in order: the one this tab last had open, then the others, last saved first. */
export function bootCandidates(tabSceneId: string | null, entries: readonly SceneEntry[]): string[] {
  const ordered = recentOrder(entries).map((entry) => entry.id);
  return tabSceneId ? [tabSceneId, ...ordered.filter((id) => id !== tabSceneId)] : ordered;
}

/** What this tab knows of a record: the document it last read from or wrote to it, and that revision. */
export interface KnownRecord {
  doc: SceneDoc;
  revision: number;
}

/** Whether the scene `sceneId` showing `doc` has changes its record does not hold. */
export const hasUnsavedChanges = (known: ReadonlyMap<string, KnownRecord>, sceneId: string, doc: SceneDoc) => known.get(sceneId)?.doc !== doc;

/** The open scene as the store holds it: a document and the id of the record it is saved as. */
export interface OpenScenePair {
  sceneId: string;
  doc: SceneDoc;
}

export interface AutosavePlan {
  /** The scene left, to write now (before anything else) because it has unsaved changes. */
  saveLeft: OpenScenePair | null;
  /** The record to hold the lock of, when the open scene changed. */
  attach: string | null;
  /** Whether the open scene needs a (debounced) save. */
  schedule: boolean;
}

/**
 * What autosave does when the store goes from `previous` to `next`: a document is only ever written
 * under the id it travels with, only when its record does not hold it already, and a scene left
 * is saved before the next is attached.
 */
export function autosavePlan(previous: OpenScenePair, next: OpenScenePair, known: ReadonlyMap<string, KnownRecord>): AutosavePlan {
  const schedule = hasUnsavedChanges(known, next.sceneId, next.doc);
  if (next.sceneId === previous.sceneId) return { saveLeft: null, attach: null, schedule: schedule && next.doc !== previous.doc };
  return { saveLeft: hasUnsavedChanges(known, previous.sceneId, previous.doc) ? { sceneId: previous.sceneId, doc: previous.doc } : null, attach: next.sceneId, schedule };
}

/** A name for a copy of `name` that no entry in `taken` has: "Keep A (copy)", "Keep A (copy 2)" … */
export function copyName(name: string, taken: Iterable<string>): string {
  const names = new Set(taken);
  const stem = name.replace(/ \(copy(?: \d+)?\)$/, '').slice(0, LIMITS.nameLength - 12);
  for (let n = 1; ; n++) {
    const candidate = `${stem} (copy${n === 1 ? '' : ` ${n}`})`;
    if (!names.has(candidate)) return candidate;
  }
}

/** Whether a save time lies ahead of this browser's clock (more than a minute: clocks drift). */
export const isFutureDated = (savedAt: number, now: number) => savedAt > now + 60_000;
