// The node graph panel (paper §4.1 "Node graph", Figure 1d), beside the timeline: the clusters of
// the selected object's (or the active clip's group's) tracks. It and the timeline meet only in
// the store: every edit here is a graph edit (store/graph-edits.ts) applied as one undo step, a
// node drag included; selecting a cluster selects its track, and a selected clip lights up its
// cluster. React Flow keeps the nodes while they are dragged; the document gets them on drop.
import {
  applyNodeChanges,
  Background,
  Controls,
  ReactFlow,
  type Connection,
  type Edge,
  type IsValidConnection,
  type NodeChange,
  type NodeMouseHandler,
  type OnNodeDrag,
} from '@xyflow/react';
import '@xyflow/react/dist/style.css';
import { useCallback, useEffect, useMemo, useRef, useState, type KeyboardEvent } from 'react';
import type { SceneDoc } from '../../engine/schema';
import { findClip, type Target } from '../../store/edits';
import { connectNodes, moveGraphNode, removeEdges, removeNodes, trackConnectionProblem } from '../../store/graph-edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { useSceneValue } from '../hooks/useSceneValue';
import { targetName } from '../timeline/rows';
import { ActionNode } from './ActionNode';
import { AnimationNode } from './AnimationNode';
import { ClusterHeader } from './ClusterHeader';
import { EffectNode } from './EffectNode';
import { FitToCluster } from './FitToCluster';
import { graphView, parseFlowId, type ClusterInfo, type FlowNode } from './graph-view';

const nodeTypes = { animation: AnimationNode, action: ActionNode, effect: EffectNode, cluster: ClusterHeader };

/** Whose clusters the panel shows: the active clip's track's target, else the selected group's row, else the selected object. */
function panelTarget(doc: SceneDoc, selectedClipIds: readonly string[], groupId: string | null, objectId: string | null): Target | null {
  const active = selectedClipIds[0] && findClip(doc, selectedClipIds[0]);
  if (active) return active.track.target;
  if (groupId && doc.groups.some((g) => g.id === groupId)) return { kind: 'group', id: groupId };
  return objectId && doc.objects.some((o) => o.id === objectId) ? { kind: 'object', id: objectId } : null;
}

