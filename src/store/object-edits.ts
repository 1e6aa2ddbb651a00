// Object edits: add from the bundled models, remove, duplicate, place (rest pose) and hide.
// Pure (doc, args) → doc like the other edits; the same document back when nothing changes.
import { objectBox } from '../engine/model-box';
import { LIMITS, MAX_COORDINATE, type SceneDoc, type SceneObject, type Track, type Vec3 } from '../engine/schema';
import { freshId } from './edits';

/** Bundled models the Add menu offers, with the name and colour a new object gets. */
export const ADDABLE_MODELS: readonly { model: string; label: string; color: string }[] = [
  { model: 'ball', label: 'Ball', color: '#e8412c' },
  { model: 'duck', label: 'Duck', color: '#f2c230' },
  { model: 'fish', label: 'Fish', color: '#3d8fd6' },
  { model: 'box', label: 'Box', color: '#8bc34a' },
  { model: 'cylinder', label: 'Cylinder', color: '#9c6ade' },
  { model: 'cone', label: 'Cone', color: '#ff8a3d' },
  { model: 'torus', label: 'Torus', color: '#26a69a' },
  { model: 'capsule', label: 'Capsule', color: '#ec6f9f' },
];

/** New objects go along x this far apart, the first free spot nearest the middle. */
const SLOT = 1.5;

/** "Duck", "Duck 2", …: the first name no object has. */
function freshName(doc: SceneDoc, base: string): string {
  const names = new Set(doc.objects.map((o) => o.name));
  if (!names.has(base)) return base;
  for (let n = 2; ; n++) if (!names.has(`${base} ${n}`)) return `${base} ${n}`;
}

function freeSlotX(doc: SceneDoc, z: number): number {
  const taken = (x: number) => doc.objects.some((o) => o.model !== 'floor' && Math.abs(o.position[0] - x) < SLOT * 0.75 && Math.abs(o.position[2] - z) < SLOT * 0.75);
  for (let i = 0; i < 40; i++) {
    const x = (i % 2 ? 1 : -1) * Math.ceil(i / 2) * SLOT + 0; // + 0: no -0 in documents
    if (!taken(x)) return x;
  }
  return 0;
}

/** Adds a bundled model standing on the floor at the first free spot along x, in front (z = 1.5). */
export function addObject(doc: SceneDoc, model: string): { doc: SceneDoc; objectId: string | null } {
  const entry = ADDABLE_MODELS.find((m) => m.model === model);
  if (!entry || doc.objects.length >= LIMITS.objects) return { doc, objectId: null };
  const objectId = freshId(doc, model);
  const box = objectBox({ model, custom: undefined });
  const z = 1.5;
  const object: SceneObject = {
    id: objectId,
    name: freshName(doc, entry.label),
    model,
    position: [freeSlotX(doc, z), -box.min[1], z],
    rotation: [0, 0, 0],
    scale: [1, 1, 1],
    color: entry.color,
    hidden: false,
    collider: true,
  };
  return { doc: { ...doc, objects: [...doc.objects, object] }, objectId };
}

/** Removes objects, their tracks, and them from groups; a group left empty goes with its tracks. */
export function removeObjects(doc: SceneDoc, objectIds: readonly string[]): SceneDoc {
  const ids = new Set(objectIds.filter((id) => doc.objects.some((o) => o.id === id)));
  if (ids.size === 0) return doc;
  const groups = doc.groups.map((g) => ({ ...g, members: g.members.filter((m) => !ids.has(m)) }));
  const emptied = new Set(groups.filter((g) => g.members.length === 0).map((g) => g.id));
  return {
    ...doc,
    objects: doc.objects.filter((o) => !ids.has(o.id)),
    groups: groups.filter((g) => !emptied.has(g.id)),
    tracks: doc.tracks.filter((t) => !(t.target.kind === 'object' ? ids.has(t.target.id) : emptied.has(t.target.id))),
  };
}

/** How far a duplicate stands from its original. */
export const DUPLICATE_OFFSET: Vec3 = [SLOT, 0, 0];

/**
 * Duplicates objects with their tracks and clips, offset by DUPLICATE_OFFSET; a motion path one of
 * the copied clips follows is copied and offset too, so the copy moves beside the original.
 */
