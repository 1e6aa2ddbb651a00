// What the graph panel shows (ui/graph/graph-view.ts), computed in Node from the same document
// the timeline reads: one cluster per track in bands that do not overlap, the selected clip's
// cluster highlighted, arc's time input from the motion path (Figure 6), incomplete clusters named.
import { describe, expect, it } from 'vitest';
import demoScene from '../../src/io/demo-scene.json';
import { clipCurve } from '../../src/engine/evaluate';
import { moveGraphNode, removeEdges, setAnimationCurve, trackGraph } from '../../src/store/graph-edits';
import { patchClipsEasing } from '../../src/store/multi-clip-edits';
import { animationCurve, graphView, NODE_WIDTH, parseFlowId, type AnimationFlowNode } from '../../src/ui/graph/graph-view';
import { restore } from './helpers/scene';

const doc = restore(demoScene);
const fish = { kind: 'object' as const, id: 'fish' };

describe('the graph panel’s view of an object', () => {
  it('lays out one cluster per track, Animation → Action → Effect left to right, in bands that do not overlap', () => {
    const view = graphView(doc, fish, [], null);
    const tracks = doc.tracks.filter((t) => t.target.id === 'fish');
    expect(view.clusters.map((c) => c.trackId)).toEqual(tracks.map((t) => t.id));
    const bands = view.clusters.map((cluster) => {
      const nodes = view.nodes.filter((n) => n.type !== 'cluster' && parseFlowId(n.id).trackId === cluster.trackId);
      expect(nodes.map((n) => n.type)).toEqual(['animation', 'action', 'effect']);
      const xs = nodes.map((n) => n.position.x);
      expect(xs[0]! + NODE_WIDTH.animation).toBeLessThan(xs[1]!);
      expect(xs[1]! + NODE_WIDTH.action).toBeLessThan(xs[2]!);
      return { top: cluster.top, bottom: Math.max(...nodes.map((n) => n.position.y)) };
    });
    for (let i = 1; i < bands.length; i++) expect(bands[i]!.top).toBeGreaterThan(bands[i - 1]!.bottom + 150);
  });

  it('places a node where the document says, and highlights the selected clip’s cluster only', () => {
    const arc = doc.tracks.find((t) => t.target.id === 'fish' && t.stylization === 'arc')!;
    const action = trackGraph(doc, arc).nodes.find((n) => n.kind === 'action')!;
    const moved = moveGraphNode(doc, arc.id, action.id, { x: 260, y: 30 });
    const view = graphView(moved, fish, [arc.clips[0]!.id], null);
    expect(view.clusters.filter((c) => c.highlighted).map((c) => c.trackId)).toEqual([arc.id]);
    const cluster = view.clusters.find((c) => c.trackId === arc.id)!;
    const node = view.nodes.find((n) => n.id === `${arc.id}|${action.id}`)!;
    expect(node.position.x).toBe(260);
    expect(node.position.y - cluster.top).toBeGreaterThan(30); // below the cluster's heading
  });

  it('draws arc’s time input from the motion path cluster’s Animation node (Figure 6), and only for arc', () => {
    const view = graphView(doc, fish, [], null);
    const timeEdges = view.edges.filter((e) => e.targetHandle === 'time');
    const motionPath = doc.tracks.find((t) => t.target.id === 'fish' && t.stylization === 'motionPath')!;
    const arc = doc.tracks.find((t) => t.target.id === 'fish' && t.stylization === 'arc')!;
    expect(timeEdges.map((e) => [parseFlowId(e.source).trackId, parseFlowId(e.target).trackId])).toEqual([[motionPath.id, arc.id]]);
    expect(timeEdges[0]!.deletable).toBe(false);
  });

  it('names what an incomplete cluster is missing on its Effect node', () => {
    const bend = doc.tracks.find((t) => t.target.id === 'fish' && t.stylization === 'bend')!;
    const graph = trackGraph(doc, bend);
    const cut = removeEdges(doc, bend.id, [graph.edges.find((e) => e.targetHandle === 'action')!.id]);
    const effect = graphView(cut, fish, [], null).nodes.find((n) => n.type === 'effect' && parseFlowId(n.id).trackId === bend.id)!;
    expect(effect.data).toMatchObject({ incomplete: 'no Action node is connected to the Effect node' });
    expect(cut.tracks.find((t) => t.id === bend.id)!.clips).toEqual(bend.clips); // the clips stay, with their parameters
  });
});

describe('the inspector and the graph read one document', () => {
  it('an Easing edit in the inspector shows on the Animation node; a curve edit in the graph shows in the inspector’s plot', async () => {
    const bend = doc.tracks.find((t) => t.target.id === 'fish' && t.stylization === 'bend')!;
    const clip = bend.clips[0]!;
    const eased = patchClipsEasing(doc, [clip.id], { mode: 'slowOut', startSpeed: 3 });
    const animation = (d: typeof doc) => graphView(d, fish, [clip.id], null).nodes.find((n): n is AnimationFlowNode => n.type === 'animation' && parseFlowId(n.id).trackId === bend.id)!;
    const nodeId = animation(eased).data.nodeId;
    const shown = (d: typeof doc) => animationCurve(d, bend.id, nodeId, clip.id)!.shown;
    expect(shown(eased)[0]!.outTangent).toBe(3);
    const points = [
      { time: 0, value: 0, inTangent: 0, outTangent: 0 },
      { time: 0.5, value: 0.9, inTangent: 0, outTangent: 0 },
      { time: 1, value: 1, inTangent: 0, outTangent: 0 },
    ];
    const drawn = setAnimationCurve(eased, bend.id, nodeId, points);
    const track = drawn.tracks.find((t) => t.id === bend.id)!;
    const plot = clipCurve(drawn, track, track.clips[0]!);
    expect(plot.map((p) => [p.time, p.value])).toEqual([[0, 0], [0.5, 0.9], [1, 1]]);
    expect(plot[0]!.outTangent).toBe(3); // the clip's Easing still sets the end tangent of a preset
    expect(shown(drawn)).toEqual(plot);
  });
});
