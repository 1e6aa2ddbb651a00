// Node graph edits (store/graph-edits.ts): pure functions over the document, the same document the
// timeline and the inspector read. paper §5.1–5.3, Figures 6 and 8.
import { describe, expect, it } from 'vitest';
import { presetGraph, runningCluster } from '../../src/engine/cluster';
import { clipCurve, evaluate } from '../../src/engine/evaluate';
import { defaultClipParams } from '../../src/engine/registry';
import { clipInactiveReason } from '../../src/engine/requirements';
import type { SceneDoc } from '../../src/engine/schema';
import { setTrackAction } from '../../src/store/action-edits';
import { addClip } from '../../src/store/edits';
import {
  addActionNode,
  assignGraph,
  connectNodes,
  graphUsers,
  makeGraphUnique,
  moveGraphNode,
  removeNodes,
  setAnimationCurve,
  setEffectType,
  trackConnectionProblem,
  trackGraph,
} from '../../src/store/graph-edits';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

const anticipation = () =>
  restore(rawScene({ objects: [object('duck')], tracks: [track('a', 'anticipation', 'duck', [linearClip('a1', 1, 1, defaultClipParams('anticipation'))])] }));

const yawDegrees = (doc: SceneDoc, t: number, o = 0) => {
  const q = evaluate(doc, t)[o]!.quaternion;
  return (2 * Math.atan2(q.y, q.w) * 180) / Math.PI;
};
const lattice = (doc: SceneDoc, t: number, o = 0) => [...evaluate(doc, t)[o]!.lattice];
const graphOf = (doc: SceneDoc, trackId: string) => trackGraph(doc, doc.tracks.find((t) => t.id === trackId)!);
const nodeOfKind = (doc: SceneDoc, trackId: string, kind: string) => graphOf(doc, trackId).nodes.find((n) => n.kind === kind)!.id;

/** Anticipation with a Rotate node connected in place of Bend, through the graph as a person would. */
function swapToRotate(doc: SceneDoc) {
  const added = addActionNode(doc, 'a', 'rotate', { x: 250, y: 160 });
  const rotate = added.nodeId!;
  const intoEffect = connectNodes(added.doc, 'a', { source: rotate, target: nodeOfKind(added.doc, 'a', 'effect'), sourceHandle: 'action', targetHandle: 'action' });
  const complete = connectNodes(intoEffect, 'a', { source: nodeOfKind(intoEffect, 'a', 'animation'), target: rotate, sourceHandle: 'progress', targetHandle: 'progress' });
  return { added: added.doc, intoEffect, complete, rotate };
}

describe('a preset track gets its own graph the first time its cluster is edited', () => {
  it('dragging a node gives the track a graph with that node where it was dropped, the ids the editor showed, and nothing else changed', () => {
    const doc = anticipation();
    const shown = graphOf(doc, 'a');
    expect(doc.graphs).toEqual([]);
    const moved = moveGraphNode(doc, 'a', shown.nodes[1]!.id, { x: 300, y: 40 });
    expect(moved.tracks[0]!.graphId).toBe(shown.id);
    expect(moved.graphs[0]!.nodes.map((n) => n.id)).toEqual(shown.nodes.map((n) => n.id));
    expect(moved.graphs[0]!.nodes[1]!.position).toEqual({ x: 300, y: 40 });
    expect(moved.tracks[0]!.clips).toEqual(doc.tracks[0]!.clips);
    for (const t of [1.2, 1.5, 1.8, 2.5]) expect(lattice(moved, t)).toEqual(lattice(doc, t));
  });

  it('a preset cluster and the same cluster rebuilt by hand evaluate identically over time', () => {
    const doc = restore(
      rawScene({
        objects: [object('duck'), object('twin')],
        tracks: [
          track('p', 'bend', 'duck', [linearClip('c1', 0.5, 2, { bendFactor: 0.8 }, { easing: { mode: 'slowIn', startSpeed: 1, endSpeed: 2 } })]),
          track('h', 'bend', 'twin', [linearClip('c2', 0.5, 2, { bendFactor: 0.8 }, { easing: { mode: 'slowIn', startSpeed: 1, endSpeed: 2 } })], { graphId: 'hand' }),
        ],
        graphs: [
          {
            id: 'hand',
            name: 'By hand',
            nodes: [
              { id: 'fx', kind: 'effect', position: { x: 0, y: 0 }, stylization: 'bend' },
              { id: 'curve', kind: 'animation', position: { x: 0, y: 0 }, curve: [{ time: 0, value: 0 }, { time: 1, value: 1 }] },
              { id: 'bender', kind: 'action', position: { x: 0, y: 0 }, action: 'bend' },
            ],
            edges: [
              { id: 'x', source: 'bender', target: 'fx', sourceHandle: 'action', targetHandle: 'action' },
              { id: 'y', source: 'curve', target: 'bender', sourceHandle: 'progress', targetHandle: 'progress' },
            ],
          },
        ],
      }),
    );
    for (let frame = 0; frame <= 90; frame += 3) expect(lattice(doc, frame / 30, 1)).toEqual(lattice(doc, frame / 30, 0));
  });
});

