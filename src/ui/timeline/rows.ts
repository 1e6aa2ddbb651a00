// The timeline's rows: one per object and per group, each with the tracks bound to it.
import type { SceneDoc, Track } from '../../engine/schema';
import type { Target } from '../../store/edits';

export interface TimelineRow {
  target: Target;
  /** Unique across objects and groups (restore keeps their ids in one namespace). */
  id: string;
  name: string;
  /** For groups: the members' names. */
  detail: string | null;
  tracks: Track[];
}

export function timelineRows({ objects, groups, tracks }: Pick<SceneDoc, 'objects' | 'groups' | 'tracks'>): TimelineRow[] {
  const tracksOf = (target: Target) => tracks.filter((t) => t.target.kind === target.kind && t.target.id === target.id);
  const objectName = new Map(objects.map((o) => [o.id, o.name]));
  return [
    ...objects.map((o): TimelineRow => {
      const target: Target = { kind: 'object', id: o.id };
      return { target, id: o.id, name: o.name, detail: null, tracks: tracksOf(target) };
    }),
    ...groups.map((g): TimelineRow => {
      const target: Target = { kind: 'group', id: g.id };
      return { target, id: g.id, name: g.name, detail: g.members.map((m) => objectName.get(m) ?? m).join(', '), tracks: tracksOf(target) };
    }),
  ];
}

export function targetName(doc: SceneDoc, target: Target): string {
  const list = target.kind === 'object' ? doc.objects : doc.groups;
  return list.find((item) => item.id === target.id)?.name ?? target.id;
}
