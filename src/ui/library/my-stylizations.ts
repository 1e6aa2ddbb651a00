// paper §5.3: the custom stylizations of the scene, for the library's "My stylizations": every
// node graph whose Effect node is Custom, under the name it was given. Dropping one adds a clip
// running that very graph (shared: editing it changes every object it was dropped on, Figure 8f).
import { effectNodeOf, resolveCluster } from '../../engine/cluster';
import { actionModule, effectModule, type Stylization } from '../../engine/registry';
import type { SceneDoc } from '../../engine/schema';
import type { PresetInfo } from '../../engine/presets';
import { graphUsers } from '../../store/graph-edits';

export interface LibraryEntry extends PresetInfo {
  /** The custom stylization's node graph; absent for a preset. */
  graphId?: string;
}

export function myStylizations(doc: Pick<SceneDoc, 'graphs' | 'tracks'>): LibraryEntry[] {
  return doc.graphs.flatMap((graph) => {
    const effect = effectNodeOf(graph);
    if (!effect || !effectModule(effect.stylization).custom) return [];
    const stylization: Stylization = effect.stylization;
    const resolved = resolveCluster(graph, stylization);
    const users = graphUsers(doc, graph.id).length;
    const what = resolved.ok ? actionModule(resolved.cluster.action).label : 'incomplete cluster';
    return [{ stylization, graphId: graph.id, label: graph.name || 'Custom', icon: effectModule(stylization).icon, description: `Custom · ${what} · on ${users} track${users === 1 ? '' : 's'}` }];
  });
}