describe('swapping an Action by connecting another (paper Figure 8d)', () => {
  it('mid-way the cluster is incomplete: it runs nothing and its clips say why; completed, it rotates and the clips keep their timing', () => {
    const doc = anticipation();
    const { added, intoEffect, complete } = swapToRotate(doc);
    expect(runningCluster(added, added.tracks[0]!)?.action).toBe('bend'); // a spare node changes nothing
    // Rotate feeds the Effect (replacing Bend's edge: one Action per Effect) but nothing feeds Rotate yet.
    expect(graphOf(intoEffect, 'a').edges.filter((e) => e.targetHandle === 'action')).toHaveLength(1);
    expect(runningCluster(intoEffect, intoEffect.tracks[0]!)).toBeNull();
    expect(clipInactiveReason(intoEffect, intoEffect.tracks[0]!, intoEffect.tracks[0]!.clips[0]!)).toBe(
      "Its node graph's cluster is incomplete: no Animation node is connected to the Action node.",
    );
    expect(lattice(intoEffect, 1.8).every((v) => v === 0)).toBe(true);
    expect(yawDegrees(intoEffect, 1.8)).toBeCloseTo(0, 9);

    expect(runningCluster(complete, complete.tracks[0]!)?.action).toBe('rotate');
    const clip = complete.tracks[0]!.clips[0]!;
    expect([clip.id, clip.start, clip.duration]).toEqual(['a1', 1, 1]);
    expect(clip.params).toEqual({ startRotation: [0, 0, 0], endRotation: [0, -30, 0] });
    expect(yawDegrees(complete, 1.8)).toBeCloseTo(-30, 4);
    expect(lattice(complete, 1.8).every((v) => v === 0)).toBe(true);
  });

  it('gives the same running cluster, parameters and motion as switching the Action in the inspector', () => {
    const doc = anticipation();
    const { complete, rotate } = swapToRotate(doc);
    const bend = graphOf(complete, 'a').nodes.find((n) => n.kind === 'action' && n.id !== rotate)!.id;
    const viaGraph = removeNodes(complete, 'a', [bend]);
    const viaInspector = setTrackAction(doc, 'a', 'rotate');
    expect(runningCluster(viaGraph, viaGraph.tracks[0]!)).toEqual(runningCluster(viaInspector, viaInspector.tracks[0]!));
    expect(viaGraph.tracks[0]!.clips).toEqual(viaInspector.tracks[0]!.clips);
    for (const t of [0.5, 1.3, 1.8, 1.95, 3]) expect(yawDegrees(viaGraph, t)).toBeCloseTo(yawDegrees(viaInspector, t), 9);
  });
});

