// Duplicate ids in a restored document: every later holder of an id is renamed (`id` → `id-2`),
// and references keep pointing at the first. Linear in the number of ids: each base id keeps the
// next suffix to try, so 100,000 copies of one id do not retry `id-2`, `id-3`, … each time.

interface Entry<T> {
  item: T;
  index: number;
}
interface Warn {
  warn(message: string): void;
}
type Identified = { id: string };

const MAX_ID_LENGTH = 64;

class Namespace {
  private readonly taken = new Set<string>();
  private readonly nextSuffix = new Map<string, number>();

  /** The id itself when free, else a fresh `id-N`; either way it is taken from now on. */
  claim(id: string): string {
    if (!this.taken.has(id)) {
      this.taken.add(id);
      return id;
    }
    let n = this.nextSuffix.get(id) ?? 2;
    let fresh: string;
    do {
      const suffix = `-${n++}`;
      fresh = `${id.slice(0, MAX_ID_LENGTH - suffix.length)}${suffix}`;
    } while (this.taken.has(fresh));
    this.nextSuffix.set(id, n);
    this.taken.add(fresh);
    return fresh;
  }
}

function renameIn<T extends Identified>(entries: readonly Entry<T>[], where: (index: number) => string, names: Namespace, report: Warn): void {
  for (const { item, index } of entries) {
    const fresh = names.claim(item.id);
    if (fresh === item.id) continue;
    report.warn(`${where(index)}.id: "${item.id}" was used twice; renamed to "${fresh}"`);
    item.id = fresh;
  }
}

export interface IdLists {
  objects?: readonly Entry<Identified>[];
  groups?: readonly Entry<Identified>[];
  paths?: readonly Entry<Identified>[];
  graphs?: readonly Entry<Identified & { nodes: Identified[] }>[];
  /** `clipIndex` gives each clip's index in the input, for the messages. */
  tracks?: readonly (Entry<Identified & { clips: Identified[] }> & { clipIndex?: readonly number[] })[];
}

export function repairDuplicateIds(lists: IdLists, report: Warn): void {
  // Objects and groups share a namespace: a track's target names one of either.
  const targets = new Namespace();
  renameIn(lists.objects ?? [], (i) => `objects[${i}]`, targets, report);
  renameIn(lists.groups ?? [], (i) => `groups[${i}]`, targets, report);
  renameIn(lists.paths ?? [], (i) => `paths[${i}]`, new Namespace(), report);
  renameIn(lists.graphs ?? [], (i) => `graphs[${i}]`, new Namespace(), report);
  for (const { item: graph, index } of lists.graphs ?? []) {
    renameIn(graph.nodes.map((item, n) => ({ item, index: n })), (n) => `graphs[${index}].nodes[${n}]`, new Namespace(), report);
  }
  renameIn(lists.tracks ?? [], (i) => `tracks[${i}]`, new Namespace(), report);
  // Clip ids are unique across the whole scene: a selection names clips alone.
  const clips = new Namespace();
  for (const { item: track, index, clipIndex } of lists.tracks ?? []) {
    renameIn(track.clips.map((item, c) => ({ item, index: clipIndex?.[c] ?? c })), (c) => `tracks[${index}].clips[${c}]`, clips, report);
  }
}

