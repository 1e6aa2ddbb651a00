// The app's one IndexedDB database: autosaved scenes and the models users bring. Raw IndexedDB
// (a few stores, a handful of calls) rather than a wrapper library.
const DB_NAME = 'sway';
/**
 * Where this version keeps its work when the browser holds a `sway` database of a newer version
 * (a newer Sway was opened here, then this one): that database is left as it is, unread.
 */
const ALONGSIDE_NEWER_DB_NAME = 'sway-alongside-newer';
const DB_VERSION = 3;
export const SCENES = 'scenes';
/** Version 2: each scene's entry alone, so listing Recent scenes reads no scene text (a scene at the clip limit is 5 MB). */
export const SCENE_LIST = 'scene-list';
export const MODELS = 'models';
/** Version 3: records that could not be read, kept for the user rather than overwritten or lost. */
export const SET_ASIDE = 'set-aside';
/** Version 3: the write counter that orders Recent scenes whatever the clock says. */
export const META = 'meta';

export interface OpenedDb {
  db: IDBDatabase;
  /** The version of a newer Sway's database found in this browser (left unread), if any. */
  newerVersion: number | null;
}

let opening: Promise<OpenedDb> | null = null;

function open(name: string): Promise<IDBDatabase> {
  return new Promise<IDBDatabase>((resolve, reject) => {
    const request = indexedDB.open(name, DB_VERSION);
    request.onupgradeneeded = () => {
      const db = request.result;
      const upgrade = request.transaction!;
      if (!db.objectStoreNames.contains(SCENES)) db.createObjectStore(SCENES, { keyPath: 'id' });
      if (!db.objectStoreNames.contains(MODELS)) db.createObjectStore(MODELS, { keyPath: 'hash' });
      if (!db.objectStoreNames.contains(SET_ASIDE)) db.createObjectStore(SET_ASIDE, { autoIncrement: true });
      if (!db.objectStoreNames.contains(META)) db.createObjectStore(META);
      if (!db.objectStoreNames.contains(SCENE_LIST)) {
        const list = db.createObjectStore(SCENE_LIST, { keyPath: 'id' });
        // From version 1: list the scenes saved before (a record of the wrong shape is listed as
        // it is, and the list's validation deals with it).
        const cursor = upgrade.objectStore(SCENES).openCursor();
        cursor.onsuccess = () => {
          if (!cursor.result) return;
          const value = cursor.result.value as Record<string, unknown>;
          if (value && typeof value === 'object') list.put({ id: value.id, name: value.name, savedAt: value.savedAt });
          cursor.result.continue();
        };
      }
    };
    request.onsuccess = () => {
      const db = request.result;
      // A newer Sway in another tab wants to upgrade the database: let it (this tab's next write reopens).
      db.onversionchange = () => {
        db.close();
        opening = null;
      };
      resolve(db);
    };
    request.onerror = () => reject(request.error ?? new Error('IndexedDB could not be opened'));
    request.onblocked = () => reject(new Error('an older Sway in another tab keeps the database open (close that tab, then reload)'));
  });
}

/** The database's version as it stands, without upgrading it. */
function storedVersion(name: string): Promise<number> {
  return new Promise((resolve) => {
    const request = indexedDB.open(name);
    request.onsuccess = () => {
      resolve(request.result.version);
      request.result.close();
    };
    request.onerror = () => resolve(NaN);
  });
}

export function openDb(): Promise<OpenedDb> {
  if (!opening) {
    opening = (async () => {
      if (typeof indexedDB === 'undefined') throw new Error('this browser has no IndexedDB');
      try {
        return { db: await open(DB_NAME), newerVersion: null };
      } catch (error) {
        if ((error as DOMException)?.name !== 'VersionError') throw error;
        return { db: await open(ALONGSIDE_NEWER_DB_NAME), newerVersion: await storedVersion(DB_NAME) };
      }
    })();
    opening.catch(() => (opening = null));
  }
  return opening;
}

const database = async () => (await openDb()).db;

export const done = <T>(request: IDBRequest<T>) =>
  new Promise<T>((resolve, reject) => {
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });

export async function idbGet<T>(store: string, key: IDBValidKey): Promise<T | undefined> {
  const db = await database();
  return done(db.transaction(store, 'readonly').objectStore(store).get(key)) as Promise<T | undefined>;
}

export async function idbGetAll<T>(store: string): Promise<T[]> {
  const db = await database();
  return done(db.transaction(store, 'readonly').objectStore(store).getAll()) as Promise<T[]>;
}

export async function idbPut(store: string, value: unknown): Promise<void> {
  const db = await database();
  await done(db.transaction(store, 'readwrite').objectStore(store).put(value));
}

export const committed = (transaction: IDBTransaction) =>
  new Promise<void>((resolve, reject) => {
    transaction.oncomplete = () => resolve();
    transaction.onerror = () => reject(transaction.error);
    transaction.onabort = () => reject(transaction.error ?? new Error('IndexedDB transaction aborted'));
  });

/**
 * Runs `body` in one transaction over `stores` (all its writes happen, or none) and resolves with
 * what it returns once the transaction has committed. `body` reads with callbacks, not awaits, so
 * the transaction stays open between a read and the write that depends on it.
 */
export async function inTransaction<T>(stores: readonly string[], body: (transaction: IDBTransaction, settle: (value: T) => void) => void): Promise<T> {
  const db = await database();
  const transaction = db.transaction([...stores], 'readwrite');
  let result: T | undefined;
  body(transaction, (value) => (result = value));
  await committed(transaction);
  return result as T;
}
