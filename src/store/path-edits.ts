// Motion path edits (paper §4.1): pure (doc, args) → doc, returning the same document when nothing
// changes or the edit is refused. Editing a vertex of a parametric shape makes the path freeform
// (its vertices as they are); undo, restoring the document, brings the shape back.
import { defaultShape, SHAPES, shapeCorners, shapePoints, shapeSchema, type PathShape, type ShapeKind } from '../engine/path-shapes';
import { LIMITS, MAX_COORDINATE, type Clip, type MotionPath, type SceneDoc, type Vec3 } from '../engine/schema';
import { findClip, freshId, targetObjectIds } from './edits';

export type PathKind = ShapeKind | 'freeform';

/** A freeform path starts as a short line the user then edits. */
export const FREEFORM_START_LENGTH = 2;

const inRange = (p: Vec3) => p.every((c) => Number.isFinite(c) && Math.abs(c) <= MAX_COORDINATE);

function replacePath(doc: SceneDoc, pathId: string, change: (path: MotionPath) => MotionPath | null): SceneDoc {
  const index = doc.paths.findIndex((p) => p.id === pathId);
  if (index < 0) return doc;
  const path = doc.paths[index]!;
  const next = change(path);
  if (!next || next === path) return doc;
  const paths = [...doc.paths];
  paths[index] = next;
  return { ...doc, paths };
}

/** The path with its shape's vertices (and corners) made again. */
function withShape(path: MotionPath, shape: PathShape): MotionPath {
  const { corners: _corners, ...rest } = path;
  const corners = shapeCorners(shape);
  return { ...rest, shape, points: shapePoints(shape), ...(corners.length ? { corners } : {}) };
}

/** The path with `corners` (sorted, each once; none is written as no field). */
function withCorners(path: MotionPath, corners: Iterable<number>): MotionPath {
  const { corners: _corners, ...rest } = path;
  const sorted = [...new Set(corners)].sort((a, b) => a - b);
  return sorted.length ? { ...rest, corners: sorted } : rest;
}

/** A new path of `kind`, placed so that it starts at `origin` (where its object stands). */
export function makePath(id: string, name: string, kind: PathKind, origin: Vec3): MotionPath {
  if (kind === 'freeform') {
    return { id, name, points: [origin, [origin[0] + FREEFORM_START_LENGTH, origin[1], origin[2]]], smoothness: 0.5, closed: false };
  }
  const info = SHAPES[kind];
  const shape = defaultShape(kind);
  const [first] = shapePoints(shape);
  shape.position = [origin[0] - first![0], origin[1] - first![1], origin[2] - first![2]];
  return withShape({ id, name, points: [], smoothness: info.smoothness, closed: info.closed }, shape);
}

/**
 * Gives a Motion Path clip a new path of `kind`, starting where the clip's object stands. The
 * clip's old path goes when no other clip uses it (no stray line is left). A clip on a new Bounce
 * path whose Easing is still the default takes Physical timing.
 */
export function createPathForClip(doc: SceneDoc, clipId: string, kind: PathKind): SceneDoc {
  const found = findClip(doc, clipId);
  const oldPathId = found?.clip.params.pathId;
  const replacing = typeof oldPathId === 'string' && !pathUsedElsewhere(doc, oldPathId, clipId);
  if (!found || doc.paths.length - (replacing ? 1 : 0) >= LIMITS.paths) return doc;
  const [first] = targetObjectIds(doc, found.track.target);
  const object = doc.objects.find((o) => o.id === first);
  const origin = object?.position ?? [0, 0, 0];
  const label = kind === 'freeform' ? 'Freeform' : SHAPES[kind].label;
  const id = freshId(doc, 'path');
  const path = makePath(id, `${object?.name ?? 'Path'} ${label.toLowerCase()}`, kind, origin);
  const physical = kind === 'bounce' && isDefaultEasing(found.clip.easing);
  const retarget = (c: Clip): Clip => ({ ...c, params: { ...c.params, pathId: id }, ...(physical ? { easing: { ...c.easing, mode: 'physical' } } : {}) });
  const tracks = doc.tracks.map((track, t) => (t !== found.trackIndex ? track : { ...track, clips: track.clips.map((c) => (c.id === clipId ? retarget(c) : c)) }));
  const kept = replacing ? doc.paths.filter((p) => p.id !== oldPathId) : doc.paths;
  return { ...doc, paths: [...kept, path], tracks };
}

const isDefaultEasing = (easing: Clip['easing']) => easing.mode === 'slowInSlowOut' && easing.startSpeed === 1 && easing.endSpeed === 1;

/** Whether a clip other than `clipId` moves along path `pathId`. */
function pathUsedElsewhere(doc: SceneDoc, pathId: string, clipId: string): boolean {
  return doc.tracks.some((track) => track.clips.some((c) => c.id !== clipId && c.params.pathId === pathId));
}

