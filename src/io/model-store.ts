// Models users bring: the file's bytes kept in IndexedDB under the SHA-256 of those bytes, so the
// document refers to a model by content (the same file added twice is stored once) and a scene
// from elsewhere can say which of its models this browser lacks.
import { CUSTOM_MODEL, type SceneDoc } from '../engine/schema';
import { idbGet, idbPut, MODELS } from './idb';

export interface StoredModel {
  hash: string;
  file: string;
  bytes: ArrayBuffer;
}

export async function sha256Hex(bytes: ArrayBuffer | Uint8Array): Promise<string> {
  const view = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  const digest = new Uint8Array(await crypto.subtle.digest('SHA-256', view as Uint8Array<ArrayBuffer>));
  return Array.from(digest, (b) => b.toString(16).padStart(2, '0')).join('');
}

// This tab's models, so a model is read from IndexedDB once per session.
const cache = new Map<string, StoredModel>();

export async function putModel(model: StoredModel): Promise<void> {
  cache.set(model.hash, model);
  await idbPut(MODELS, model);
}

export async function getModel(hash: string): Promise<StoredModel | undefined> {
  const cached = cache.get(hash);
  if (cached) return cached;
  const stored = await idbGet<StoredModel>(MODELS, hash);
  if (stored) cache.set(hash, stored);
  return stored;
}

/** The custom models of a document (by first object index) that this browser does not have. */
export async function missingModels(doc: SceneDoc): Promise<{ index: number; file: string; hash: string }[]> {
  const seen = new Set<string>();
  const missing: { index: number; file: string; hash: string }[] = [];
  for (const [index, object] of doc.objects.entries()) {
    if (object.model !== CUSTOM_MODEL || !object.custom || seen.has(object.custom.hash)) continue;
    seen.add(object.custom.hash);
    if (!(await getModel(object.custom.hash).catch(() => undefined))) missing.push({ index, file: object.custom.file, hash: object.custom.hash });
  }
  return missing;
}
