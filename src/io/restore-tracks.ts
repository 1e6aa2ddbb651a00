// Restoring a track and its clips (after Excalidraw's restore): a track whose stylization, target
// or graph cannot be found is dropped; otherwise each clip is checked against the Action its
// cluster actually runs, out-of-range numbers are clamped, and a clip that cannot be repaired is
// dropped with a warning naming it and why. Called by io/restore.ts once objects, groups, paths and
// graphs are restored.
import { z } from 'zod/mini';
import { resolveTrackCluster } from '../engine/cluster';
import { clipParamsSchema, isStylization, STYLIZATIONS } from '../engine/registry';
import { clipSchema, LIMITS, trackSchema, type Clip, type ClipParams, type SceneDoc, type Track } from '../engine/schema';
import { describeValue, elementLabel, formatIssue, formatPath, formatProblem, type JsonPath } from './issue-messages';

type Warn = (message: string) => void;

const trackShellSchema = z.extend(trackSchema, { stylization: z.string(), clips: z.array(z.unknown()) });

/**
 * A track with its clips: dropped whole when its stylization is unknown, its target is missing or
 * its graph does not resolve; otherwise each clip is validated against the Action its cluster
 * actually runs, and a clip that cannot be repaired is dropped.
 */
export function restoreTrack(doc: SceneDoc, raw: unknown, index: number, warn: Warn): { track: Track; clipIndex: number[] } | null {
  const where: JsonPath = ['tracks', index];
  const shell = trackShellSchema.safeParse(raw, { reportInput: true });
  if (!shell.success) {
    warn(`${formatProblem(shell.error, where)}; dropped ${elementLabel('track', raw)}`);
    return null;
  }
  const { stylization, clips: rawClips, ...rest } = shell.data;
  const label = `track "${rest.id}"`;
  if (!isStylization(stylization)) {
    warn(`${formatPath([...where, 'stylization'])}: no stylization ${describeValue(stylization)} in this version of Sway (it knows ${STYLIZATIONS.join(', ')}); dropped ${label}`);
    return null;
  }
  const targets = rest.target.kind === 'object' ? doc.objects : doc.groups;
  if (!targets.some((t) => t.id === rest.target.id)) {
    warn(`${formatPath([...where, 'target', 'id'])}: no ${rest.target.kind} "${rest.target.id}" in this scene; dropped ${label}`);
    return null;
  }
  const resolution = resolveTrackCluster(doc, { graphId: rest.graphId, stylization });
  if (!resolution.ok && !resolution.incomplete) {
    warn(`${formatPath([...where, 'graphId'])}: ${resolution.problem}; dropped ${label}`);
    return null;
  }
  // An incomplete cluster (a graph mid-edit) runs nothing; its clips keep the parameters they
  // had, checked only for shape, until a connection completes it and remaps them.
  const action = resolution.ok ? resolution.cluster.action : null;
  const schema = action ? clipParamsSchema(stylization, action) : null;
  const pathIds = new Set(doc.paths.map((p) => p.id));
  const clips: { item: Clip; index: number }[] = [];
  rawClips.forEach((rawClip, clipIndex) => {
    const clip = restoreClip(schema, rawClip, [...where, 'clips', clipIndex], warn);
    if (!clip) return;
    if (action === 'motionPath' && !pathIds.has(clip.params.pathId as string)) {
      warn(`${formatPath([...where, 'clips', clipIndex, 'params', 'pathId'])}: no motion path "${String(clip.params.pathId)}" in this scene; dropped clip "${clip.id}"`);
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
      warn(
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

function restoreClip(paramsSchema: z.ZodMiniObject | null, raw: unknown, where: JsonPath, warn: Warn): Clip | null {
  const result = clipSchema.safeParse(raw, { reportInput: true });
  if (!result.success) {
    warn(`${formatProblem(result.error, where)}; dropped ${elementLabel('clip', raw)}`);
    return null;
  }
  const clip = result.data;
  if (clip.start + clip.duration > LIMITS.durationSeconds) {
    warn(`${formatPath([...where, 'duration'])}: the clip would end at ${clip.start + clip.duration}s, after the ${LIMITS.durationSeconds}s a scene may last; dropped clip "${clip.id}"`);
    return null;
  }
  const params = paramsSchema ? restoreParams(paramsSchema, clip.params, [...where, 'params'], warn) : restoreLooseParams(clip.params, [...where, 'params']);
  if (!params.ok) {
    warn(`${params.problem}; dropped clip "${clip.id}"`);
    return null;
  }
  return { ...clip, params: params.value };
}

function restoreLooseParams(params: ClipParams, where: JsonPath): { ok: true; value: ClipParams } | { ok: false; problem: string } {
  const result = looseParamsSchema.safeParse(params, { reportInput: true });
  return result.success ? { ok: true, value: result.data } : { ok: false, problem: formatProblem(result.error, where) };
}

const CLAMP_ATTEMPTS = 4;

/**
 * Validates a clip's parameters against its cluster's schema. Unknown keys are left behind before
 * anything is copied (so a deeply nested stray value costs nothing); numbers out of range are
 * clamped to the limit with a warning; anything else fails.
 */
function restoreParams(schema: z.ZodMiniObject, params: ClipParams, where: JsonPath, warn: Warn): { ok: true; value: ClipParams } | { ok: false; problem: string } {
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
    if (!rangeOnly || attempt === CLAMP_ATTEMPTS - 1) return { ok: false, problem: formatProblem(result.error, where) };
    candidate = { ...candidate };
    for (const issue of issues) {
      const limit = Number(issue.code === 'too_small' ? issue.minimum : (issue as { maximum?: unknown }).maximum);
      setAt(candidate, issue.path, limit);
      warn(`${formatIssue(issue, where)}; set to ${limit}`);
    }
  }
  return { ok: false, problem: `${formatPath(where)}: could not be repaired` };
}

function setAt(target: Record<string, unknown>, path: ReadonlyArray<PropertyKey>, value: unknown): void {
  let node: Record<PropertyKey, unknown> = target;
  for (let i = 0; i < path.length - 1; i++) node = node[path[i] as string] as Record<PropertyKey, unknown>;
  node[path[path.length - 1] as string] = value;
}
