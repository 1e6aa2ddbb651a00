// The app's one IndexedDB database: autosaved scenes and the models users bring. Raw IndexedDB
// (two stores, a handful of calls) rather than a wrapper library.
const DB_NAME = 'sway';
const DB_VERSION = 2;
export const SCENES = 'scenes';
/** Version 2: each scene's id, name and time alone, so listing Recent scenes reads no scene text (a scene at the clip limit is 5 MB). */
export const SCENE_LIST = 'scene-list';
export const MODELS = 'models';

let opening: Promise<IDBDatabase> | null = null;

export function openDb(): Promise<IDBDatabase> {
  if (!opening) {
    opening = new Promise<IDBDatabase>((resolve, reject) => {
      if (typeof indexedDB === 'undefined') return reject(new Error('this browser has no IndexedDB'));
      const request = indexedDB.open(DB_NAME, DB_VERSION);
      request.onupgradeneeded = () => {
        const db = request.result;
        const upgrade = request.transaction!;
        if (!db.objectStoreNames.contains(SCENES)) db.createObjectStore(SCENES, { keyPath: 'id' });
        if (!db.objectStoreNames.contains(MODELS)) db.createObjectStore(MODELS, { keyPath: 'hash' });
        if (!db.objectStoreNames.contains(SCENE_LIST)) {
          const list = db.createObjectStore(SCENE_LIST, { keyPath: 'id' });
          // From version 1: list the scenes saved before.
          const cursor = upgrade.objectStore(SCENES).openCursor();
          cursor.onsuccess = () => {
            if (!cursor.result) return;
            const { id, name, savedAt } = cursor.result.value as { id: string; name: string; savedAt: number };
            list.put({ id, name, savedAt });
            cursor.result.continue();
          };
        }
      };
      request.onsuccess = () => resolve(request.result);
      request.onerror = () => reject(request.error ?? new Error('IndexedDB could not be opened'));
      request.onblocked = () => reject(new Error('IndexedDB is blocked by another tab'));
    });
    opening.catch(() => (opening = null));
  }
  return opening;
}

const done = <T>(request: IDBRequest<T>) =>
  new Promise<T>((resolve, reject) => {
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });

export async function idbGet<T>(store: string, key: IDBValidKey): Promise<T | undefined> {
  const db = await openDb();
  return done(db.transaction(store, 'readonly').objectStore(store).get(key)) as Promise<T | undefined>;
}

export async function idbGetAll<T>(store: string): Promise<T[]> {
  const db = await openDb();
  return done(db.transaction(store, 'readonly').objectStore(store).getAll()) as Promise<T[]>;
}

export async function idbPut(store: string, value: unknown): Promise<void> {
  const db = await openDb();
  await done(db.transaction(store, 'readwrite').objectStore(store).put(value));
}

const committed = (transaction: IDBTransaction) =>
  new Promise<void>((resolve, reject) => {
    transaction.oncomplete = () => resolve();
    transaction.onerror = () => reject(transaction.error);
    transaction.onabort = () => reject(transaction.error ?? new Error('IndexedDB transaction aborted'));
  });

/** Puts each value in its store, all in one transaction (all or none are written). */
export async function idbPutTogether(writes: readonly [store: string, value: unknown][]): Promise<void> {
  const db = await openDb();
  const transaction = db.transaction([...new Set(writes.map(([store]) => store))], 'readwrite');
  for (const [store, value] of writes) transaction.objectStore(store).put(value);
  await committed(transaction);
}

/** Deletes `key` from each of `stores`, in one transaction. */
export async function idbDeleteTogether(stores: readonly string[], key: IDBValidKey): Promise<void> {
  const db = await openDb();
  const transaction = db.transaction([...stores], 'readwrite');
  for (const store of stores) transaction.objectStore(store).delete(key);
  await committed(transaction);
}