describe('connection rules', () => {
  const doc = anticipation();
  const ids = { animation: nodeOfKind(doc, 'a', 'animation'), action: nodeOfKind(doc, 'a', 'action'), effect: nodeOfKind(doc, 'a', 'effect') };

  it('only matching handles connect', () => {
    expect(trackConnectionProblem(doc, 'a', { source: ids.animation, target: ids.effect, sourceHandle: 'progress', targetHandle: 'action' })).toBe(
      'a progress output connects only to a progress input',
    );
    expect(trackConnectionProblem(doc, 'a', { source: ids.effect, target: ids.action, sourceHandle: 'action', targetHandle: 'progress' })).toBe(
      'the Effect node has no "action" output',
    );
    expect(trackConnectionProblem(doc, 'a', { source: ids.animation, target: ids.animation, sourceHandle: 'progress', targetHandle: 'progress' })).toBe(
      'a node cannot feed itself',
    );
    expect(trackConnectionProblem(doc, 'a', { source: ids.animation, target: ids.action, sourceHandle: 'progress', targetHandle: 'progress' })).toBe(
      'these nodes are already connected',
    );
  });

  it('a refused connection leaves the document as it was', () => {
    expect(connectNodes(doc, 'a', { source: ids.animation, target: ids.effect, sourceHandle: 'progress', targetHandle: 'action' })).toBe(doc);
  });

  it('no cycles: typed handles keep every chain Animation → Action → Effect, so nothing connects back upstream', () => {
    const { complete, rotate } = swapToRotate(doc);
    expect(trackConnectionProblem(complete, 'a', { source: ids.effect, target: rotate, sourceHandle: 'action', targetHandle: 'progress' })).toBe('the Effect node has no "action" output');
    expect(trackConnectionProblem(complete, 'a', { source: rotate, target: ids.animation, sourceHandle: 'action', targetHandle: 'action' })).toBe('an Animation node has no "action" input');
  });

  it('the Effect node cannot be removed', () => {
    expect(removeNodes(doc, 'a', [ids.effect])).toBe(doc);
  });
});

describe('the Effect node’s Stylization Type', () => {
  it('Custom runs the Animation curve as drawn, whatever the clip’s Easing; the track becomes a Custom track with the Action’s parameters', () => {
    const doc = restore(rawScene({ objects: [object('duck')], tracks: [track('b', 'bend', 'duck', [linearClip('c', 0, 1, { bendFactor: 1 })])] }));
    const custom = setEffectType(doc, 'b', 'custom');
    expect(custom.tracks[0]!.stylization).toBe('custom');
    expect(custom.tracks[0]!.clips[0]!.params).toMatchObject({ bendFactor: 1 });
    const wave = [
      { time: 0, value: 0, inTangent: 0, outTangent: 0 },
      { time: 0.25, value: 1, inTangent: 0, outTangent: 0 },
      { time: 0.5, value: 0, inTangent: 0, outTangent: 0 },
      { time: 0.75, value: 1, inTangent: 0, outTangent: 0 },
      { time: 1, value: 0, inTangent: 0, outTangent: 0 },
    ];
    const waved = setAnimationCurve(custom, 'b', nodeOfKind(custom, 'b', 'animation'), wave);
    // The inspector's Animation Curve plot reads the same curve.
    expect(clipCurve(waved, waved.tracks[0]!, waved.tracks[0]!.clips[0]!)).toEqual(wave);
    expect(lattice(waved, 0.5).every((v) => Math.abs(v) < 1e-12)).toBe(true);
    expect(Math.max(...lattice(waved, 0.25).map(Math.abs))).toBeGreaterThan(0.05);
    expect(lattice(waved, 0.75)).toEqual(lattice(waved, 0.25));
    const reopened = restore(JSON.parse(JSON.stringify(waved)));
    expect(reopened).toEqual(waved);
  });
});

