// Leaves out of a document every value that equals its schema default, so a link carries only what
// the author chose. parseScene puts the defaults back, so compacting loses nothing. The walk reads
// the zod schemas themselves, so a field added to the schema with a default is compacted for free.
import type { z } from 'zod/mini';
import { runningCluster } from '../engine/cluster';
import { clipParamsSchema } from '../engine/registry';
import { sceneSchema, type SceneDoc } from '../engine/schema';

const OMIT = Symbol('omit');

interface Def {
  type: string;
  defaultValue?: unknown;
  innerType?: z.ZodMiniType;
  shape?: Record<string, z.ZodMiniType>;
  element?: z.ZodMiniType;
  options?: z.ZodMiniType[];
}

const defOf = (schema: z.ZodMiniType) => (schema as unknown as { def: Def }).def;

function equal(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a);
  const kb = Object.keys(b);
  if (ka.length !== kb.length) return false;
  return ka.every((k) => equal((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]));
}

function strip(schema: z.ZodMiniType, value: unknown): unknown {
  const def = defOf(schema);
  switch (def.type) {
    case 'default':
    case 'prefault':
      return equal(value, def.defaultValue) ? OMIT : strip(def.innerType!, value);
    case 'optional':
    case 'nullable':
    case 'readonly':
      return value === undefined || value === null ? value : strip(def.innerType!, value);
    case 'object': {
      if (typeof value !== 'object' || value === null) return value;
      const out: Record<string, unknown> = {};
      for (const [key, item] of Object.entries(value)) {
        const field = def.shape![key];
        const stripped = field ? strip(field, item) : item;
        if (stripped !== OMIT && stripped !== undefined) out[key] = stripped;
      }
      return out;
    }
    case 'array':
      return Array.isArray(value) ? value.map((item) => keep(strip(def.element!, item), item)) : value;
    case 'union': {
      const option = def.options!.find((o) => o.safeParse(value).success);
      return option ? keep(strip(option, value), value) : value;
    }
    default:
      return value;
  }
}

const keep = (stripped: unknown, original: unknown) => (stripped === OMIT ? original : stripped);

/** The document with every default left out; `parseScene(compactScene(doc))` gives `doc` back. */
export function compactScene(doc: SceneDoc): Record<string, unknown> {
  const out = keep(strip(sceneSchema, doc), doc) as Record<string, unknown>;
  // A clip's parameters are checked against the Action its track's cluster runs, which the scene
  // schema does not know.
  const tracks = out.tracks as { clips: { params?: unknown }[] }[] | undefined;
  (tracks ?? []).forEach((track, index) => {
    const source = doc.tracks[index]!;
    const cluster = runningCluster(doc, source);
    // An incomplete cluster's clips keep their parameters as they are (restore checks only their shape).
    if (!cluster) return;
    const schema = clipParamsSchema(source.stylization, cluster.action);
    for (const clip of track.clips) {
      const params = keep(strip(schema, clip.params ?? {}), clip.params);
      if (typeof params === 'object' && params !== null && Object.keys(params).length === 0) delete clip.params;
      else clip.params = params;
    }
  });
  return out;
}
