// Switching the Action node of a track's cluster (paper §5.2 anticipation, Figure 8d: Bend,
// Scale or Rotate). The clips keep their timing; their parameters become the new Action's,
// keeping any value that still fits and taking the defaults for the rest.
import type { ZodMiniType } from 'zod/mini';
import { effectNodeOf, inputNode, presetGraph, trackCluster } from '../engine/cluster';
import { DEFAULT_CURVE } from '../engine/curve';
import { clipParamsSchema, defaultClipParams, effectModule, type ActionType } from '../engine/registry';
import type { ClipParams, NodeGraph, SceneDoc, Stylization, Track } from '../engine/schema';
import { freshId } from './edits';

/** Whether `graph` is the preset's own cluster but for its Action: three nodes, the default curve, the track's Effect. */
function isPresetGraph(graph: NodeGraph, track: Track): boolean {
  const animation = graph.nodes.find((n) => n.kind === 'animation');
  const effect = graph.nodes.find((n) => n.kind === 'effect');
  return (
    graph.nodes.length === 3 &&
    effect?.kind === 'effect' && effect.stylization === track.stylization &&
    animation?.kind === 'animation' && JSON.stringify(animation.curve) === JSON.stringify(DEFAULT_CURVE)
  );
}

/** A clip's parameters for a cluster of `stylization` running `action`: what still fits is kept, the rest are defaults. */
export function paramsFor(stylization: Stylization, action: ActionType, old: ClipParams): ClipParams {
  const schema = clipParamsSchema(stylization, action);
  const kept = Object.fromEntries(Object.entries(old).filter(([key, value]) => (schema.shape as Record<string, ZodMiniType | undefined>)[key]?.safeParse(value).success));
  const result = schema.safeParse({ ...defaultClipParams(stylization, action), ...kept });
  return result.success ? (result.data as ClipParams) : defaultClipParams(stylization, action);
}

export function setTrackAction(doc: SceneDoc, trackId: string, action: ActionType): SceneDoc {
  const index = doc.tracks.findIndex((t) => t.id === trackId);
  const track = doc.tracks[index];
  if (!track || trackCluster(doc, track).action === action) return doc;
  const graph = track.graphId === null ? undefined : doc.graphs.find((g) => g.id === track.graphId);
  const sharedWith = doc.tracks.filter((t) => t !== track && t.graphId !== null && t.graphId === track.graphId);
  let graphs = doc.graphs;
  let graphId: string | null;
  if (action === effectModule(track.stylization).action && (!graph || isPresetGraph(graph, track))) {
    // Back to the preset's own cluster: the graph goes unless another track runs it.
    graphId = null;
    if (graph && sharedWith.length === 0) graphs = graphs.filter((g) => g !== graph);
  } else if (graph && sharedWith.length === 0) {
    graphId = graph.id;
    // The Action node feeding the Effect changes; spare Action nodes of the graph stay as they are.
    const effect = effectNodeOf(graph);
    const running = effect && inputNode(graph, effect.id, 'action');
    if (running?.kind !== 'action') return doc;
    graphs = graphs.map((g) => (g !== graph ? g : { ...g, nodes: g.nodes.map((n) => (n === running ? { ...n, action } : n)) }));
  } else {
    // A graph of its own (a shared graph is copied, so the other tracks keep theirs).
    const base = graph ?? presetGraph(track.stylization, 'unused');
    const id = freshId(doc, `${track.id}-graph`);
    const copy: NodeGraph = presetGraph(track.stylization, id, graph?.name ?? `${effectModule(track.stylization).label} (${action})`);
    const animation = base.nodes.find((n) => n.kind === 'animation');
    copy.nodes = copy.nodes.map((n) => (n.kind === 'action' ? { ...n, action } : n.kind === 'animation' && animation?.kind === 'animation' ? { ...n, curve: animation.curve.map((p) => ({ ...p })) } : n));
    graphs = [...graphs, copy];
    graphId = id;
  }
  const tracks = [...doc.tracks];
  tracks[index] = { ...track, graphId, clips: track.clips.map((clip) => ({ ...clip, params: paramsFor(track.stylization, action, clip.params) })) };
  return { ...doc, graphs, tracks };
}
