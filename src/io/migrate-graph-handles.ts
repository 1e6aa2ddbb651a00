// Version 1 → 2: the node graph's edges name their handles (`sourceHandle`, `targetHandle`), and
// a track whose graph's Effect node is Custom is a Custom track (paper §5.3). Version 1 stored
// edges as bare node pairs, always Animation → Action → Effect, and let a Custom Effect node run
// under a track of any preset stylization. The raw document is untrusted: anything not shaped as
// expected is passed on untouched for restore to judge.
import { outputOf } from '../engine/graph-handles';
import type { GraphNode } from '../engine/schema';
import type { RawDoc } from './migrations';

const isRecord = (value: unknown): value is Record<string, unknown> => typeof value === 'object' && value !== null && !Array.isArray(value);
const NODE_KINDS: readonly GraphNode['kind'][] = ['animation', 'action', 'effect'];

function upgradeGraph(graph: unknown): unknown {
  if (!isRecord(graph) || !Array.isArray(graph.nodes) || !Array.isArray(graph.edges)) return graph;
  const kinds = new Map<unknown, GraphNode['kind']>();
  for (const node of graph.nodes) if (isRecord(node) && NODE_KINDS.includes(node.kind as GraphNode['kind'])) kinds.set(node.id, node.kind as GraphNode['kind']);
  const edges = graph.edges.map((edge) => {
    if (!isRecord(edge) || ('sourceHandle' in edge && 'targetHandle' in edge)) return edge;
    const kind = kinds.get(edge.source);
    const handle = kind ? outputOf(kind) : null;
    return handle ? { ...edge, sourceHandle: handle, targetHandle: handle } : edge;
  });
  return { ...graph, edges };
}

function customGraphIds(graphs: unknown[]): Set<unknown> {
  const ids = new Set<unknown>();
  for (const graph of graphs) {
    if (isRecord(graph) && Array.isArray(graph.nodes) && graph.nodes.some((n) => isRecord(n) && n.kind === 'effect' && n.stylization === 'custom')) ids.add(graph.id);
  }
  return ids;
}

export function addGraphHandles(doc: RawDoc): RawDoc {
  if (!Array.isArray(doc.graphs)) return doc;
  const custom = customGraphIds(doc.graphs);
  const tracks = Array.isArray(doc.tracks)
    ? doc.tracks.map((track) => (isRecord(track) && track.graphId !== null && custom.has(track.graphId) ? { ...track, stylization: 'custom' } : track))
    : doc.tracks;
  return { ...doc, graphs: doc.graphs.map(upgradeGraph), tracks };
}
