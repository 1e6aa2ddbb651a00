// The heading of one track's cluster in the graph panel: what it is, whether its graph is the
// preset's, its own or shared (and by how many tracks, with Make unique), its name (a custom
// stylization's name in the library), a graph of another track to run instead (paper Figure 8f),
// and the Action nodes of the registry to add. Clicking it selects the track.
import { memo, useState } from 'react';
import type { NodeProps } from '@xyflow/react';
import type { SceneDoc } from '../../engine/schema';
import { effectNodeOf } from '../../engine/cluster';
import { ACTION_TYPES, actionModule, effectModule } from '../../engine/registry';
import { addActionNode, assignGraph, graphUsers, makeGraphUnique, renameGraph, trackGraph } from '../../store/graph-edits';
import { useScene } from '../../store/scene-store';
import { useSceneValue } from '../hooks/useSceneValue';
import { trackLabel } from '../timeline/track-label';
import { targetName } from '../timeline/rows';
import type { HeaderFlowNode } from './graph-view';

function NameField({ trackId, name }: { trackId: string; name: string }) {
  const [draft, setDraft] = useState<string | null>(null);
  const commit = () => {
    if (draft !== null && draft.trim() && draft !== name) useScene.getState().apply((doc) => renameGraph(doc, trackId, draft), 'rename stylization');
    setDraft(null);
  };
  return (
    <input
      type="text"
      className="nodrag graph-name"
      aria-label="Graph name"
      value={draft ?? name}
      maxLength={120}
      onChange={(event) => setDraft(event.target.value)}
      onBlur={commit}
      onKeyDown={(event) => {
        if (event.key === 'Enter') (event.target as HTMLInputElement).blur();
        if (event.key === 'Escape') setDraft(null);
      }}
    />
  );
}

/** What a cluster's heading shows, as plain data: a curve drag in the cluster changes none of it. */
function clusterHeading(doc: SceneDoc, trackId: string) {
  const track = doc.tracks.find((t) => t.id === trackId);
  if (!track) return null;
  const graph = trackGraph(doc, track);
  const own = track.graphId === graph.id;
  const users = own ? graphUsers(doc, graph.id).length : 1;
  const custom = effectModule(track.stylization).custom === true;
  return {
    title: `${trackLabel(doc, track)} — ${targetName(doc, track.target)}`,
    status: !own ? 'Preset cluster' : users > 1 ? `Shared by ${users} tracks` : custom ? 'Custom stylization' : 'Own graph',
    named: own || custom,
    name: graph.name,
    users,
    /** Graphs of other tracks it could run instead (Figure 8f). */
    others: doc.graphs.filter((g) => g.id !== track.graphId && effectNodeOf(g)).map((g) => ({ id: g.id, label: `${g.name} (${graphUsers(doc, g.id).length} tracks)` })),
    /** Below the lowest node, where an added Action node goes. */
    nextNodeY: Math.max(0, ...graph.nodes.map((n) => n.position.y)) + 210,
  };
}

export const ClusterHeader = memo(function ClusterHeader({ data }: NodeProps<HeaderFlowNode>) {
  const trackId = data.trackId;
  const heading = useSceneValue((doc) => clusterHeading(doc, trackId));
  const [adding, setAdding] = useState(false);
  if (!heading) return null;
  const apply = useScene.getState().apply;
  return (
    <div className={`cluster-header${data.highlighted ? ' highlighted' : ''}`} data-track-id={trackId}>
      <strong className="cluster-title">{heading.title}</strong>
      <span className="cluster-status" data-testid="graph-status">
        {heading.status}
      </span>
      {heading.named && <NameField key={heading.name} trackId={trackId} name={heading.name} />}
      {heading.users > 1 && (
        <button type="button" className="small nodrag" onClick={(event) => { event.stopPropagation(); apply((d) => makeGraphUnique(d, trackId), 'make graph unique'); }}>
          Make unique
        </button>
      )}
      {heading.others.length > 0 && (
        <select
          className="nodrag"
          aria-label="Use the graph of"
          value=""
          onClick={(event) => event.stopPropagation()}
          onChange={(event) => apply((d) => assignGraph(d, trackId, event.target.value), 'share graph')}
        >
          <option value="">Use graph…</option>
          {heading.others.map((g) => (
            <option key={g.id} value={g.id}>
              {g.label}
            </option>
          ))}
        </select>
      )}
      <span className="add-node nodrag">
        <button type="button" className="small" aria-expanded={adding} onClick={(event) => { event.stopPropagation(); setAdding(!adding); }}>
          + Action node
        </button>
        {adding && (
          <span className="add-node-menu" role="menu">
            {ACTION_TYPES.map((action) => (
              <button
                key={action}
                type="button"
                role="menuitem"
                onClick={(event) => {
                  event.stopPropagation();
                  setAdding(false);
                  apply((d) => addActionNode(d, trackId, action, { x: 250, y: heading.nextNodeY }).doc, `add ${actionModule(action).label} node`);
                }}
              >
                {actionModule(action).label}
              </button>
            ))}
          </span>
        )}
      </span>
    </div>
  );
});
