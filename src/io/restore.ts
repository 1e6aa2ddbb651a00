// The one restore path for untrusted scene documents (after Excalidraw's data/restore.ts):
// files, pastes and share links all come through parseScene. It never throws. It returns either
// a valid SceneDoc (with warnings for what it repaired) or the list of what was wrong, by JSON path.
import {
  PARAM_SCHEMAS,
  SCENE_FORMAT,
  sceneSchema,
  type Clip,
  type ClipParams,
  type SceneDoc,
  type Stylization,
  type Track,
} from '../engine/schema';
import { findClusterProblem } from '../engine/cluster';
import { formatIssue, formatPath, describeValue, type JsonPath } from './issue-messages';
import { migrate, type RawDoc } from './migrations';

export const MAX_DOCUMENT_BYTES = 8 * 1024 * 1024;

export type ParseResult =
  | { ok: true; doc: SceneDoc; warnings: string[] }
  | { ok: false; errors: string[] };

const MAX_ERRORS = 50;

export function parseScene(input: unknown): ParseResult {
  try {
    return parseUnsafe(input);
  } catch (error) {
    // Belt and braces: a bug here must still produce a message, not a blank page.
    return { ok: false, errors: [`(document): could not be read: ${String(error)}`] };
  }
}

function parseUnsafe(input: unknown): ParseResult {
  let raw = input;
  if (typeof input === 'string') {
    if (input.length > MAX_DOCUMENT_BYTES) {
      return fail([`(document): is ${(input.length / 1048576).toFixed(1)} MB, more than the ${MAX_DOCUMENT_BYTES / 1048576} MB a scene may be`]);
    }
    try {
      raw = JSON.parse(input);
    } catch (error) {
      return fail([`(document): is not valid JSON (${(error as Error).message})`]);
    }
  }
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) {
    return fail([`(document): expected an object, got ${describeValue(raw)}`]);
  }
  const rawDoc = raw as RawDoc;
  if (rawDoc.format !== SCENE_FORMAT) {
    return fail([`format: expected "${SCENE_FORMAT}", got ${describeValue(rawDoc.format)} (is this a Sway scene?)`]);
  }
  const migrated = migrate(rawDoc);
  if (!migrated.ok) return fail([migrated.error]);

  // zod checks a list's length limit before it reads the elements, so huge lists fail fast.
  const parsed = sceneSchema.safeParse(migrated.doc, { reportInput: true });
  if (!parsed.success) return fail(parsed.error.issues.map((issue) => formatIssue(issue)));

  const warnings: string[] = [];
  const errors: string[] = [];
  const doc = parsed.data as SceneDoc;
  repairDuplicateIds(doc, warnings);
  const pathIds = new Set(doc.paths.map((p) => p.id));
  doc.tracks = doc.tracks.map((track, index) => restoreTrack(track, index, pathIds, errors, warnings));
  checkReferences(doc, errors, warnings);
  return errors.length ? fail(errors) : { ok: true, doc, warnings };
}

function fail(errors: string[]): ParseResult {
  const shown = errors.slice(0, MAX_ERRORS);
  if (errors.length > MAX_ERRORS) shown.push(`… and ${errors.length - MAX_ERRORS} more problems`);
  return { ok: false, errors: shown };
}

/** Renames later duplicates (`id` → `id-2`); references keep pointing at the first holder. */
function repairDuplicateIds(doc: SceneDoc, warnings: string[]): void {
  const rename = (items: { id: string }[], label: string, taken = new Set<string>()) => {
    items.forEach((item, index) => {
      if (!taken.has(item.id)) {
        taken.add(item.id);
        return;
      }
      let n = 2;
      while (taken.has(`${item.id}-${n}`)) n++;
      const fresh = `${item.id}-${n}`;
      warnings.push(`${label}[${index}].id: "${item.id}" was used twice; renamed to "${fresh}"`);
      item.id = fresh;
      taken.add(fresh);
    });
  };
  // Objects and groups share a namespace: a track's target names one of either.
  const targets = new Set<string>();
  rename(doc.objects, 'objects', targets);
  rename(doc.groups, 'groups', targets);
  rename(doc.paths, 'paths');
  rename(doc.graphs, 'graphs');
  rename(doc.tracks, 'tracks');
  const clipIds = new Set<string>();
  doc.tracks.forEach((track, t) => rename(track.clips, `tracks[${t}].clips`, clipIds));
  doc.graphs.forEach((graph, g) => rename(graph.nodes, `graphs[${g}].nodes`));
}

