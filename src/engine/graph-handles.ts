// paper §5.1: the typed handles of the graph's nodes. An output connects only to an input of the
// same type: the Animation node's progress feeds an Action node, an Action node feeds the Effect.
// (Figure 6's time input from the motion path's Animation node is drawn, not stored: arc and
// staging read the motion path's progress through the motion context.)
import type { GraphNode } from './schema';

export const HANDLE_TYPES = ['progress', 'action'] as const;
export type HandleType = (typeof HANDLE_TYPES)[number];

export interface NodeHandles {
  inputs: readonly HandleType[];
  outputs: readonly HandleType[];
}

export const NODE_HANDLES: Readonly<Record<GraphNode['kind'], NodeHandles>> = {
  animation: { inputs: [], outputs: ['progress'] },
  action: { inputs: ['progress'], outputs: ['action'] },
  effect: { inputs: ['action'], outputs: [] },
};

/** The handle an edge leaves a node of `kind` by (v1 documents stored edges without handles). */
export function outputOf(kind: GraphNode['kind']): HandleType | null {
  return NODE_HANDLES[kind].outputs[0] ?? null;
}
