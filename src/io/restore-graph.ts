// Restoring a node graph element by element (after Excalidraw's restore): a bad node or edge is
// dropped with a warning naming it and why, and the rest of the graph loads. Edges are checked
// once node ids are unique, by the same connection rules the editor applies (engine/graph-rules).
import { z } from 'zod/mini';
import { connectionProblem, edgeIntoInput } from '../engine/graph-rules';
import { graphEdgeSchema, graphNodeSchema, graphSchema, LIMITS, type GraphEdge, type NodeGraph } from '../engine/schema';
import { elementLabel, formatProblem, type JsonPath } from './issue-messages';

type Warn = (message: string) => void;

/** The graph with its nodes and edges unread: each is restored on its own. */
export const graphShellSchema = z.extend(graphSchema, {
  nodes: z.array(z.unknown()).check(z.maxLength(LIMITS.graphNodes)),
  edges: z.array(z.unknown()).check(z.maxLength(LIMITS.graphNodes * 4)),
});
export type GraphShell = z.infer<typeof graphShellSchema>;

/** A graph whose edges are still raw: they are checked after node ids are made unique. */
export type GraphWithRawEdges = Omit<NodeGraph, 'edges'> & { edges: unknown[] };

export function restoreGraphNodes(shell: GraphShell, index: number, warn: Warn): GraphWithRawEdges {
  const nodes: NodeGraph['nodes'] = [];
  shell.nodes.forEach((raw, n) => {
    const result = graphNodeSchema.safeParse(raw, { reportInput: true });
    if (result.success) nodes.push(result.data);
    else warn(`${formatProblem(result.error, ['graphs', index, 'nodes', n])}; dropped ${elementLabel('node', raw)}`);
  });
  return { ...shell, nodes };
}

export function restoreGraphEdges(graph: GraphWithRawEdges, index: number, warn: Warn): NodeGraph {
  const restored: NodeGraph = { ...graph, edges: [] };
  const edgeIds = new Set<string>();
  graph.edges.forEach((raw, e) => {
    const where: JsonPath = ['graphs', index, 'edges', e];
    const result = graphEdgeSchema.safeParse(raw, { reportInput: true });
    if (!result.success) return warn(`${formatProblem(result.error, where)}; dropped ${elementLabel('edge', raw)}`);
    const edge: GraphEdge = result.data;
    const problem = edgeIds.has(edge.id) ? 'its id is used by another edge' : connectionProblem(restored, edge) ?? (edgeIntoInput(restored, edge) ? 'that input is already connected' : null);
    if (problem) return warn(`graphs[${index}].edges[${e}]: ${problem}; dropped edge "${edge.id}"`);
    edgeIds.add(edge.id);
    restored.edges.push(edge);
  });
  return restored;
}
