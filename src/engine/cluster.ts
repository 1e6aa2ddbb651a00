// paper §5.1–5.2: every clip runs through a node cluster, Animation → Action → Effect.
// Presets are factories that build clusters; a track without a graph of its own runs its preset's.
// The Effect node names the stylization (or Custom, §5.3); the Action node may be any Action the
// registry knows, so a graph can swap a preset's Action (Figure 8d).
import { DEFAULT_CURVE } from './curve';
import { effectModule, type ActionType, type Stylization } from './registry';
import type { CurvePoint, NodeGraph, SceneDoc, Track } from './schema';

export interface ResolvedCluster {
  /** The Animation node's curve points. */
  curve: readonly CurvePoint[];
  action: ActionType;
  /** A Custom Effect node uses the curve as drawn; a preset's applies its curve rule (Easing). */
  custom: boolean;
}

export function presetGraph(stylization: Stylization, id: string, name: string = stylization): NodeGraph {
  return {
    id,
    name,
    nodes: [
      { id: `${id}-animation`, kind: 'animation', position: { x: 0, y: 0 }, curve: DEFAULT_CURVE.map((p) => ({ ...p })) },
      { id: `${id}-action`, kind: 'action', position: { x: 240, y: 0 }, action: effectModule(stylization).action as ActionType },
      { id: `${id}-effect`, kind: 'effect', position: { x: 480, y: 0 }, stylization },
    ],
    edges: [
      { id: `${id}-e1`, source: `${id}-animation`, target: `${id}-action` },
      { id: `${id}-e2`, source: `${id}-action`, target: `${id}-effect` },
    ],
  };
}

export type Resolution = { ok: true; cluster: ResolvedCluster } | { ok: false; problem: string };

/** Follows the graph's edges from its Effect node back to the Action and Animation nodes. */
export function resolveCluster(graph: NodeGraph, stylization: Stylization): Resolution {
  const effects = graph.nodes.filter((n) => n.kind === 'effect');
  if (effects.length !== 1) return { ok: false, problem: `graph "${graph.id}" needs exactly one Effect node, has ${effects.length}` };
  const effect = effects[0]!;
  if (effect.kind !== 'effect') throw new Error('unreachable');
  if (effect.stylization !== stylization && effect.stylization !== 'custom') {
    return { ok: false, problem: `graph "${graph.id}" runs ${effect.stylization}, but the track is ${stylization}` };
  }
  const byId = new Map(graph.nodes.map((n) => [n.id, n]));
  const inputOf = (targetId: string, kind: 'action' | 'animation') =>
    graph.edges.map((e) => (e.target === targetId ? byId.get(e.source) : undefined)).find((n) => n?.kind === kind);
  const action = inputOf(effect.id, 'action');
  if (!action || action.kind !== 'action') return { ok: false, problem: `graph "${graph.id}": no Action node is connected to the Effect node` };
  const animation = inputOf(action.id, 'animation');
  if (!animation || animation.kind !== 'animation') return { ok: false, problem: `graph "${graph.id}": no Animation node is connected to the Action node` };
  return { ok: true, cluster: { curve: animation.curve, action: action.action, custom: effect.stylization === 'custom' } };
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
  if (track.graphId === null) return { ok: true, cluster: presetCluster(track.stylization) };
  const graph = doc.graphs.find((g) => g.id === track.graphId);
  return graph ? resolveCluster(graph, track.stylization) : { ok: false, problem: `no graph "${track.graphId}" in this scene` };
}

/** The cluster of a track of a restored document (restore drops tracks whose graph does not resolve). */
export function trackCluster(doc: SceneDoc, track: Track): ResolvedCluster {
  const result = resolveTrackCluster(doc, track);
  return result.ok ? result.cluster : presetCluster(track.stylization);
}
