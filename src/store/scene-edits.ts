// Document edits of objects, groups, tracks and the scene's settings (clip edits are in
// edits.ts); pure (doc, args) → doc, returning the same document when nothing changes.
import { LIMITS, SCENE_FORMAT, SCENE_VERSION, type SceneDoc } from '../engine/schema';
import { freshId } from './edits';

export function renameObject(doc: SceneDoc, objectId: string, name: string): SceneDoc {
  const trimmed = name.trim().slice(0, 120);
  const object = doc.objects.find((o) => o.id === objectId);
  if (!object || !trimmed || object.name === trimmed) return doc;
  return { ...doc, objects: doc.objects.map((o) => (o.id === objectId ? { ...o, name: trimmed } : o)) };
}

export function renameGroup(doc: SceneDoc, groupId: string, name: string): SceneDoc {
  const trimmed = name.trim().slice(0, 120);
  const group = doc.groups.find((g) => g.id === groupId);
  if (!group || !trimmed || group.name === trimmed) return doc;
  return { ...doc, groups: doc.groups.map((g) => (g.id === groupId ? { ...g, name: trimmed } : g)) };
}

export function setObjectColor(doc: SceneDoc, objectId: string, color: string): SceneDoc {
  if (!/^#[0-9a-fA-F]{6}$/.test(color)) return doc;
  return { ...doc, objects: doc.objects.map((o) => (o.id === objectId ? { ...o, color } : o)) };
}

export function setTrackMuted(doc: SceneDoc, trackId: string, muted: boolean): SceneDoc {
  if (!doc.tracks.some((t) => t.id === trackId && t.muted !== muted)) return doc;
  return { ...doc, tracks: doc.tracks.map((t) => (t.id === trackId ? { ...t, muted } : t)) };
}

export function deleteTrack(doc: SceneDoc, trackId: string): SceneDoc {
  if (!doc.tracks.some((t) => t.id === trackId)) return doc;
  return { ...doc, tracks: doc.tracks.filter((t) => t.id !== trackId) };
}

export const MAX_SCENE_SECONDS = 3600;

export function renameScene(doc: SceneDoc, name: string): SceneDoc {
  const trimmed = name.trim().slice(0, LIMITS.nameLength);
  if (!trimmed || trimmed === doc.name) return doc;
  return { ...doc, name: trimmed };
}

/** A new, empty scene: a floor, the default settings, nothing else. */
export function emptyScene(name = 'Untitled'): SceneDoc {
  return {
    format: SCENE_FORMAT,
    version: SCENE_VERSION,
    name,
    settings: { fps: 30, duration: 4 },
    objects: [{ id: 'floor', name: 'Floor', model: 'floor', position: [0, 0, 0], rotation: [0, 0, 0], scale: [1, 1, 1], color: '#d9d4c7', hidden: false, collider: true }],
    groups: [],
    paths: [],
    graphs: [],
    tracks: [],
  };
}

/** The end of the last clip, in seconds (0 without clips). */
export function lastClipEnd(doc: SceneDoc): number {
  let end = 0;
  for (const track of doc.tracks) for (const clip of track.clips) end = Math.max(end, clip.start + clip.duration);
  return end;
}

export function setSceneDuration(doc: SceneDoc, seconds: number): SceneDoc {
  if (!Number.isFinite(seconds) || seconds <= 0 || seconds > MAX_SCENE_SECONDS || seconds === doc.settings.duration) return doc;
  return { ...doc, settings: { ...doc.settings, duration: seconds } };
}

/** Groups objects (paper Figure 1b); a track on the group applies its clips to every member. */
export function groupObjects(doc: SceneDoc, objectIds: readonly string[], name?: string): { doc: SceneDoc; groupId: string | null } {
  const members = [...new Set(objectIds)].filter((id) => doc.objects.some((o) => o.id === id));
  if (members.length < 2) return { doc, groupId: null };
  const groupId = freshId(doc, 'group');
  const groupName = name?.trim() || `Group ${doc.groups.length + 1}`;
  return { doc: { ...doc, groups: [...doc.groups, { id: groupId, name: groupName, members }] }, groupId };
}

/** Removes a group and the tracks bound to it; its objects stay. */
export function ungroup(doc: SceneDoc, groupId: string): SceneDoc {
  if (!doc.groups.some((g) => g.id === groupId)) return doc;
  return {
    ...doc,
    groups: doc.groups.filter((g) => g.id !== groupId),
    tracks: doc.tracks.filter((t) => !(t.target.kind === 'group' && t.target.id === groupId)),
  };
}