export function duplicateObjects(doc: SceneDoc, objectIds: readonly string[]): { doc: SceneDoc; objectIds: string[] } {
  const originals = doc.objects.filter((o) => objectIds.includes(o.id));
  if (originals.length === 0 || doc.objects.length + originals.length > LIMITS.objects) return { doc, objectIds: [] };
  const taken = new Set<string>();
  const shift = (p: Vec3): Vec3 => [p[0] + DUPLICATE_OFFSET[0], p[1] + DUPLICATE_OFFSET[1], p[2] + DUPLICATE_OFFSET[2]];
  let next = doc;
  const created: string[] = [];
  for (const original of originals) {
    const objectId = freshId(next, original.id.replace(/-\d+$/, ''), taken);
    created.push(objectId);
    const copy: SceneObject = { ...structuredClone(original), id: objectId, name: freshName(next, `${original.name} copy`), position: shift(original.position) };
    const paths = [...next.paths];
    const pathCopies = new Map<string, string>();
    const tracks: Track[] = next.tracks
      .filter((t) => t.target.kind === 'object' && t.target.id === original.id)
      .map((t) => ({
        ...structuredClone(t),
        id: freshId(next, `${objectId}-${t.stylization}`, taken),
        target: { kind: 'object' as const, id: objectId },
        clips: t.clips.map((c) => {
          const params = structuredClone(c.params);
          const pathId = params.pathId;
          if (typeof pathId === 'string') {
            const path = next.paths.find((p) => p.id === pathId);
            if (path && !pathCopies.has(pathId)) {
              const id = freshId(next, 'path', taken);
              pathCopies.set(pathId, id);
              paths.push({ ...structuredClone(path), id, name: `${path.name} copy`.slice(0, LIMITS.nameLength), points: path.points.map(shift) });
            }
            if (pathCopies.has(pathId)) params.pathId = pathCopies.get(pathId);
          }
          return { ...structuredClone(c), id: freshId(next, t.stylization, taken), params };
        }),
      }));
    next = { ...next, objects: [...next.objects, copy], paths, tracks: [...next.tracks, ...tracks] };
  }
  return { doc: next, objectIds: created };
}

export interface RestPose {
  position?: Vec3;
  /** Euler degrees, XYZ. */
  rotation?: Vec3;
  scale?: Vec3;
}

const inCoordinates = (v: Vec3) => v.every((x) => Number.isFinite(x) && Math.abs(x) <= MAX_COORDINATE);
const sameVec = (a: Vec3, b: Vec3) => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

/** Sets an object's rest pose (where it stands before any clip); refused when out of range. */
export function setObjectTransform(doc: SceneDoc, objectId: string, pose: RestPose): SceneDoc {
  const object = doc.objects.find((o) => o.id === objectId);
  if (!object) return doc;
  const position = pose.position ?? object.position;
  const rotation = pose.rotation ?? object.rotation;
  const scale = pose.scale ?? object.scale;
  if (!inCoordinates(position) || !inCoordinates(rotation) || !scale.every((s) => Number.isFinite(s) && s > 0 && s <= 1000)) return doc;
  if (sameVec(position, object.position) && sameVec(rotation, object.rotation) && sameVec(scale, object.scale)) return doc;
  return { ...doc, objects: doc.objects.map((o) => (o.id === objectId ? { ...o, position, rotation, scale } : o)) };
}

export function setObjectsHidden(doc: SceneDoc, objectIds: readonly string[], hidden: boolean): SceneDoc {
  const ids = new Set(objectIds);
  if (!doc.objects.some((o) => ids.has(o.id) && o.hidden !== hidden)) return doc;
  return { ...doc, objects: doc.objects.map((o) => (ids.has(o.id) ? { ...o, hidden } : o)) };
}

/** Marks objects as colliders or not (paper §4.1 event markers: a floor is one, a cloud decoration need not be). */
export function setObjectsCollider(doc: SceneDoc, objectIds: readonly string[], collider: boolean): SceneDoc {
  const ids = new Set(objectIds);
  if (!doc.objects.some((o) => ids.has(o.id) && o.collider !== collider)) return doc;
  return { ...doc, objects: doc.objects.map((o) => (ids.has(o.id) ? { ...o, collider } : o)) };
}