/** Validates each clip's parameters against its track's stylization, clamping out-of-range numbers. */
function restoreTrack(track: Track, trackIndex: number, pathIds: ReadonlySet<string>, errors: string[], warnings: string[]): Track {
  const clips = track.clips.map((clip, clipIndex) => {
    const where: JsonPath = ['tracks', trackIndex, 'clips', clipIndex, 'params'];
    const errorCount = errors.length;
    const params = restoreParams(track.stylization, clip.params, where, errors, warnings);
    if (track.stylization === 'motionPath' && errors.length === errorCount) {
      const { pathId } = params as { pathId: string };
      if (!pathIds.has(pathId)) errors.push(`${formatPath([...where, 'pathId'])}: no motion path "${pathId}" in this scene`);
    }
    return { ...clip, params } as Clip;
  });
  clips.sort((a, b) => a.start - b.start);
  for (let i = 1; i < clips.length; i++) {
    const previous = clips[i - 1]!;
    const clip = clips[i]!;
    if (clip.start < previous.start + previous.duration - 1e-9) {
      errors.push(`tracks[${trackIndex}].clips: clip "${clip.id}" starts at ${clip.start}s, inside clip "${previous.id}" (${previous.start}s–${previous.start + previous.duration}s); clips of one track may not overlap`);
    }
  }
  return { ...track, clips };
}

function restoreParams(stylization: Stylization, params: unknown, where: JsonPath, errors: string[], warnings: string[]): ClipParams {
  const schema = PARAM_SCHEMAS[stylization];
  let candidate = structuredClone(params ?? {}) as Record<string, unknown>;
  for (let attempt = 0; attempt < 4; attempt++) {
    const result = schema.safeParse(candidate, { reportInput: true });
    if (result.success) return result.data as ClipParams;
    const rangeIssues = result.error.issues.filter(
      (issue) => (issue.code === 'too_small' || issue.code === 'too_big') && issue.origin === 'number',
    );
    if (rangeIssues.length !== result.error.issues.length || attempt === 3) {
      for (const issue of result.error.issues) errors.push(formatIssue(issue, where));
      break;
    }
    for (const issue of rangeIssues) {
      const limit = Number(issue.code === 'too_small' ? issue.minimum : (issue as { maximum?: unknown }).maximum);
      setAt(candidate, issue.path, limit);
      warnings.push(`${formatIssue(issue, where)}; set to ${limit}`);
    }
  }
  // Only reached with errors recorded, so the document is rejected and these params are never used.
  return candidate as unknown as ClipParams;
}

function setAt(target: Record<string, unknown>, path: ReadonlyArray<PropertyKey>, value: unknown): void {
  let node: Record<PropertyKey, unknown> = target;
  for (let i = 0; i < path.length - 1; i++) node = node[path[i] as string] as Record<PropertyKey, unknown>;
  node[path[path.length - 1] as string] = value;
}

function checkReferences(doc: SceneDoc, errors: string[], warnings: string[]): void {
  const objectIds = new Set(doc.objects.map((o) => o.id));
  const groupIds = new Set(doc.groups.map((g) => g.id));
  const graphs = new Map(doc.graphs.map((g) => [g.id, g]));
  doc.groups.forEach((group, g) => {
    const members = group.members.filter((member, m) => {
      if (objectIds.has(member)) return true;
      warnings.push(`groups[${g}].members[${m}]: no object "${member}"; removed from the group`);
      return false;
    });
    group.members = [...new Set(members)];
  });
  doc.tracks.forEach((track, t) => {
    const known = track.target.kind === 'object' ? objectIds : groupIds;
    if (!known.has(track.target.id)) {
      errors.push(`tracks[${t}].target.id: no ${track.target.kind} "${track.target.id}" in this scene`);
    }
    if (track.graphId !== null) {
      const graph = graphs.get(track.graphId);
      const problem = graph ? findClusterProblem(graph, track.stylization) : `no graph "${track.graphId}" in this scene`;
      if (problem) errors.push(`tracks[${t}].graphId: ${problem}`);
    }
  });
}
