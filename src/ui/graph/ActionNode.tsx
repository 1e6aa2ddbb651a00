// paper §5.1.3: an Action node, what a clip changes (a transform, the lattice, the trail). Its
// inputs are the clip parameters it reads, listed from its registry module; the progress input
// comes from an Animation node and its output goes to the Effect node.
import { Handle, Position, type NodeProps } from '@xyflow/react';
import { memo } from 'react';
import { actionModule } from '../../engine/registry';
import type { ActionFlowNode } from './graph-view';
import { ConnectMenu } from './ConnectMenu';

export const ActionNode = memo(function ActionNode({ id, data, selected }: NodeProps<ActionFlowNode>) {
  const fields = actionModule(data.action).fields;
  return (
    <div
      className={`graph-node action-node${data.running ? '' : ' spare'}${data.highlighted ? ' highlighted' : ''}${selected ? ' selected' : ''}`}
      data-node-kind="action"
      data-action={data.action}
      aria-label={`${data.label} Action node`}
    >
      <Handle type="target" position={Position.Left} id="progress" className="handle-progress" title="progress" />
      <div className="node-title">{data.label}</div>
      <ul className="node-inputs">
        <li>progress</li>
        {fields.map((field) => (
          <li key={field.key}>{field.label}</li>
        ))}
      </ul>
      {!data.running && <p className="node-note">Not running: connect it to the Effect node (and an Animation node to it).</p>}
      <ConnectMenu flowNodeId={id} output="action" />
      <Handle type="source" position={Position.Right} id="action" className="handle-action" title="action" />
    </div>
  );
});
