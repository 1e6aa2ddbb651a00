// paper §5.1.2: the Effect node ties the cluster to its clips through its Stylization Type: a
// preset's, or Custom (§5.3), which runs the Animation curve as drawn. It has no output.
import { Handle, Position, type NodeProps } from '@xyflow/react';
import { memo } from 'react';
import { effectModule, STYLIZATIONS, type Stylization } from '../../engine/registry';
import { setEffectType } from '../../store/graph-edits';
import { useScene } from '../../store/scene-store';
import type { EffectFlowNode } from './graph-view';

export const EffectNode = memo(function EffectNode({ data }: NodeProps<EffectFlowNode>) {
  const id = `effect-type-${data.trackId}`;
  return (
    <div className={`graph-node effect-node${data.incomplete ? ' incomplete' : ''}${data.highlighted ? ' highlighted' : ''}`} data-node-kind="effect">
      <Handle type="target" position={Position.Left} id="action" className="handle-action" title="action" />
      <div className="node-title">Effect</div>
      <label htmlFor={id} className="node-field-label">Stylization Type</label>
      <select
        id={id}
        className="nodrag"
        value={data.stylization}
        onChange={(event) => useScene.getState().apply((doc) => setEffectType(doc, data.trackId, event.target.value as Stylization), 'change Stylization Type')}
      >
        {STYLIZATIONS.map((stylization) => (
          <option key={stylization} value={stylization}>
            {effectModule(stylization).label}
          </option>
        ))}
      </select>
      {data.incomplete && (
        <p className="node-warning" role="alert">
          Incomplete: {data.incomplete}. Its clips do nothing until it is connected.
        </p>
      )}
    </div>
  );
});
