// paper §5.1–5.2: every clip runs through a node cluster, Animation → Action → Effect.
// Presets are factories that build clusters; a track without a graph of its own runs its preset's.
// The Effect node names the stylization (or Custom, §5.3); the Action node may be any Action the
// registry knows, so a graph can swap a preset's Action (Figure 8d).
import { DEFAULT_CURVE } from './curve';
import { effectModule, type ActionType, type Stylization } from './registry';
import type { CurvePoint, GraphNode, NodeGraph, SceneDoc, Track } from './schema';

export interface ResolvedCluster {
  /** The Animation node's curve points. */
  curve: readonly CurvePoint[];
  action: ActionType;
  /** A Custom Effect node uses the curve as drawn; a preset's applies its curve rule (Easing). */
  custom: boolean;
}

/** Where a preset factory lays out its three nodes (graph-local coordinates). */
export const PRESET_LAYOUT = { animation: { x: 0, y: 0 }, action: { x: 250, y: 0 }, effect: { x: 500, y: 0 } } as const;

export function presetGraph(stylization: Stylization, id: string, name: string = effectModule(stylization).label): NodeGraph {
  return {
    id,
    name,
    nodes: [
      { id: `${id}-animation`, kind: 'animation', position: { ...PRESET_LAYOUT.animation }, curve: DEFAULT_CURVE.map((p) => ({ ...p })) },
      { id: `${id}-action`, kind: 'action', position: { ...PRESET_LAYOUT.action }, action: effectModule(stylization).action as ActionType },
      { id: `${id}-effect`, kind: 'effect', position: { ...PRESET_LAYOUT.effect }, stylization },
    ],
    edges: [
      { id: `${id}-e1`, source: `${id}-animation`, target: `${id}-action`, sourceHandle: 'progress', targetHandle: 'progress' },
      { id: `${id}-e2`, source: `${id}-action`, target: `${id}-effect`, sourceHandle: 'action', targetHandle: 'action' },
    ],
  };
}

/**
 * `incomplete`: the graph is well formed but its cluster is not wired up (the user is mid-edit);
 * its track is kept and its clips are drawn inactive. Otherwise the track cannot run at all.
 */
export type Resolution = { ok: true; cluster: ResolvedCluster } | { ok: false; problem: string; incomplete: boolean };

/** The node feeding `nodeId`'s input handle `handle`, if an edge connects one. */
export function inputNode(graph: NodeGraph, nodeId: string, handle: string): GraphNode | undefined {
  const edge = graph.edges.find((e) => e.target === nodeId && e.targetHandle === handle);
  return edge ? graph.nodes.find((n) => n.id === edge.source) : undefined;
}

export function effectNodeOf(graph: NodeGraph): Extract<GraphNode, { kind: 'effect' }> | undefined {
  return graph.nodes.find((n): n is Extract<GraphNode, { kind: 'effect' }> => n.kind === 'effect');
}

/** Follows the graph's edges from its Effect node back to the Action and Animation nodes. */
export function resolveCluster(graph: NodeGraph, stylization: Stylization): Resolution {
  const effects = graph.nodes.filter((n) => n.kind === 'effect');
  if (effects.length !== 1) return { ok: false, incomplete: false, problem: `graph "${graph.id}" needs exactly one Effect node, has ${effects.length}` };
  const effect = effectNodeOf(graph)!;
  if (effect.stylization !== stylization) {
    return { ok: false, incomplete: false, problem: `graph "${graph.id}" runs ${effect.stylization}, but the track is ${stylization}` };
  }
  const action = inputNode(graph, effect.id, 'action');
  if (action?.kind !== 'action') return { ok: false, incomplete: true, problem: 'no Action node is connected to the Effect node' };
  const animation = inputNode(graph, action.id, 'progress');
  if (animation?.kind !== 'animation') return { ok: false, incomplete: true, problem: 'no Animation node is connected to the Action node' };
  return { ok: true, cluster: { curve: animation.curve, action: action.action, custom: effectModule(stylization).custom === true } };
}

const presetClusters = new Map<Stylization, ResolvedCluster>();

/** The cluster a preset factory builds, resolved through the same path as a user's graph. */
export function presetCluster(stylization: Stylization): ResolvedCluster {
  let cluster = presetClusters.get(stylization);
  if (!cluster) {
    const result = resolveCluster(presetGraph(stylization, `preset-${stylization}`), stylization);
    if (!result.ok) throw new Error(result.problem);
    cluster = result.cluster;
    presetClusters.set(stylization, cluster);
  }
  return cluster;
}

/** The cluster a track's clips run through: its own graph's, or its preset's. */
export function resolveTrackCluster(doc: Pick<SceneDoc, 'graphs'>, track: Pick<Track, 'graphId' | 'stylization'>): Resolution {
  if (track.graphId === null) {
    if (effectModule(track.stylization).custom) return { ok: false, incomplete: false, problem: 'a Custom track needs a node graph of its own' };
    return { ok: true, cluster: presetCluster(track.stylization) };
  }
  const graph = doc.graphs.find((g) => g.id === track.graphId);
  return graph ? resolveCluster(graph, track.stylization) : { ok: false, incomplete: false, problem: `no graph "${track.graphId}" in this scene` };
}

/** The cluster a track's clips run through, or null while its graph's cluster is incomplete. */
export function runningCluster(doc: Pick<SceneDoc, 'graphs'>, track: Pick<Track, 'graphId' | 'stylization'>): ResolvedCluster | null {
  const result = resolveTrackCluster(doc, track);
  return result.ok ? result.cluster : null;
}

/**
 * The cluster whose parameters a track's clips carry. While its graph is incomplete they keep
 * the ones they had; this gives the preset's, for callers that need some schema (new clips).
 */
export function trackCluster(doc: Pick<SceneDoc, 'graphs'>, track: Pick<Track, 'graphId' | 'stylization'>): ResolvedCluster {
  return runningCluster(doc, track) ?? presetCluster(track.stylization);
}