describe('sharing one graph among objects (paper Figure 8f)', () => {
  function sharedShake() {
    let doc = restore(rawScene({ objects: [object('cloud1'), object('cloud2')], tracks: [track('s1', 'bend', 'cloud1', [linearClip('c1', 0, 1, { bendFactor: 1 })])] }));
    doc = setEffectType(doc, 's1', 'custom');
    const graphId = doc.tracks[0]!.graphId!;
    // The custom stylization dropped on the second cloud runs the same graph.
    doc = addClip(doc, { target: { kind: 'object', id: 'cloud2' }, stylization: 'custom', graphId, start: 0 }).doc;
    return { doc, graphId };
  }

  it('a clip of a custom stylization dropped on another object runs the same graph, and editing it moves every bound object', () => {
    const { doc, graphId } = sharedShake();
    expect(graphUsers(doc, graphId).map((t) => t.target.id)).toEqual(['cloud1', 'cloud2']);
    const flat = setAnimationCurve(doc, 's1', nodeOfKind(doc, 's1', 'animation'), [
      { time: 0, value: 0, inTangent: 0, outTangent: 0 },
      { time: 1, value: 0, inTangent: 0, outTangent: 0 },
    ]);
    expect(lattice(doc, 0.999, 0).some((v) => v !== 0)).toBe(true);
    expect(lattice(doc, 0.999, 1).some((v) => v !== 0)).toBe(true);
    expect(lattice(flat, 0.999, 0).every((v) => v === 0)).toBe(true);
    expect(lattice(flat, 0.999, 1).every((v) => v === 0)).toBe(true);
  });

  it('"Make unique" gives one track a copy: editing the copy leaves the other object as it was', () => {
    const { doc, graphId } = sharedShake();
    const second = doc.tracks[1]!.id;
    const unique = makeGraphUnique(doc, second);
    expect(unique.tracks[1]!.graphId).not.toBe(graphId);
    expect(graphUsers(unique, graphId)).toHaveLength(1);
    for (const t of [0.3, 0.7]) expect(lattice(unique, t, 1)).toEqual(lattice(doc, t, 1));
    const edited = setAnimationCurve(unique, second, nodeOfKind(unique, second, 'animation'), [
      { time: 0, value: 0, inTangent: 0, outTangent: 0 },
      { time: 1, value: 0, inTangent: 0, outTangent: 0 },
    ]);
    expect(lattice(edited, 0.999, 1).every((v) => v === 0)).toBe(true);
    expect(lattice(edited, 0.999, 0)).toEqual(lattice(doc, 0.999, 0));
    expect(makeGraphUnique(edited, second)).toBe(edited); // no longer shared
  });

  it('assigning a graph to a track of another stylization makes it that graph’s kind', () => {
    let doc = restore(rawScene({ objects: [object('duck')], tracks: [track('r', 'rotate', 'duck', [linearClip('c', 0, 1, {})])] }));
    doc = { ...doc, graphs: [presetGraph('bend', 'g')] };
    const assigned = assignGraph(doc, 'r', 'g');
    expect(assigned.tracks[0]!.stylization).toBe('bend');
    expect(Object.keys(assigned.tracks[0]!.clips[0]!.params).sort()).toEqual(Object.keys(defaultClipParams('bend')).sort());
  });
});

describe('the inspector’s Action switch on a graph with a spare Action node', () => {
  it('changes the Action node feeding the Effect and leaves the spare one as it was', () => {
    const doc = anticipation();
    const added = addActionNode(doc, 'a', 'scale', { x: 250, y: 160 });
    const switched = setTrackAction(added.doc, 'a', 'rotate');
    const actions = switched.graphs[0]!.nodes.filter((n) => n.kind === 'action').map((n) => (n.kind === 'action' ? n.action : null));
    expect(actions).toEqual(['rotate', 'scale']);
    expect(runningCluster(switched, switched.tracks[0]!)?.action).toBe('rotate');
  });
});
