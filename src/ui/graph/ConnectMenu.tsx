// Connecting two nodes without dragging (issue 24): a node's output has a "Connect…" button;
// Enter (or a click) lists the inputs it may feed in its graph (connectionProblem's rules, as a
// drag), and choosing one connects them as one undo step.
import { memo, useRef, useState } from 'react';
import { NODE_HANDLES, type HandleType } from '../../engine/graph-handles';
import { actionModule, effectModule } from '../../engine/registry';
import type { GraphNode } from '../../engine/schema';
import { connectNodes, trackConnectionProblem, trackGraph } from '../../store/graph-edits';
import { useScene } from '../../store/scene-store';
import { useDismiss } from '../useDismiss';
import { parseFlowId } from './graph-view';

function nodeName(node: GraphNode): string {
  if (node.kind === 'animation') return 'Animation';
  if (node.kind === 'action') return `${actionModule(node.action).label} Action`;
  return `${effectModule(node.stylization).label} Effect`;
}

interface Target {
  nodeId: string;
  handle: HandleType;
  name: string;
}

/** The inputs a node's output may connect to in its track's graph. */
function targetsOf(flowNodeId: string, output: HandleType): Target[] {
  const { trackId, id } = parseFlowId(flowNodeId);
  const doc = useScene.getState().doc;
  const track = doc.tracks.find((t) => t.id === trackId);
  if (!track) return [];
  return trackGraph(doc, track).nodes.flatMap((node) =>
    NODE_HANDLES[node.kind].inputs
      .filter((input) => trackConnectionProblem(doc, trackId, { source: id, target: node.id, sourceHandle: output, targetHandle: input }) === null)
      .map((input) => ({ nodeId: node.id, handle: input, name: `${nodeName(node)} · ${input}` })),
  );
}

// Memoised: its props are two strings, so a curve drag that re-renders its node leaves it alone.
export const ConnectMenu = memo(function ConnectMenu({ flowNodeId, output }: { flowNodeId: string; output: HandleType }) {
  const [targets, setTargets] = useState<Target[] | null>(null);
  const root = useRef<HTMLDivElement>(null);
  useDismiss(targets !== null, root, () => setTargets(null));
  const connect = (target: Target) => {
    const { trackId, id } = parseFlowId(flowNodeId);
    setTargets(null);
    useScene.getState().apply((doc) => connectNodes(doc, trackId, { source: id, target: target.nodeId, sourceHandle: output, targetHandle: target.handle }), 'connect nodes');
  };
  return (
    <div className="connect-menu nodrag nopan" ref={root}>
      <button type="button" className="small" aria-haspopup="menu" aria-expanded={targets !== null} onClick={() => setTargets(targets ? null : targetsOf(flowNodeId, output))}>
        Connect {output}…
      </button>
      {targets && (
        <ul role="menu" className="menu" aria-label={`Connect ${output} to`}>
          {targets.length === 0 && <li className="menu-empty">Nothing here takes its {output}.</li>}
          {targets.map((target) => (
            <li key={`${target.nodeId}-${target.handle}`} role="none">
              <button type="button" role="menuitem" onClick={() => connect(target)}>
                {target.name}
              </button>
            </li>
          ))}
        </ul>
      )}
    </div>
  );
});
