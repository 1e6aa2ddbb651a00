// paper §5.1.1: the Animation node, a time warp from the clip's local time to progress, edited
// inline. Its progress output feeds an Action node; arc and staging show a time input from the
// motion path's Animation node (Figure 6), drawn but not connectable. It reads its curve from the
// document itself, so a curve drag re-renders this node and not the panel around it.
import { Handle, Position, type NodeProps } from '@xyflow/react';
import { memo } from 'react';
import { useUi } from '../../store/ui-store';
import { useSceneValue } from '../hooks/useSceneValue';
import { CurveEditor } from './CurveEditor';
import { ConnectMenu } from './ConnectMenu';
import { animationCurve, type AnimationFlowNode } from './graph-view';

export const AnimationNode = memo(function AnimationNode({ id, data }: NodeProps<AnimationFlowNode>) {
  const { trackId, nodeId } = data;
  const activeClipId = useUi((state) => state.selectedClipIds[0] ?? null);
  const curve = useSceneValue((doc) => animationCurve(doc, trackId, nodeId, activeClipId));
  return (
    <div className={`graph-node animation-node${data.highlighted ? ' highlighted' : ''}`} data-node-kind="animation">
      {data.timeInput && <Handle type="target" position={Position.Left} id="time" isConnectable={false} className="time-handle" />}
      <div className="node-title">Animation</div>
      {curve && <CurveEditor trackId={trackId} nodeId={nodeId} points={curve.points} shown={curve.shown} editable={data.editable} rules={{ holdEnds: data.holdEnds }} />}
      {data.note && <p className="node-note">{data.note}</p>}
      <ConnectMenu flowNodeId={id} output="progress" />
      <Handle type="source" position={Position.Right} id="progress" className="handle-progress" title="progress" />
    </div>
  );
});
