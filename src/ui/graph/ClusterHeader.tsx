// The heading of one track's cluster in the graph panel: what it is, whether its graph is the
// preset's, its own or shared (and by how many tracks, with Make unique), its name (a custom
// stylization's name in the library), a graph of another track to run instead (paper Figure 8f),
// and the Action nodes of the registry to add. Clicking it selects the track.
import { memo, useState } from 'react';
import type { NodeProps } from '@xyflow/react';
import { effectNodeOf } from '../../engine/cluster';
import { ACTION_TYPES, actionModule, effectModule } from '../../engine/registry';
import { addActionNode, assignGraph, graphUsers, makeGraphUnique, renameGraph, trackGraph } from '../../store/graph-edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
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

export const ClusterHeader = memo(function ClusterHeader({ data }: NodeProps<HeaderFlowNode>) {
  const doc = useScene((state) => state.doc);
  const [adding, setAdding] = useState(false);
  const track = doc.tracks.find((t) => t.id === data.trackId);
  if (!track) return null;
  const graph = trackGraph(doc, track);
  const own = track.graphId === graph.id;
  const users = own ? graphUsers(doc, graph.id).length : 1;
  const others = doc.graphs.filter((g) => g.id !== track.graphId && effectNodeOf(g));
  const apply = useScene.getState().apply;
  const select = () => useUi.getState().selectTrack(track.id, track.clips.map((c) => c.id));
  const custom = effectModule(track.stylization).custom === true;
  return (
    <div className={`cluster-header${data.highlighted ? ' highlighted' : ''}`} data-track-id={track.id} onClick={select}>
      <strong className="cluster-title">
        {trackLabel(doc, track)} — {targetName(doc, track.target)}
      </strong>
      <span className="cluster-status" data-testid="graph-status">
        {!own ? 'Preset cluster' : users > 1 ? `Shared by ${users} tracks` : custom ? 'Custom stylization' : 'Own graph'}
      </span>
      {(own || custom) && <NameField key={graph.name} trackId={track.id} name={graph.name} />}
      {users > 1 && (
        <button type="button" className="small nodrag" onClick={(event) => { event.stopPropagation(); apply((d) => makeGraphUnique(d, track.id), 'make graph unique'); }}>
          Make unique
        </button>
      )}
      {others.length > 0 && (
        <select
          className="nodrag"
          aria-label="Use the graph of"
          value=""
          onClick={(event) => event.stopPropagation()}
          onChange={(event) => apply((d) => assignGraph(d, track.id, event.target.value), 'share graph')}
        >
          <option value="">Use graph…</option>
          {others.map((g) => (
            <option key={g.id} value={g.id}>
              {g.name} ({graphUsers(doc, g.id).length} tracks)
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
                  const bottom = Math.max(0, ...graph.nodes.map((n) => n.position.y));
                  apply((d) => addActionNode(d, track.id, action, { x: 250, y: bottom + 210 }).doc, `add ${actionModule(action).label} node`);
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
