// The Motion Trail Action node (paper §5.1.3) in the node graph: a staging cluster shows it, with
// its time input from the motion path's Animation node (Figure 6); connected to a Custom Effect it
// trails the object as drawn by the curve, and without a motion path clip its clips say why.
import { describe, expect, it } from 'vitest';
import { evaluate } from '../../src/engine/evaluate';
import { defaultClipParams } from '../../src/engine/registry';
import { clipInactiveReason } from '../../src/engine/requirements';
import type { SceneDoc } from '../../src/engine/schema';
import { addActionNode, connectNodes, setAnimationCurve, setEffectType, trackGraph } from '../../src/store/graph-edits';
import { graphView, parseFlowId } from '../../src/ui/graph/graph-view';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

/** A ball moving along +X over 2 s, with a bend clip over the same 2 s (and, when asked, no motion path). */
function scene({ motion = true } = {}): SceneDoc {
  return restore(rawScene({
    objects: [object('ball', 'ball')],
    paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [4, 0, 0]], smoothness: 0 }],
    tracks: [
      ...(motion ? [track('m', 'motionPath', 'ball', [linearClip('m1', 0, 2, { pathId: 'p' })])] : []),
      track('b', 'bend', 'ball', [linearClip('b1', 0, 2, defaultClipParams('bend'))]),
    ],
  }));
}
const nodeOfKind = (doc: SceneDoc, trackId: string, kind: string) => trackGraph(doc, doc.tracks.find((t) => t.id === trackId)!).nodes.find((n) => n.kind === kind)!.id;

/** The bend track made Custom with a Motion Trail node connected in place of Bend, as a person would in the graph. */
function customTrail(doc: SceneDoc): SceneDoc {
  const custom = setEffectType(doc, 'b', 'custom');
  const added = addActionNode(custom, 'b', 'trail', { x: 250, y: 200 });
  const trail = added.nodeId!;
  const intoEffect = connectNodes(added.doc, 'b', { source: trail, target: nodeOfKind(added.doc, 'b', 'effect'), sourceHandle: 'action', targetHandle: 'action' });
  return connectNodes(intoEffect, 'b', { source: nodeOfKind(intoEffect, 'b', 'animation'), target: trail, sourceHandle: 'progress', targetHandle: 'progress' });
}

describe('the Motion Trail node', () => {
  it('a staging cluster shows it, with its inputs, fed by time from the motion path’s Animation node', () => {
    const doc = restore(rawScene({
      objects: [object('ball', 'ball')],
      paths: [{ id: 'p', name: 'p', points: [[0, 0, 0], [4, 0, 0]], smoothness: 0 }],
      tracks: [track('m', 'motionPath', 'ball', [linearClip('m1', 0, 2, { pathId: 'p' })]), track('s', 'staging', 'ball', [linearClip('s1', 0, 2, {})])],
    }));
    const view = graphView(doc, { kind: 'object', id: 'ball' }, [], null);
    const action = view.nodes.find((n) => n.type === 'action' && parseFlowId(n.id).trackId === 's')!;
    expect(action.data).toMatchObject({ action: 'trail', label: 'Motion Trail', running: true });
    const time = view.edges.find((e) => e.targetHandle === 'time')!;
    expect(parseFlowId(time.source).trackId).toBe('m');
    expect(parseFlowId(time.target).trackId).toBe('s');
  });

  it('connected to a Custom Effect it runs: the clips take its parameters and the ball trails, as long as the curve draws', () => {
    const doc = customTrail(scene());
    const track = doc.tracks.find((t) => t.id === 'b')!;
    expect(track.stylization).toBe('custom');
    expect(track.clips[0]!.params).toMatchObject({ stagingFactor: 1, trailTexture: 'none' });
    expect(clipInactiveReason(doc, track, track.clips[0]!)).toBeNull();
    const trail = (d: SceneDoc, t: number) => evaluate(d, t)[0]!.trail;
    expect(trail(doc, 1).length).toBeGreaterThan(0.1);
    expect(trail(doc, 1).direction.x).toBeCloseTo(-1, 9); // behind the ball, which moves along +X
    // A flat curve at 0 draws no trail; at 1, twice the trail of a curve at 0.5.
    const flat = (value: number) => [
      { time: 0, value, inTangent: 0, outTangent: 0 },
      { time: 1, value, inTangent: 0, outTangent: 0 },
    ];
    const animation = nodeOfKind(doc, 'b', 'animation');
    expect(trail(setAnimationCurve(doc, 'b', animation, flat(0)), 1).length).toBe(0);
    expect(trail(setAnimationCurve(doc, 'b', animation, flat(1)), 1).length).toBeCloseTo(2 * trail(setAnimationCurve(doc, 'b', animation, flat(0.5)), 1).length, 9);
  });

  it('without a motion path clip under it, its clips are inactive and say why', () => {
    const doc = customTrail(scene({ motion: false }));
    const track = doc.tracks.find((t) => t.id === 'b')!;
    expect(clipInactiveReason(doc, track, track.clips[0]!)).toMatch(/motion path/i);
    expect(evaluate(doc, 1)[0]!.trail.length).toBe(0);
  });
});
