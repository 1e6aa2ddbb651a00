// What the node graph panel shows for a target (paper §4.1 "Node graph", Figure 1d): one cluster
// per track, each in a band of its own, top to bottom in track order, with the nodes where the
// document says (graph-local positions; a preset track shows its factory cluster as its first
// edit will make it). Pure: the document and the selection in, React Flow nodes and edges out, as
// plain data the panel compares by substance. An Animation node's curve is not in it: the node
// reads that itself (animationCurve), so a curve drag changes the one node, not the panel's view.
import type { Edge, Node } from '@xyflow/react';
import { effectNodeOf, inputNode, resolveTrackCluster, runningCluster, type Resolution } from '../../engine/cluster';
import { easedCurvePoints } from '../../engine/curve';
import { clipCurve } from '../../engine/evaluate';
import { actionModule, effectModule, needsMotionPath, usesNodeCurve, type ActionType, type Stylization } from '../../engine/registry';
import type { Clip, CurvePoint, NodeGraph, SceneDoc, Track } from '../../engine/schema';
import type { Target } from '../../store/edits';
import { trackGraph } from '../../store/graph-edits';

/** Node sizes the layout leaves room for (CSS sets the same widths). */
export const NODE_WIDTH = { animation: 210, action: 170, effect: 170 } as const;
const NODE_HEIGHT = 170;
const BAND_GAP = 70;
const HEADER_HEIGHT = 44;

export interface ClusterInfo {
  trackId: string;
  /** Whether its cluster is complete (its clips run). */
  ok: boolean;
  /** Flow y of the band's top (its heading), and of where its nodes start: their positions are graph-local below `bandTop`. */
  top: number;
  bandTop: number;
  highlighted: boolean;
}

type NodeBase = {
  trackId: string;
  nodeId: string;
  highlighted: boolean;
};

type AnimationOwn = {
  /** Whether the points can be edited here (a preset that builds its own curve ignores them). */
  editable: boolean;
  /** A preset's end points stay at (0, 0) and (1, 1) (its Easing sets their tangents). */
  holdEnds: boolean;
  note: string | null;
  /** Arc and staging: time comes from the motion path's Animation node (Figure 6). */
  timeInput: boolean;
};
export type AnimationData = NodeBase & AnimationOwn;

export type ActionData = NodeBase & {
  action: ActionType;
  label: string;
  /** Whether it feeds the Effect node through an edge (a spare node is drawn faded). */
  running: boolean;
};

export type EffectData = NodeBase & {
  stylization: Stylization;
  incomplete: string | null;
};

export type HeaderData = {
  trackId: string;
  highlighted: boolean;
};

export type AnimationFlowNode = Node<AnimationData, 'animation'>;
export type ActionFlowNode = Node<ActionData, 'action'>;
export type EffectFlowNode = Node<EffectData, 'effect'>;
export type HeaderFlowNode = Node<HeaderData, 'cluster'>;
export type FlowNode = AnimationFlowNode | ActionFlowNode | EffectFlowNode | HeaderFlowNode;

/** React Flow ids name the track too: a graph shared by two tracks of one object shows twice. */
export const flowId = (trackId: string, id: string) => `${trackId}|${id}`;
export function parseFlowId(id: string): { trackId: string; id: string } {
  const bar = id.indexOf('|');
  return { trackId: id.slice(0, bar), id: id.slice(bar + 1) };
}

export interface GraphView {
  clusters: ClusterInfo[];
  nodes: FlowNode[];
  edges: Edge[];
}

/** The clip whose Easing the Animation node shows: the active clip when it is on this track, else the track's first. */
function shownClip(track: Track, activeClipId: string | null): Clip | undefined {
  return track.clips.find((c) => c.id === activeClipId) ?? track.clips[0];
}

// The eased curve a preset's Animation node draws, kept per points and Easing object: an edit
// elsewhere leaves both as they were, so the node's data stays the same and it does not re-render.
const easedCache = new WeakMap<readonly CurvePoint[], WeakMap<Clip['easing'], readonly CurvePoint[]>>();
function easedOnce(points: readonly CurvePoint[], easing: Clip['easing']): readonly CurvePoint[] {
  let byEasing = easedCache.get(points);
  if (!byEasing) easedCache.set(points, (byEasing = new WeakMap()));
  let eased = byEasing.get(easing);
  if (!eased) byEasing.set(easing, (eased = easedCurvePoints(points, easing)));
  return eased;
}

function animationData(track: Track, resolution: Resolution): AnimationOwn {
  const effect = effectModule(track.stylization);
  const action = resolution.ok ? resolution.cluster.action : null;
  const timeInput = action !== null && action !== 'motionPath' && needsMotionPath(track.stylization, action);
  if (effect.custom) return { editable: true, holdEnds: false, note: null, timeInput };
  if (usesNodeCurve(track.stylization)) return { editable: true, holdEnds: true, note: 'Ends held at (0, 0) and (1, 1); Easing sets their tangents.', timeInput };
  return { editable: false, holdEnds: true, note: `${effect.label} builds this curve from its clips. Set the Effect to Custom to draw your own.`, timeInput };
}

