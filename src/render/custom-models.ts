// Parsed custom models by content hash, parsed once per tab however many objects use them. The glTF
// reader (io/model-import.ts, three's GLTFLoader) loads with the first model a scene has.
import { getModel } from '../io/model-store';
import type { ImportedModel } from '../io/model-import';

const parsed = new Map<string, Promise<ImportedModel | undefined>>();

export function loadCustomModel(hash: string): Promise<ImportedModel | undefined> {
  let entry = parsed.get(hash);
  if (!entry) {
    entry = getModel(hash).then(async (stored) => (stored ? (await import('../io/model-import')).parseModel(stored.bytes, stored.file) : undefined));
    // A model that is missing now may be added later: do not remember its absence.
    entry.then((model) => model || parsed.delete(hash), () => parsed.delete(hash));
    parsed.set(hash, entry);
  }
  return entry;
}

/** Remembers a model parsed while adding it, so the viewport does not parse it again. */
export function rememberCustomModel(hash: string, model: ImportedModel): void {
  parsed.set(hash, Promise.resolve(model));
}