/** Changes parameters of a path's shape (its position and rotation too); refused when out of range. */
export function setShapeParams(doc: SceneDoc, pathId: string, patch: Record<string, unknown>): SceneDoc {
  return replacePath(doc, pathId, (path) => {
    if (!path.shape) return null;
    const parsed = shapeSchema.safeParse({ ...path.shape, ...patch, kind: path.shape.kind });
    if (!parsed.success) return null;
    return JSON.stringify(parsed.data) === JSON.stringify(path.shape) ? null : withShape(path, parsed.data);
  });
}

/** Sets Smoothness, Closed or the name of a path. */
export function setPathProps(doc: SceneDoc, pathId: string, props: Partial<Pick<MotionPath, 'smoothness' | 'closed' | 'name'>>): SceneDoc {
  return replacePath(doc, pathId, (path) => {
    const next = { ...path };
    if (props.smoothness !== undefined) {
      if (!(props.smoothness >= 0 && props.smoothness <= 1)) return null;
      next.smoothness = props.smoothness;
    }
    if (props.closed !== undefined) next.closed = props.closed;
    if (props.name !== undefined) {
      const name = props.name.trim().slice(0, LIMITS.nameLength);
      if (!name) return null;
      next.name = name;
    }
    return next.smoothness === path.smoothness && next.closed === path.closed && next.name === path.name ? null : next;
  });
}

/** Moves one vertex; a parametric shape becomes freeform. */
export function moveVertex(doc: SceneDoc, pathId: string, index: number, point: Vec3): SceneDoc {
  return replacePath(doc, pathId, (path) => {
    if (!inRange(point) || index < 0 || index >= path.points.length) return null;
    const old = path.points[index]!;
    if (!path.shape && old[0] === point[0] && old[1] === point[1] && old[2] === point[2]) return null;
    const points = [...path.points];
    points[index] = [point[0], point[1], point[2]];
    return freeform({ ...path, points });
  });
}

/** Inserts a vertex so that it becomes vertex `index`; a parametric shape becomes freeform. */
export function insertVertex(doc: SceneDoc, pathId: string, index: number, point: Vec3): SceneDoc {
  return replacePath(doc, pathId, (path) => {
    if (!inRange(point) || index < 0 || index > path.points.length || path.points.length >= LIMITS.pathPoints) return null;
    const points = [...path.points];
    points.splice(index, 0, [point[0], point[1], point[2]]);
    // The new vertex is smooth; the corners after it move up one.
    return freeform(withCorners({ ...path, points }, (path.corners ?? []).map((c) => (c >= index ? c + 1 : c))));
  });
}

/** Removes a vertex, keeping at least two; a parametric shape becomes freeform. */
export function deleteVertex(doc: SceneDoc, pathId: string, index: number): SceneDoc {
  return replacePath(doc, pathId, (path) => {
    if (path.points.length <= 2 || index < 0 || index >= path.points.length) return null;
    const corners = (path.corners ?? []).filter((c) => c !== index).map((c) => (c > index ? c - 1 : c));
    return freeform(withCorners({ ...path, points: path.points.filter((_, i) => i !== index) }, corners));
  });
}

/** Makes a vertex a corner (sharp at any Smoothness) or smooth; a parametric shape becomes freeform. */
export function setVertexCorner(doc: SceneDoc, pathId: string, index: number, corner: boolean): SceneDoc {
  return replacePath(doc, pathId, (path) => {
    if (index < 0 || index >= path.points.length) return null;
    const corners = new Set(path.corners ?? []);
    if (corners.has(index) === corner) return null;
    if (corner) corners.add(index);
    else corners.delete(index);
    return freeform(withCorners(path, corners));
  });
}

/** Whether vertex `index` of a path is a corner. */
export const isCorner = (path: Pick<MotionPath, 'corners'>, index: number) => path.corners?.includes(index) ?? false;

/** Moves a whole path (paper Figure 2h); clips keep their timing, so the animation follows. A shape stays a shape. */
export function translatePath(doc: SceneDoc, pathId: string, delta: Vec3): SceneDoc {
  if (delta.every((d) => d === 0)) return doc;
  return replacePath(doc, pathId, (path) => {
    if (path.shape) {
      const p = path.shape.position;
      const position: Vec3 = [p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]];
      return inRange(position) ? withShape(path, { ...path.shape, position }) : null;
    }
    const points = path.points.map((p): Vec3 => [p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]]);
    return points.every(inRange) ? { ...path, points } : null;
  });
}

function freeform(path: MotionPath): MotionPath {
  const { shape: _shape, ...rest } = path;
  return rest;
}

/** Paths in use by Motion Path clips of tracks on `objectId` (directly or through a group). */
export function pathsOfObject(doc: SceneDoc, objectId: string): string[] {
  const ids = new Set<string>();
  for (const track of doc.tracks) {
    if (!targetObjectIds(doc, track.target).includes(objectId)) continue;
    for (const clip of track.clips) if (typeof clip.params.pathId === 'string') ids.add(clip.params.pathId);
  }
  return doc.paths.filter((p) => ids.has(p.id)).map((p) => p.id);
}
