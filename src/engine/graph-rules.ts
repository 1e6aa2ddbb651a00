// The connection rules of the node graph (paper §5.1), checked as a connection is made in the
// editor and again when a document is read: an output connects only to an input of its type, a
// node never feeds itself or its own inputs (no cycles), and an input takes one edge (one Action
// per Effect, one Animation node per Action) — a new connection replaces the old one there.
import { NODE_HANDLES, type HandleType } from './graph-handles';
import type { GraphEdge, NodeGraph } from './schema';

export interface Connection {
  source: string;
  target: string;
  sourceHandle?: string | null;
  targetHandle?: string | null;
}

const KIND_NAMES = { animation: 'an Animation node', action: 'an Action node', effect: 'the Effect node' } as const;

/** Whether `from` reaches `to` following edges forward. */
function reaches(graph: Pick<NodeGraph, 'edges'>, from: string, to: string): boolean {
  const seen = new Set<string>();
  const stack = [from];
  while (stack.length) {
    const id = stack.pop()!;
    if (id === to) return true;
    if (seen.has(id)) continue;
    seen.add(id);
    for (const edge of graph.edges) if (edge.source === id) stack.push(edge.target);
  }
  return false;
}

/** Why `connection` may not be made in `graph`, or null when it may. */
export function connectionProblem(graph: NodeGraph, connection: Connection): string | null {
  const source = graph.nodes.find((n) => n.id === connection.source);
  const target = graph.nodes.find((n) => n.id === connection.target);
  if (!source || !target) return 'it connects a node that is not in this graph';
  if (source.id === target.id) return 'a node cannot feed itself';
  const output = connection.sourceHandle as HandleType;
  const input = connection.targetHandle as HandleType;
  if (!NODE_HANDLES[source.kind].outputs.includes(output)) return `${KIND_NAMES[source.kind]} has no "${String(connection.sourceHandle)}" output`;
  if (!NODE_HANDLES[target.kind].inputs.includes(input)) return `${KIND_NAMES[target.kind]} has no "${String(connection.targetHandle)}" input`;
  if (output !== input) return `a ${output} output connects only to a ${output} input`;
  if (reaches(graph, target.id, source.id)) return 'it would make a cycle';
  if (graph.edges.some((e) => e.source === source.id && e.target === target.id && e.targetHandle === input)) return 'these nodes are already connected';
  return null;
}

/** The edge already feeding the input `connection` ends at (a new connection there replaces it). */
export function edgeIntoInput(graph: NodeGraph, connection: Pick<Connection, 'target' | 'targetHandle'>): GraphEdge | undefined {
  return graph.edges.find((e) => e.target === connection.target && e.targetHandle === connection.targetHandle);
}
