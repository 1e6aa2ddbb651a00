// The one restore path for untrusted scene documents (after Excalidraw's data/restore.ts):
// files, pastes and share links all come through parseScene. It never throws.
//
// Input that is not a Sway scene at all (not JSON, no format tag, a version it cannot read) or
// that breaks a hard limit is refused whole, with the list of what was wrong by JSON path. Anything
// else loads: each element (object, group, path, graph, track, clip) is restored on its own, and
// one that cannot be repaired is dropped with a warning naming it and why, while the rest of the
// scene loads.
import { z } from 'zod/mini';
import { resolveTrackCluster } from '../engine/cluster';
import { shapeCorners, shapePoints } from '../engine/path-shapes';
import { clipParamsSchema, isStylization, STYLIZATIONS } from '../engine/registry';
import {
  clipSchema,
  groupSchema,
  LIMITS,
  objectSchema,
  pathSchema,
  SCENE_FORMAT,
  SCENE_VERSION,
  settingsSchema,
  trackSchema,
  type Clip,
  type ClipParams,
  type SceneDoc,
  type Track,
} from '../engine/schema';
import { formatIssue, formatPath, describeValue, type JsonPath } from './issue-messages';
import { migrate, type RawDoc } from './migrations';
import { repairDuplicateIds } from './repair-ids';
import { describeJsonError } from './json-error';
import { jsonByteLength, utf8Length } from './object-size';
import { graphShellSchema, restoreGraphEdges, restoreGraphNodes } from './restore-graph';

export const MAX_DOCUMENT_BYTES = 8 * 1024 * 1024;
/** How deep a document that arrives as an object may nest (a scene needs about 8 levels). */
const MAX_OBJECT_DEPTH = 64;

export type ParseResult =
  /** `repairs`: how many repairs there were; `warnings` lists the first 1,000 and counts the rest in its last line. */
  | { ok: true; doc: SceneDoc; warnings: string[]; repairs: number }
  | { ok: false; errors: string[] };

const MAX_ERRORS = 50;
/** Past this many, further repairs are counted, not listed: a hostile file cannot fill memory with them. */
const MAX_WARNINGS = 1000;

export function parseScene(input: unknown): ParseResult {
  try {
    return parseUnsafe(input);
  } catch {
    // Belt and braces: a bug here must still produce a message, not a blank page.
    return { ok: false, errors: ['(document): could not be read: Sway hit an unexpected problem with this file'] };
  }
}

/** Where each restored element came from in the input, so messages name the original index. */
interface Entry<T> {
  item: T;
  index: number;
}

class Report {
  readonly warnings: string[] = [];
  private unlisted = 0;
  warn(message: string): void {
    if (this.warnings.length < MAX_WARNINGS) this.warnings.push(message);
    else this.unlisted++;
  }
  get count(): number {
    return this.warnings.length + this.unlisted;
  }
  finish(): string[] {
    return this.unlisted ? [...this.warnings, `… and ${this.unlisted} more repairs`] : this.warnings;
  }
}

// The hard limits of a document, checked before any element is read: a list over its limit
// refuses the document whole (zod checks a list's length before it reads the elements).
const list = (max: number) => z.array(z.unknown()).check(z.maxLength(max));
const skeletonSchema = z.object({
  objects: list(LIMITS.objects),
  groups: z._default(list(LIMITS.groups), []),
  paths: z._default(list(LIMITS.paths), []),
  graphs: z._default(list(LIMITS.graphs), []),
  tracks: z._default(list(LIMITS.tracks), []),
});
const NESTED_LIMITS: readonly [list: 'groups' | 'paths' | 'graphs' | 'tracks', key: string, max: number][] = [
  ['groups', 'members', LIMITS.objects],
  ['paths', 'points', LIMITS.pathPoints],
  ['graphs', 'nodes', LIMITS.graphNodes],
  ['graphs', 'edges', LIMITS.graphNodes * 4],
  ['tracks', 'clips', LIMITS.clipsPerTrack],
];

