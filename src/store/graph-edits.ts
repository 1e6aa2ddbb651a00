// Node graph edits (paper §4.1 "Node graph", §5.1–5.3): small pure functions (doc, args) → doc,
// like the clip edits. Each names the track whose cluster it edits. A preset track runs its
// factory cluster until its cluster is first edited; then it gets a graph of its own in the
// document (made by `ownGraph`, with the node ids the editor already showed). A graph several
// tracks share is edited for all of them. After an edit, every track running the graph follows
// it: its stylization is the Effect node's type, and its clips' parameters are the Action's it
// now runs (kept where they still fit, so the clips keep their timing and what they can).
import { effectNodeOf, presetGraph, runningCluster } from '../engine/cluster';
import { connectionProblem, edgeIntoInput, type Connection } from '../engine/graph-rules';
import type { ActionType } from '../engine/registry';
import type { CurvePoint, GraphEdge, GraphNode, NodeGraph, SceneDoc, Stylization, Track } from '../engine/schema';
import { paramsFor } from './action-edits';
import { freshId } from './edits';

export interface Position {
  x: number;
  y: number;
}

/** The graph a track's cluster is drawn from: its own, or the one its first edit would give it. */
export function trackGraph(doc: SceneDoc, track: Track): NodeGraph {
  const own = track.graphId === null ? undefined : doc.graphs.find((g) => g.id === track.graphId);
  return own ?? presetGraph(track.stylization, freshId(doc, `${track.id}-graph`));
}

/** The tracks running `graphId`. */
export function graphUsers(doc: Pick<SceneDoc, 'tracks'>, graphId: string | null): Track[] {
  return graphId === null ? [] : doc.tracks.filter((t) => t.graphId === graphId);
}

/** The document with the track running a graph of its own (the preset's cluster made real), and that graph. */
export function ownGraph(doc: SceneDoc, trackId: string): { doc: SceneDoc; graph: NodeGraph } | null {
  const track = doc.tracks.find((t) => t.id === trackId);
  if (!track) return null;
  const graph = trackGraph(doc, track);
  if (track.graphId === graph.id) return { doc, graph };
  return {
    doc: { ...doc, graphs: [...doc.graphs, graph], tracks: doc.tracks.map((t) => (t === track ? { ...t, graphId: graph.id } : t)) },
    graph,
  };
}

/** Every track running `graphId` made to follow it: stylization from its Effect node, parameters for its Action. */
function followGraph(before: SceneDoc, after: SceneDoc, graphId: string): SceneDoc {
  const graph = after.graphs.find((g) => g.id === graphId);
  const effect = graph && effectNodeOf(graph);
  if (!effect) return after;
  let changed = false;
  const tracks = after.tracks.map((track) => {
    if (track.graphId !== graphId) return track;
    const old = before.tracks.find((t) => t.id === track.id) ?? track;
    const oldAction = runningCluster(before, old)?.action ?? null;
    const moved: Track = { ...track, stylization: effect.stylization };
    const action = runningCluster(after, moved)?.action ?? null;
    // Incomplete: the clips keep their parameters until a connection completes the cluster.
    if (!action || (action === oldAction && moved.stylization === old.stylization)) {
      if (moved.stylization === track.stylization) return track;
      changed = true;
      return moved;
    }
    changed = true;
    return { ...moved, clips: moved.clips.map((clip) => ({ ...clip, params: paramsFor(moved.stylization, action, clip.params) })) };
  });
  return changed ? { ...after, tracks } : after;
}

/** Applies `change` to the graph `trackId` runs (made its own first); `change` returns null to refuse. */
export function editTrackGraph(doc: SceneDoc, trackId: string, change: (graph: NodeGraph) => NodeGraph | null): SceneDoc {
  const owned = ownGraph(doc, trackId);
  if (!owned) return doc;
  const next = change(owned.graph);
  if (!next || next === owned.graph) return doc;
  const edited = { ...owned.doc, graphs: owned.doc.graphs.map((g) => (g.id === next.id ? next : g)) };
  return followGraph(doc, edited, next.id);
}

const updateNode = (graph: NodeGraph, nodeId: string, update: (node: GraphNode) => GraphNode | null): NodeGraph | null => {
  const node = graph.nodes.find((n) => n.id === nodeId);
  const updated = node && update(node);
  return updated ? { ...graph, nodes: graph.nodes.map((n) => (n === node ? updated : n)) } : null;
};

export function moveGraphNode(doc: SceneDoc, trackId: string, nodeId: string, position: Position): SceneDoc {
  if (!Number.isFinite(position.x) || !Number.isFinite(position.y)) return doc;
  return editTrackGraph(doc, trackId, (graph) =>
    updateNode(graph, nodeId, (node) => (node.position.x === position.x && node.position.y === position.y ? null : { ...node, position: { x: position.x, y: position.y } })),
  );
}

/** Why `connection` may not be made in the graph `trackId` runs, or null. */
export function trackConnectionProblem(doc: SceneDoc, trackId: string, connection: Connection): string | null {
  const track = doc.tracks.find((t) => t.id === trackId);
  return track ? connectionProblem(trackGraph(doc, track), connection) : 'no such track';
}

