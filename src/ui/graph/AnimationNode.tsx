// paper §5.1.1: the Animation node, a time warp from the clip's local time to progress, edited
// inline. Its progress output feeds an Action node; arc and staging show a time input from the
// motion path's Animation node (Figure 6), drawn but not connectable.
import { Handle, Position, type NodeProps } from '@xyflow/react';
import { memo } from 'react';
import { CurveEditor } from './CurveEditor';
import type { AnimationFlowNode } from './graph-view';

export const AnimationNode = memo(function AnimationNode({ data }: NodeProps<AnimationFlowNode>) {
  return (
    <div className={`graph-node animation-node${data.highlighted ? ' highlighted' : ''}`} data-node-kind="animation">
      {data.timeInput && <Handle type="target" position={Position.Left} id="time" isConnectable={false} className="time-handle" />}
      <div className="node-title">Animation</div>
      <CurveEditor trackId={data.trackId} nodeId={data.nodeId} points={data.points} shown={data.shown} editable={data.editable} rules={{ holdEnds: data.holdEnds }} />
      {data.note && <p className="node-note">{data.note}</p>}
      <Handle type="source" position={Position.Right} id="progress" className="handle-progress" title="progress" />
    </div>
  );
});
