// The one restore path for untrusted scene documents (after Excalidraw's data/restore.ts):
// files, pastes and share links all come through parseScene. It never throws.
//
// Input that is not a Sway scene at all (not JSON, no format tag, a version it cannot read) or
// that breaks a hard limit is refused whole, with the list of what was wrong by JSON path. Anything
// else loads: each element (object, group, path, graph, track, clip) is restored on its own, and
// one that cannot be repaired is dropped with a warning naming it and why, while the rest of the
// scene loads.
import { z } from 'zod/mini';
import { shapeCorners, shapePoints } from '../engine/path-shapes';
import {
  groupSchema,
  LIMITS,
  objectSchema,
  pathSchema,
  SCENE_FORMAT,
  SCENE_VERSION,
  settingsSchema,
  type SceneDoc,
} from '../engine/schema';
import { describeValue, elementLabel, formatIssue, formatProblem, type JsonPath } from './issue-messages';
import { migrate, type RawDoc } from './migrations';
import { repairDuplicateIds } from './repair-ids';
import { describeJsonError } from './json-error';
import { jsonByteLength, utf8Length } from './object-size';
import { graphShellSchema, restoreGraphEdges, restoreGraphNodes } from './restore-graph';
import { restoreTrack } from './restore-tracks';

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
    const restored = restoreTrack(doc, raw, index, (m) => report.warn(m));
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

function restoreField<T>(schema: z.ZodMiniType<T>, value: unknown, fallback: T, where: JsonPath, report: Report): T {
  if (value === undefined) return fallback;
  const result = schema.safeParse(value, { reportInput: true });
  if (result.success) return result.data;
  report.warn(`${formatProblem(result.error, where)}; ${fallback === undefined ? 'left it out' : `using ${JSON.stringify(fallback)}`}`);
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
    else report.warn(`${formatProblem(result.error, [listName, index])}; dropped ${elementLabel(kind, raw)}`);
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