function parseUnsafe(input: unknown): ParseResult {
  let raw = input;
  if (typeof input === 'string') {
    const bytes = utf8Length(input, MAX_DOCUMENT_BYTES);
    if (bytes > MAX_DOCUMENT_BYTES) {
      return fail([`(document): is ${(bytes / 1048576).toFixed(1)} MB, more than the ${MAX_DOCUMENT_BYTES / 1048576} MB a scene may be`]);
    }
    try {
      raw = JSON.parse(input);
    } catch (error) {
      return fail([`(document): is not valid JSON: ${describeJsonError(input, (error as Error).message)}`]);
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

  const skeleton = skeletonSchema.safeParse(migrated.doc, { reportInput: true });
  if (!skeleton.success) return fail(skeleton.error.issues.map((issue) => formatIssue(issue)));
  const lists = skeleton.data;
  const limitErrors: string[] = [];
  for (const [listName, key, max] of NESTED_LIMITS) {
    lists[listName].forEach((element, index) => {
      const nested = isRecord(element) ? element[key] : undefined;
      if (Array.isArray(nested) && nested.length > max) limitErrors.push(`${listName}[${index}].${key}: expected at most ${max} items, got ${nested.length}`);
    });
  }
  const clipCount = lists.tracks.reduce((n: number, track) => n + (isRecord(track) && Array.isArray(track.clips) ? track.clips.length : 0), 0);
  if (clipCount > LIMITS.clips) limitErrors.push(`tracks: ${clipCount} clips in all, more than the ${LIMITS.clips} a scene may have`);
  if (limitErrors.length) return fail(limitErrors);
  if (raw === input) {
    // Already parsed (after the cheap refusals): the same byte limit as text, and a depth limit
    // (a cycle is infinitely deep).
    const size = jsonByteLength(raw, MAX_DOCUMENT_BYTES, MAX_OBJECT_DEPTH);
    if ('tooDeep' in size) return fail([`${size.path}: nested more than ${MAX_OBJECT_DEPTH} levels deep (or refers to itself)`]);
    if (size.bytes > MAX_DOCUMENT_BYTES) return fail([`(document): is more than the ${MAX_DOCUMENT_BYTES / 1048576} MB a scene may be`]);
  }

  const report = new Report();
  const top = migrated.doc;
  const name = safeName(restoreField(z.string().check(z.maxLength(LIMITS.nameLength)), top.name, 'Untitled', ['name'], report), 'name', report);
  const settings = restoreSettings(top.settings, report);
  // A collider flag that is not a boolean is put back to its default, not a reason to lose the object.
  const objectInputs = lists.objects.map((raw, index) =>
    isRecord(raw) && raw.collider !== undefined ? { ...raw, collider: restoreField(z.boolean(), raw.collider, true, ['objects', index, 'collider'], report) } : raw,
  );
  const objects = restoreList(objectSchema, objectInputs, 'objects', 'object', report);
  const groups = restoreList(groupSchema, lists.groups, 'groups', 'group', report);
  const paths = restoreList(pathSchema, lists.paths.map((raw, index) => withCornersInRange(raw, index, report)), 'paths', 'path', report);
  // A parametric shape's vertices (and corners) are its parameters' to make, whatever the file says.
  for (const entry of paths) {
    if (!entry.item.shape) continue;
    entry.item.points = shapePoints(entry.item.shape);
    const corners = shapeCorners(entry.item.shape);
    if (corners.length) entry.item.corners = corners;
    else delete entry.item.corners;
  }
  const graphs = restoreList(graphShellSchema, lists.graphs, 'graphs', 'graph', report).map((e) => ({ ...e, item: restoreGraphNodes(e.item, e.index, (m) => report.warn(m)) }));
  for (const [list, label] of [[objects, 'objects'], [groups, 'groups'], [paths, 'paths'], [graphs, 'graphs']] as const) {
    for (const entry of list as readonly Entry<{ name: string }>[]) entry.item.name = safeName(entry.item.name, `${label}[${entry.index}].name`, report);
  }
  repairDuplicateIds({ objects, groups, paths, graphs }, report);
  const restoredGraphs = graphs.map((e) => restoreGraphEdges(e.item, e.index, (m) => report.warn(m)));

  const doc: SceneDoc = {
    format: SCENE_FORMAT,
    version: SCENE_VERSION,
    name,
    settings,
    objects: objects.map((e) => e.item),
    groups: groups.map((e) => e.item),
    paths: paths.map((e) => e.item),
    graphs: restoredGraphs,
    tracks: [],
  };
  restoreGroupMembers(doc, groups, report);
  const tracks = lists.tracks.flatMap((raw, index) => {
    const restored = restoreTrack(doc, raw, index, report);
    return restored ? [{ item: restored.track, index, clipIndex: restored.clipIndex }] : [];
  });
  repairDuplicateIds({ tracks }, report);
  doc.tracks = tracks.map((e) => e.item);
  return { ok: true, doc, warnings: report.finish(), repairs: report.count };
}

/** A path whose corner list names vertices it does not have keeps the path, without those corners. */
function withCornersInRange(raw: unknown, index: number, report: Report): unknown {
  if (!isRecord(raw) || !Array.isArray(raw.corners) || !Array.isArray(raw.points)) return raw;
  const count = raw.points.length;
  const kept = raw.corners.filter((c) => Number.isInteger(c) && c >= 0 && c < count);
  if (kept.length === raw.corners.length) return raw;
  const dropped = raw.corners.length - kept.length;
  report.warn(`paths[${index}].corners: ${dropped} ${dropped === 1 ? 'entry is not a vertex' : 'entries are not vertices'} of the path's ${count}; removed`);
  return { ...raw, corners: kept };
}

/**
 * Control characters and bidirectional overrides can disguise a name (U+202E turns "gnp.exe" into
 * "exe.png"); they are taken out, with a warning.
 */
// eslint-disable-next-line no-control-regex
const UNSAFE_NAME = /[\u0000-\u001f\u007f-\u009f\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069]/g;
function safeName(name: string, where: string, report: Report): string {
  const cleaned = name.replace(UNSAFE_NAME, '');
  if (cleaned !== name) report.warn(`${where}: held ${name.length - cleaned.length} control or text-direction character${name.length - cleaned.length === 1 ? '' : 's'}; removed`);
  return cleaned;
}

function fail(errors: string[]): ParseResult {
  const shown = errors.slice(0, MAX_ERRORS);
  if (errors.length > MAX_ERRORS) shown.push(`… and ${errors.length - MAX_ERRORS} more problems`);
  return { ok: false, errors: shown };
}

const isRecord = (value: unknown): value is Record<string, unknown> => typeof value === 'object' && value !== null && !Array.isArray(value);

/** One problem line for a failed element: its first issue, and how many more there were. */
function problemOf(error: z.core.$ZodError, where: JsonPath): string {
  const [first, ...rest] = error.issues;
  const more = rest.length ? ` (and ${rest.length} more problem${rest.length === 1 ? '' : 's'})` : '';
  return `${formatIssue(first!, where)}${more}`;
}

function labelOf(kind: string, raw: unknown): string {
  const id = isRecord(raw) && typeof raw.id === 'string' ? ` "${raw.id.slice(0, 64)}"` : '';
  return `${kind}${id}`;
}

function restoreField<T>(schema: z.ZodMiniType<T>, value: unknown, fallback: T, where: JsonPath, report: Report): T {
  if (value === undefined) return fallback;
  const result = schema.safeParse(value, { reportInput: true });
  if (result.success) return result.data;
  report.warn(`${problemOf(result.error, where)}; ${fallback === undefined ? 'left it out' : `using ${JSON.stringify(fallback)}`}`);
  return fallback;
}

function restoreSettings(value: unknown, report: Report): SceneDoc['settings'] {
  const defaults = settingsSchema.parse({});
  if (value === undefined) return defaults;
  if (!isRecord(value)) {
    report.warn(`settings: expected an object, got ${describeValue(value)}; using the defaults`);
    return defaults;
  }
  const shape = settingsSchema.shape;
  const camera = restoreField(shape.camera, value.camera, undefined, ['settings', 'camera'], report);
  return {
    fps: restoreField(shape.fps, value.fps, defaults.fps, ['settings', 'fps'], report),
    duration: restoreField(shape.duration, value.duration, defaults.duration, ['settings', 'duration'], report),
    ...(camera ? { camera } : {}),
  };
}

/** Restores each element of a list on its own; one that does not validate is dropped with a warning. */
function restoreList<T>(schema: z.ZodMiniType<T>, raws: readonly unknown[], listName: string, kind: string, report: Report): Entry<T>[] {
  const entries: Entry<T>[] = [];
  raws.forEach((raw, index) => {
    const result = schema.safeParse(raw, { reportInput: true });
    if (result.success) entries.push({ item: result.data, index });
    else report.warn(`${problemOf(result.error, [listName, index])}; dropped ${labelOf(kind, raw)}`);
  });
  return entries;
}

function restoreGroupMembers(doc: SceneDoc, groups: readonly Entry<SceneDoc['groups'][number]>[], report: Report): void {
  const objectIds = new Set(doc.objects.map((o) => o.id));
  for (const { item: group, index } of groups) {
    const members = group.members.filter((member, m) => {
      if (objectIds.has(member)) return true;
      report.warn(`groups[${index}].members[${m}]: no object "${member}"; removed from the group`);
      return false;
    });
    group.members = [...new Set(members)];
  }
}

const trackShellSchema = z.extend(trackSchema, { stylization: z.string(), clips: z.array(z.unknown()) });

/**
 * A track with its clips: dropped whole when its stylization is unknown, its target is missing or
 * its graph does not resolve; otherwise each clip is validated against the Action its cluster
 * actually runs, and a clip that cannot be repaired is dropped.
 */
function restoreTrack(doc: SceneDoc, raw: unknown, index: number, report: Report): { track: Track; clipIndex: number[] } | null {
  const where: JsonPath = ['tracks', index];
  const shell = trackShellSchema.safeParse(raw, { reportInput: true });
  if (!shell.success) {
    report.warn(`${problemOf(shell.error, where)}; dropped ${labelOf('track', raw)}`);
    return null;
  }
  const { stylization, clips: rawClips, ...rest } = shell.data;
  const label = `track "${rest.id}"`;
  if (!isStylization(stylization)) {
    report.warn(`${formatPath([...where, 'stylization'])}: no stylization ${describeValue(stylization)} in this version of Sway (it knows ${STYLIZATIONS.join(', ')}); dropped ${label}`);
    return null;
  }
  const targets = rest.target.kind === 'object' ? doc.objects : doc.groups;
  if (!targets.some((t) => t.id === rest.target.id)) {
    report.warn(`${formatPath([...where, 'target', 'id'])}: no ${rest.target.kind} "${rest.target.id}" in this scene; dropped ${label}`);
    return null;
  }
  const resolution = resolveTrackCluster(doc, { graphId: rest.graphId, stylization });
  if (!resolution.ok && !resolution.incomplete) {
    report.warn(`${formatPath([...where, 'graphId'])}: ${resolution.problem}; dropped ${label}`);
    return null;
  }
  // An incomplete cluster (a graph mid-edit) runs nothing; its clips keep the parameters they
  // had, checked only for shape, until a connection completes it and remaps them.
  const action = resolution.ok ? resolution.cluster.action : null;
  const schema = action ? clipParamsSchema(stylization, action) : null;
  const pathIds = new Set(doc.paths.map((p) => p.id));
  const clips: Entry<Clip>[] = [];
  rawClips.forEach((rawClip, clipIndex) => {
    const clip = restoreClip(schema, rawClip, [...where, 'clips', clipIndex], report);
    if (!clip) return;
    if (action === 'motionPath' && !pathIds.has(clip.params.pathId as string)) {
      report.warn(`${formatPath([...where, 'clips', clipIndex, 'params', 'pathId'])}: no motion path "${String(clip.params.pathId)}" in this scene; dropped clip "${clip.id}"`);
      return;
    }
    clips.push({ item: clip, index: clipIndex });
  });
  clips.sort((a, b) => a.item.start - b.item.start);
  const kept: Clip[] = [];
  const clipIndex: number[] = [];
  for (const { item: clip, index: original } of clips) {
    const previous = kept[kept.length - 1];
    if (previous && clip.start < previous.start + previous.duration - 1e-9) {
      report.warn(
        `${formatPath([...where, 'clips'])}: clip "${clip.id}" starts at ${clip.start}s, inside clip "${previous.id}" (${previous.start}s–${previous.start + previous.duration}s); clips of one track may not overlap, so it was dropped`,
      );
      continue;
    }
    kept.push(clip);
    clipIndex.push(original);
  }
  return { track: { ...rest, stylization, clips: kept }, clipIndex };
}

/** The parameters of a clip whose cluster is incomplete: a few plain values, none nested deeper than a vector. */
const MAX_LOOSE_PARAMS = 32;
const looseValue = z.union([z.number(), z.boolean(), z.string().check(z.maxLength(LIMITS.nameLength)), z.array(z.number()).check(z.maxLength(4))]);
const looseParamsSchema = z.record(z.string().check(z.maxLength(64)), looseValue).check(z.refine((params) => Object.keys(params).length <= MAX_LOOSE_PARAMS, `expected at most ${MAX_LOOSE_PARAMS} parameters`));

function restoreClip(paramsSchema: z.ZodMiniObject | null, raw: unknown, where: JsonPath, report: Report): Clip | null {
  const result = clipSchema.safeParse(raw, { reportInput: true });
  if (!result.success) {
    report.warn(`${problemOf(result.error, where)}; dropped ${labelOf('clip', raw)}`);
    return null;
  }
  const clip = result.data;
  if (clip.start + clip.duration > LIMITS.durationSeconds) {
    report.warn(`${formatPath([...where, 'duration'])}: the clip would end at ${clip.start + clip.duration}s, after the ${LIMITS.durationSeconds}s a scene may last; dropped clip "${clip.id}"`);
    return null;
  }
  const params = paramsSchema ? restoreParams(paramsSchema, clip.params, [...where, 'params'], report) : restoreLooseParams(clip.params, [...where, 'params']);
  if (!params.ok) {
    report.warn(`${params.problem}; dropped clip "${clip.id}"`);
    return null;
  }
  return { ...clip, params: params.value };
}

function restoreLooseParams(params: ClipParams, where: JsonPath): { ok: true; value: ClipParams } | { ok: false; problem: string } {
  const result = looseParamsSchema.safeParse(params, { reportInput: true });
  return result.success ? { ok: true, value: result.data } : { ok: false, problem: problemOf(result.error, where) };
}

const CLAMP_ATTEMPTS = 4;

/**
 * Validates a clip's parameters against its cluster's schema. Unknown keys are left behind before
 * anything is copied (so a deeply nested stray value costs nothing); numbers out of range are
 * clamped to the limit with a warning; anything else fails.
 */
function restoreParams(schema: z.ZodMiniObject, params: ClipParams, where: JsonPath, report: Report): { ok: true; value: ClipParams } | { ok: false; problem: string } {
  // Known keys only, one level copied (parameters are at most vectors), so clamping never writes
  // into the caller's input.
  let candidate: Record<string, unknown> = {};
  for (const key of Object.keys(schema.shape)) {
    if (Object.hasOwn(params, key)) candidate[key] = Array.isArray(params[key]) ? [...(params[key] as unknown[])] : params[key];
  }
  for (let attempt = 0; attempt < CLAMP_ATTEMPTS; attempt++) {
    const result = schema.safeParse(candidate, { reportInput: true });
    if (result.success) return { ok: true, value: result.data as ClipParams };
    const issues = result.error.issues;
    const rangeOnly = issues.every((issue) => (issue.code === 'too_small' || issue.code === 'too_big') && issue.origin === 'number');
    if (!rangeOnly || attempt === CLAMP_ATTEMPTS - 1) return { ok: false, problem: problemOf(result.error, where) };
    candidate = { ...candidate };
    for (const issue of issues) {
      const limit = Number(issue.code === 'too_small' ? issue.minimum : (issue as { maximum?: unknown }).maximum);
      setAt(candidate, issue.path, limit);
      report.warn(`${formatIssue(issue, where)}; set to ${limit}`);
    }
  }
  return { ok: false, problem: `${formatPath(where)}: could not be repaired` };
}

function setAt(target: Record<string, unknown>, path: ReadonlyArray<PropertyKey>, value: unknown): void {
  let node: Record<PropertyKey, unknown> = target;
  for (let i = 0; i < path.length - 1; i++) node = node[path[i] as string] as Record<PropertyKey, unknown>;
  node[path[path.length - 1] as string] = value;
}