/** Connects two nodes' handles; an edge already feeding that input is replaced (one Action per Effect). */
export function connectNodes(doc: SceneDoc, trackId: string, connection: Connection): SceneDoc {
  return editTrackGraph(doc, trackId, (graph) => {
    if (connectionProblem(graph, connection)) return null;
    const replaced = edgeIntoInput(graph, connection);
    const edge: GraphEdge = {
      id: freshEdgeId(graph),
      source: connection.source,
      target: connection.target,
      sourceHandle: connection.sourceHandle as GraphEdge['sourceHandle'],
      targetHandle: connection.targetHandle as GraphEdge['targetHandle'],
    };
    return { ...graph, edges: [...graph.edges.filter((e) => e !== replaced), edge] };
  });
}

function freshEdgeId(graph: NodeGraph): string {
  const used = new Set(graph.edges.map((e) => e.id));
  for (let n = graph.edges.length + 1; ; n++) if (!used.has(`${graph.id}-e${n}`)) return `${graph.id}-e${n}`;
}

function freshNodeId(graph: NodeGraph, kind: string): string {
  const used = new Set(graph.nodes.map((n) => n.id));
  for (let n = 1; ; n++) if (!used.has(`${graph.id}-${kind}-${n}`)) return `${graph.id}-${kind}-${n}`;
}

export function removeEdges(doc: SceneDoc, trackId: string, edgeIds: readonly string[]): SceneDoc {
  const ids = new Set(edgeIds);
  return editTrackGraph(doc, trackId, (graph) => (graph.edges.some((e) => ids.has(e.id)) ? { ...graph, edges: graph.edges.filter((e) => !ids.has(e.id)) } : null));
}

/** Adds an Action node (paper §5.1.3) to the track's graph, unconnected. */
export function addActionNode(doc: SceneDoc, trackId: string, action: ActionType, position: Position): { doc: SceneDoc; nodeId: string | null } {
  let nodeId: string | null = null;
  const next = editTrackGraph(doc, trackId, (graph) => {
    if (graph.nodes.length >= 64) return null;
    nodeId = freshNodeId(graph, action);
    return { ...graph, nodes: [...graph.nodes, { id: nodeId, kind: 'action', position: { ...position }, action }] };
  });
  return { doc: next, nodeId: next === doc ? null : nodeId };
}

/** Removes nodes and their edges; the Effect node stays (it ties the graph to its tracks). */
export function removeNodes(doc: SceneDoc, trackId: string, nodeIds: readonly string[]): SceneDoc {
  return editTrackGraph(doc, trackId, (graph) => {
    const ids = new Set(graph.nodes.filter((n) => nodeIds.includes(n.id) && n.kind !== 'effect').map((n) => n.id));
    if (ids.size === 0) return null;
    return { ...graph, nodes: graph.nodes.filter((n) => !ids.has(n.id)), edges: graph.edges.filter((e) => !ids.has(e.source) && !ids.has(e.target)) };
  });
}

/** paper §5.1.2: the Effect node's Stylization Type; Custom (§5.3) runs the curve as drawn. */
export function setEffectType(doc: SceneDoc, trackId: string, stylization: Stylization): SceneDoc {
  return editTrackGraph(doc, trackId, (graph) => {
    const effect = effectNodeOf(graph);
    return effect && effect.stylization !== stylization ? updateNode(graph, effect.id, (node) => ({ ...node, stylization }) as GraphNode) : null;
  });
}

export function setAnimationCurve(doc: SceneDoc, trackId: string, nodeId: string, curve: readonly CurvePoint[]): SceneDoc {
  return editTrackGraph(doc, trackId, (graph) => updateNode(graph, nodeId, (node) => (node.kind === 'animation' ? { ...node, curve: curve.map((p) => ({ ...p })) } : null)));
}

export function renameGraph(doc: SceneDoc, trackId: string, name: string): SceneDoc {
  const trimmed = name.trim().slice(0, 120);
  return editTrackGraph(doc, trackId, (graph) => (trimmed && trimmed !== graph.name ? { ...graph, name: trimmed } : null));
}

/** paper Figure 8f: the track runs another track's graph (editing it then changes both). */
export function assignGraph(doc: SceneDoc, trackId: string, graphId: string): SceneDoc {
  const track = doc.tracks.find((t) => t.id === trackId);
  if (!track || track.graphId === graphId || !doc.graphs.some((g) => g.id === graphId)) return doc;
  return followGraph(doc, { ...doc, tracks: doc.tracks.map((t) => (t === track ? { ...t, graphId } : t)) }, graphId);
}

/** "Make unique": the track gets its own copy of a graph it shares with other tracks. */
export function makeGraphUnique(doc: SceneDoc, trackId: string): SceneDoc {
  const track = doc.tracks.find((t) => t.id === trackId);
  const graph = track && doc.graphs.find((g) => g.id === track.graphId);
  if (!track || !graph || graphUsers(doc, graph.id).length < 2) return doc;
  const id = freshId(doc, `${track.id}-graph`);
  const nodeId = (old: string) => `${id}-${graph.nodes.findIndex((n) => n.id === old) + 1}`;
  const copy: NodeGraph = {
    id,
    name: `${graph.name} copy`.slice(0, 120),
    nodes: graph.nodes.map((n) => ({ ...n, id: nodeId(n.id), position: { ...n.position } }) as GraphNode),
    edges: graph.edges.map((e, i) => ({ ...e, id: `${id}-e${i + 1}`, source: nodeId(e.source), target: nodeId(e.target) })),
  };
  return { ...doc, graphs: [...doc.graphs, copy], tracks: doc.tracks.map((t) => (t === track ? { ...t, graphId: id } : t)) };
}
