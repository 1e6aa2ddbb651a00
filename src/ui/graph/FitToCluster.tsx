// Brings the highlighted cluster into view when the selection moves to another track (a clip
// clicked on the timeline, a cluster clicked here), so the cluster being worked on is readable
// however many tracks the object has. Inside <ReactFlow>, for its viewport.
import { useNodesInitialized, useReactFlow } from '@xyflow/react';
import { useEffect } from 'react';
import { flowId } from './graph-view';

export function FitToCluster({ trackId, nodeIds }: { trackId: string | null; nodeIds: readonly string[] }) {
  const { fitView } = useReactFlow();
  const ready = useNodesInitialized();
  useEffect(() => {
    if (!ready) return;
    const ids = trackId ? nodeIds.filter((id) => id.startsWith(flowId(trackId, ''))) : nodeIds;
    void fitView({ nodes: ids.map((id) => ({ id })), padding: 0.08, maxZoom: 1.1, duration: 0 });
    // Only when the cluster in focus changes, not on every edit of it.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [trackId, ready]);
  return null;
}