export function GraphPanel() {
  const selectedClipIds = useUi((state) => state.selectedClipIds);
  const selectedTrackId = useUi((state) => state.selectedTrackId);
  const groupId = useUi((state) => state.selectedGroupId);
  const objectId = useUi((state) => state.selectedObjectIds[0] ?? null);
  // Compared by substance: a curve drag changes no node's data here (the Animation node reads its
  // curve itself), so the panel and React Flow do not re-render while it runs.
  const { target, title, view } = useSceneValue((doc) => {
    const target = panelTarget(doc, selectedClipIds, groupId, objectId);
    return { target, title: target ? targetName(doc, target) : '', view: graphView(doc, target, selectedClipIds, selectedTrackId) };
  });
  const [nodes, setNodes] = useState<FlowNode[]>(view.nodes);
  // The document is the truth: a new view replaces the nodes, keeping which of them are selected,
  // and keeping the very node object where nothing it shows changed, so React Flow re-renders only
  // the nodes an edit touched (a curve drag re-renders its Animation node alone).
  useEffect(() => {
    setNodes((previous) => {
      const before = new Map(previous.map((n) => [n.id, n]));
      return view.nodes.map((n) => {
        const old = before.get(n.id);
        if (!old) return n;
        if (old.type === n.type && sameData(old.data, n.data) && old.position.x === n.position.x && old.position.y === n.position.y) return old;
        return old.selected ? ({ ...n, selected: true } as FlowNode) : n;
      });
    });
  }, [view.nodes]);
  const [selectedEdges, setSelectedEdges] = useState<ReadonlySet<string>>(new Set());
  // Edges too keep their objects while unchanged, and the list its identity when no edge changed.
  const previousEdges = useRef<Edge[]>([]);
  const edges = useMemo(() => {
    const before = new Map(previousEdges.current.map((e) => [e.id, e]));
    let changed = view.edges.length !== previousEdges.current.length;
    const next = view.edges.map((e, i) => {
      const wanted = selectedEdges.has(e.id) ? { ...e, selected: true } : e;
      const old = before.get(e.id);
      const same = old && old.source === wanted.source && old.target === wanted.target && old.className === wanted.className && Boolean(old.selected) === Boolean(wanted.selected);
      if (!same || previousEdges.current[i] !== old) changed = true;
      return same ? old : wanted;
    });
    if (changed) previousEdges.current = next;
    return previousEdges.current;
  }, [view.edges, selectedEdges]);

  const clusterTop = useCallback((trackId: string) => view.clusters.find((c) => c.trackId === trackId)?.bandTop ?? 0, [view.clusters]);
  // A node moved by React Flow's arrow keys (a focused, selected node) is stored as a drag is, one
  // undo step a key; a mouse drag's moves are stored once, when it stops.
  const dragging = useRef(false);
  const onNodesChange = useCallback(
    (changes: NodeChange<FlowNode>[]) => {
      setNodes((current) => applyNodeChanges(changes, current));
      if (dragging.current) return;
      const moves = changes.flatMap((change) =>
        change.type === 'position' && change.position && !change.dragging && !parseFlowId(change.id).id.startsWith('#')
          ? [{ ...parseFlowId(change.id), position: { x: Math.round(change.position.x), y: Math.round(change.position.y - clusterTop(parseFlowId(change.id).trackId)) } }]
          : [],
      );
      if (moves.length) useScene.getState().apply((d) => moves.reduce((next, m) => moveGraphNode(next, m.trackId, m.id, m.position), d), moves.length > 1 ? 'move nodes' : 'move node');
    },
    [clusterTop],
  );

  const onNodeDragStart = useCallback(() => {
    dragging.current = true;
  }, []);
  const onNodeDragStop: OnNodeDrag<FlowNode> = useCallback(
    (_event, _node, dragged) => {
      dragging.current = false;
      const moves = dragged.filter((n) => n.type !== 'cluster').map((n) => ({ ...parseFlowId(n.id), position: { x: Math.round(n.position.x), y: Math.round(n.position.y - clusterTop(parseFlowId(n.id).trackId)) } }));
      useScene.getState().apply((d) => moves.reduce((next, m) => moveGraphNode(next, m.trackId, m.id, m.position), d), moves.length > 1 ? 'move nodes' : 'move node');
    },
    [clusterTop],
  );

  const isValidConnection: IsValidConnection = useCallback((connection) => {
    const source = parseFlowId(connection.source);
    const target = parseFlowId(connection.target);
    if (source.trackId !== target.trackId) return false;
    return trackConnectionProblem(useScene.getState().doc, source.trackId, { source: source.id, target: target.id, sourceHandle: connection.sourceHandle, targetHandle: connection.targetHandle }) === null;
  }, []);
  const onConnect = useCallback((connection: Connection) => {
    const source = parseFlowId(connection.source);
    const target = parseFlowId(connection.target);
    useScene.getState().apply((d) => connectNodes(d, source.trackId, { ...connection, source: source.id, target: target.id }), 'connect nodes');
  }, []);

  const onNodeClick: NodeMouseHandler<FlowNode> = useCallback((_event, node) => {
    const { trackId } = parseFlowId(node.id);
    const track = useScene.getState().doc.tracks.find((t) => t.id === trackId);
    if (track) useUi.getState().selectTrack(trackId, track.clips.map((c) => c.id));
  }, []);
  const onEdgeClick = useCallback((event: React.MouseEvent, edge: Edge) => {
    if (edge.deletable === false) return;
    setSelectedEdges((current) => (event.shiftKey ? new Set([...current, edge.id]) : new Set([edge.id])));
  }, []);

  // Delete removes the selected edges and nodes here (never the Effect node), not the timeline's clips.
  const onKeyDown = (event: KeyboardEvent<HTMLDivElement>) => {
    if ((event.key !== 'Delete' && event.key !== 'Backspace') || (event.target as HTMLElement).closest('input, select, textarea')) return;
    const nodeIds = nodes.filter((n) => n.selected && n.deletable !== false && n.type !== 'cluster').map((n) => parseFlowId(n.id));
    const edgeIds = [...selectedEdges].map(parseFlowId);
    if (nodeIds.length === 0 && edgeIds.length === 0) return;
    event.stopPropagation();
    event.preventDefault();
    setSelectedEdges(new Set());
    useScene.getState().apply((d) => {
      let next = edgeIds.reduce((acc, e) => removeEdges(acc, e.trackId, [e.id]), d);
      next = nodeIds.reduce((acc, n) => removeNodes(acc, n.trackId, [n.id]), next);
      return next;
    }, 'delete from graph');
  };

  return (
    <section className="graph-panel" aria-label="Node graph" onKeyDown={onKeyDown}>
      <header className="graph-panel-head">
        <h2>Node graph{target ? ` — ${title}` : ''}</h2>
        <GraphSummary clusters={view.clusters} />
      </header>
      {!target ? (
        <p className="hint graph-empty">Select an object, a group or a clip to see its node clusters.</p>
      ) : view.clusters.length === 0 ? (
        <p className="hint graph-empty">{title} has no tracks yet: drop a preset onto its row of the timeline.</p>
      ) : (
        <ReactFlow<FlowNode, Edge>
          key={`${target.kind}:${target.id}`}
          nodes={nodes}
          edges={edges}
          nodeTypes={nodeTypes}
          onNodesChange={onNodesChange}
          onNodeDragStart={onNodeDragStart}
          onNodeDragStop={onNodeDragStop}
          onNodeClick={onNodeClick}
          onEdgeClick={onEdgeClick}
          onPaneClick={() => setSelectedEdges(new Set())}
          isValidConnection={isValidConnection}
          onConnect={onConnect}
          deleteKeyCode={null}
          minZoom={0.25}
          maxZoom={2}
          proOptions={{ hideAttribution: true }}
        >
          <Background gap={20} />
          <FitToCluster trackId={view.clusters.find((c) => c.highlighted)?.trackId ?? null} nodeIds={view.nodes.map((n) => n.id)} />
          <Controls showInteractive={false} position="bottom-right" />
        </ReactFlow>
      )}
    </section>
  );
}

function sameData(a: Record<string, unknown>, b: Record<string, unknown>): boolean {
  const keys = Object.keys(a);
  return keys.length === Object.keys(b).length && keys.every((key) => a[key] === b[key]);
}

function GraphSummary({ clusters }: { clusters: readonly ClusterInfo[] }) {
  const incomplete = clusters.filter((c) => !c.ok).length;
  return (
    <span className="graph-summary">
      {clusters.length} cluster{clusters.length === 1 ? '' : 's'}
      {incomplete > 0 && <span className="graph-incomplete"> · {incomplete} incomplete</span>}
    </span>
  );
}
