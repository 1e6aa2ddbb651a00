// The Inspector: the selected clips' parameters (paper §4.2, Figure 2) or the selected object's.
// With several clips selected it edits the active one (the last clicked) and every other selected
// clip of its kind together, showing "—" where they differ. It re-renders on document and
// selection changes only, never on playhead moves.
import type { SceneDoc } from '../../engine/schema';
import { targetName } from '../timeline/rows';
import { trackLabel } from '../timeline/track-label';
import type { ClipLocation } from '../../store/edits';
import { clipsOfActiveKind, isMixed } from '../../store/multi-clip-edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { runningCluster, trackCluster } from '../../engine/cluster';
import { graphUsers } from '../../store/graph-edits';
import { clipCurve } from '../../engine/evaluate';
import { clipInactiveReason } from '../../engine/requirements';
import { applyTiming } from './clip-edits';
import { CommonSection } from './CommonSection';
import { ObjectSection } from './ObjectSection';
import { NumberField, Section } from './ParamFields';
import { durationRange, START_RANGE } from '../fields/ranges';
import { PathSection } from './PathSection';
import { StylizationSection } from './StylizationSection';

function ClipInspector({ doc, locations, selectedCount }: { doc: SceneDoc; locations: ClipLocation[]; selectedCount: number }) {
  const { track, clip } = locations[0]!;
  const cluster = trackCluster(doc, track);
  const running = runningCluster(doc, track) !== null;
  const sharedBy = graphUsers(doc, track.graphId).length;
  const inactive = clipInactiveReason(doc, track, clip);
  const clips = locations.map((l) => l.clip);
  const ids = clips.map((c) => c.id);
  const label = trackLabel(doc, track);
  const owners = [...new Set(locations.map((l) => targetName(doc, l.track.target)))];
  const others = selectedCount - locations.length;
  return (
    <>
      <h2 className="inspector-heading">
        {label} — {targetName(doc, track.target)}
      </h2>
      {inactive && <p className="inactive-note" role="note">Inactive: {inactive}</p>}
      {sharedBy > 1 && (
        <p className="hint" data-testid="shared-graph">
          Its node graph “{doc.graphs.find((g) => g.id === track.graphId)?.name}” is shared by {sharedBy} tracks: editing the graph changes all of them.
        </p>
      )}
      {locations.length > 1 && (
        <p className="multi-edit" data-testid="multi-edit">
          Editing {locations.length} {label} clips ({owners.join(', ')}): a change applies to all of them; “—” marks values that differ.
        </p>
      )}
      {others > 0 && (
        <p className="hint">
          {others} other selected clip{others === 1 ? ' is' : 's are'} of another kind and {others === 1 ? 'is' : 'are'} not edited here; click one to edit its kind.
        </p>
      )}
      <CommonSection clips={clips} cluster={cluster} curve={clipCurve(doc, track, clip)} />
      <Section title="Timing">
        <NumberField label="Start" unit="s" value={clip.start} mixed={isMixed(clips.map((c) => c.start))} range={START_RANGE} onCommit={(start) => applyTiming(ids, { start })} />
        <NumberField
          label="Duration"
          unit="s"
          value={clip.duration}
          mixed={isMixed(clips.map((c) => c.duration))}
          range={durationRange(doc.settings.fps)}
          onCommit={(duration) => applyTiming(ids, { duration })}
        />
      </Section>
      {running ? (
        <>
          <StylizationSection track={track} cluster={cluster} clips={clips} paths={doc.paths} />
          {cluster.action === 'motionPath' && <PathSection clip={clip} paths={doc.paths} />}
        </>
      ) : (
        <p className="hint">Connect an Action node and an Animation node to its Effect node in the node graph to edit its parameters.</p>
      )}
    </>
  );
}

export function Inspector() {
  const doc = useScene((state) => state.doc);
  const selectedClipIds = useUi((state) => state.selectedClipIds);
  const objectId = useUi((state) => state.selectedObjectIds[0] ?? null);
  const locations = selectedClipIds.length ? clipsOfActiveKind(doc, selectedClipIds) : [];
  const object = locations.length === 0 && objectId ? doc.objects.find((o) => o.id === objectId) : undefined;

  return (
    <aside className="inspector" aria-label="Inspector">
      {locations.length ? (
        // Keyed by the clips edited, so typed drafts and errors never carry over to other clips.
        <ClipInspector key={locations.map((l) => l.clip.id).join(' ')} doc={doc} locations={locations} selectedCount={selectedClipIds.length} />
      ) : object ? (
        <ObjectSection key={object.id} object={object} />
      ) : (
        <p className="hint">Select a clip or an object to see its settings.</p>
      )}
    </aside>
  );
}
