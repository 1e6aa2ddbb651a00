// A track's name on the timeline and in the node graph: its preset's label, or for a custom
// stylization (paper §5.3) the name its node graph was given ("Wing flap").
import { effectModule } from '../../engine/registry';
import type { SceneDoc, Track } from '../../engine/schema';

export function trackLabel(doc: Pick<SceneDoc, 'graphs'>, track: Pick<Track, 'stylization' | 'graphId'>): string {
  const effect = effectModule(track.stylization);
  if (!effect.custom) return effect.label;
  return doc.graphs.find((g) => g.id === track.graphId)?.name || effect.label;
}