export interface AnimationCurve {
  /** The node's own points (what an edit changes). */
  points: readonly CurvePoint[];
  /** What the node draws: for a preset, the points with the ends eased by the clip's Easing (or the preset's own curve). */
  shown: readonly CurvePoint[];
}

/** The curve an Animation node of a track's cluster edits and draws, or null when there is no such node. */
export function animationCurve(doc: SceneDoc, trackId: string, nodeId: string, activeClipId: string | null): AnimationCurve | null {
  const track = doc.tracks.find((t) => t.id === trackId);
  const node = track && trackGraph(doc, track).nodes.find((n) => n.id === nodeId);
  if (!track || node?.kind !== 'animation') return null;
  const points = node.curve;
  const effect = effectModule(track.stylization);
  const clip = shownClip(track, activeClipId);
  if (effect.custom || !clip) return { points, shown: points };
  if (usesNodeCurve(track.stylization)) return { points, shown: easedOnce(points, clip.easing) };
  return { points, shown: runningCluster(doc, track) ? clipCurve(doc, track, clip) : points };
}

export function graphView(doc: SceneDoc, target: Target | null, selectedClipIds: readonly string[], selectedTrackId: string | null): GraphView {
  if (!target) return { clusters: [], nodes: [], edges: [] };
  const tracks = doc.tracks.filter((t) => t.target.kind === target.kind && t.target.id === target.id);
  const selected = new Set(selectedClipIds);
  const clusters: ClusterInfo[] = [];
  const clusterGraphs: { track: Track; graph: NodeGraph; resolution: Resolution }[] = [];
  const nodes: FlowNode[] = [];
  const edges: Edge[] = [];
  let top = 0;
  for (const track of tracks) {
    const graph = trackGraph(doc, track);
    const own = track.graphId === graph.id;
    const resolution = resolveTrackCluster(doc, own ? track : { ...track, graphId: null });
    const highlighted = selectedTrackId === track.id || track.clips.some((c) => selected.has(c.id));
    const bandTop = top + HEADER_HEIGHT;
    clusters.push({ trackId: track.id, ok: resolution.ok, top, bandTop, highlighted });
    clusterGraphs.push({ track, graph, resolution });
    nodes.push({ id: flowId(track.id, '#header'), type: 'cluster', position: { x: 0, y: top }, data: { trackId: track.id, highlighted }, zIndex: 10, draggable: false, selectable: false, deletable: false, connectable: false });
    const effectNode = effectNodeOf(graph);
    const runningActionId = resolution.ok && effectNode ? inputNode(graph, effectNode.id, 'action')?.id : undefined;
    let bottom = 0;
    for (const node of graph.nodes) {
      const base: NodeBase = { trackId: track.id, nodeId: node.id, highlighted };
      const position = { x: node.position.x, y: bandTop + node.position.y };
      bottom = Math.max(bottom, node.position.y);
      const id = flowId(track.id, node.id);
      if (node.kind === 'animation') {
        nodes.push({ id, type: 'animation', position, data: { ...base, ...animationData(track, resolution) }, deletable: true, dragHandle: '.node-title' });
      } else if (node.kind === 'action') {
        nodes.push({ id, type: 'action', position, data: { ...base, action: node.action, label: actionModule(node.action).label, running: runningActionId === node.id }, deletable: true });
      } else {
        nodes.push({ id, type: 'effect', position, data: { ...base, stylization: node.stylization, incomplete: resolution.ok ? null : resolution.problem }, deletable: false });
      }
    }
    for (const edge of graph.edges) {
      edges.push({ id: flowId(track.id, edge.id), source: flowId(track.id, edge.source), target: flowId(track.id, edge.target), sourceHandle: edge.sourceHandle, targetHandle: edge.targetHandle, className: highlighted ? 'highlighted' : undefined });
    }
    top = bandTop + bottom + NODE_HEIGHT + BAND_GAP;
  }
  // paper Figure 6: arc and staging take their time from the motion path's Animation node.
  for (const cluster of clusterGraphs) {
    const animation = nodes.find((n): n is AnimationFlowNode => n.type === 'animation' && n.data.trackId === cluster.track.id && n.data.timeInput);
    if (!animation) continue;
    const source = clusterGraphs.find((c) => c.resolution.ok && c.resolution.cluster.action === 'motionPath' && !c.track.muted);
    const sourceNode = source && source.graph.nodes.find((n) => n.kind === 'animation' && source.graph.edges.some((e) => e.source === n.id));
    if (!source || !sourceNode) continue;
    edges.push({
      id: `time|${cluster.track.id}`,
      source: flowId(source.track.id, sourceNode.id),
      sourceHandle: 'progress',
      target: animation.id,
      targetHandle: 'time',
      className: 'time-input',
      label: 'time from Motion Path',
      selectable: false,
      deletable: false,
      focusable: false,
    });
  }
  return { clusters, nodes, edges };
}
