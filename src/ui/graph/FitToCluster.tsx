// Brings the highlighted cluster into view when the selection moves to another track (a clip
// clicked on the timeline, a cluster clicked here), so the cluster being worked on is readable
// however many tracks the object has (and again when a node is added to it or removed). Inside <ReactFlow>, for its viewport.
import { useReactFlow, useStore } from '@xyflow/react';
import { useEffect, useRef } from 'react';
import { flowId } from './graph-view';

export function FitToCluster({ trackId, nodeIds }: { trackId: string | null; nodeIds: readonly string[] }) {
  const { fitView } = useReactFlow();
  const ids = trackId ? nodeIds.filter((id) => id.startsWith(flowId(trackId, ''))) : nodeIds;
  // A node just added has no size until React Flow has measured it, and fitting before then would
  // leave it out of view (below the panel's edge): wait until every node of the cluster has one.
  const measured = useStore((state) => ids.every((id) => (state.nodeLookup.get(id)?.measured.width ?? 0) > 0));
  // When the cluster in focus changes or gains or loses a node, not on every edit of it (React
  // Flow measures replaced nodes again, so `measured` flickers on edits: it is not the trigger).
  const key = `${trackId} ${ids.length}`;
  const fitted = useRef<string | null>(null);
  useEffect(() => {
    if (!measured || fitted.current === key) return;
    fitted.current = key;
    void fitView({ nodes: ids.map((id) => ({ id })), padding: 0.08, maxZoom: 1.1, duration: 0 });
  }, [key, measured, fitView, ids]);
  return null;
}
