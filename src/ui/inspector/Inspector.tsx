// The Inspector: the selected clips' parameters (paper §4.2, Figure 2) or the selected object's.
// With several clips selected it edits the active one (the last clicked) and every other selected
// clip of its kind together, showing "—" where they differ. It re-renders on document and
// selection changes only, never on playhead moves.
import type { SceneDoc } from '../../engine/schema';
import { targetName } from '../timeline/rows';
import { trackLabel } from '../timeline/track-label';
import { clipsOfActiveKind, isMixed } from '../../store/multi-clip-edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { useSceneValue } from '../hooks/useSceneValue';
import { presetCluster, runningCluster } from '../../engine/cluster';
import { graphUsers } from '../../store/graph-edits';
import { clipInactiveReason } from '../../engine/requirements';
import { applyTiming } from './clip-edits';
import { CommonSection, type PhysicalTiming } from './CommonSection';
import { bakedPathOf } from '../../engine/compile';
import { physicalCurve } from '../../engine/physical-timing';
import { ObjectSection } from './ObjectSection';
import { NumberField, Section } from './ParamFields';
import { durationRange, START_RANGE } from '../fields/ranges';
import { PathSection } from './PathSection';
import { StylizationSection } from './StylizationSection';

/**
 * What the clip inspector draws, from the document and the selected clips (null when none is
 * editable here). Plain data compared by substance, so an edit that changes none of it (a curve
 * drag: ClipCurvePlot follows the curve by itself) does not re-render the inspector.
 */
function clipInspectorView(doc: SceneDoc, selectedClipIds: readonly string[]) {
  const locations = selectedClipIds.length ? clipsOfActiveKind(doc, selectedClipIds) : [];
  const active = locations[0];
  if (!active) return null;
  const { track } = active;
  const running = runningCluster(doc, track);
  const { action, custom } = running ?? presetCluster(track.stylization);
  return {
    locations,
    cluster: { action, custom },
    running: running !== null,
    sharedBy: graphUsers(doc, track.graphId).length,
    graphName: doc.graphs.find((g) => g.id === track.graphId)?.name ?? '',
    inactive: clipInactiveReason(doc, track, active.clip),
    label: trackLabel(doc, track),
    targetName: targetName(doc, track.target),
    owners: [...new Set(locations.map((l) => targetName(doc, l.track.target)))],
    paths: doc.paths,
    fps: doc.settings.fps,
    physical: physicalTimingOf(doc, track.stylization, active.clip.params.pathId),
  };
}

function physicalTimingOf(doc: SceneDoc, stylization: string, pathId: unknown): PhysicalTiming {
  if (stylization !== 'motionPath') return null;
  const path = doc.paths.find((p) => p.id === pathId);
  return { hops: !!path && physicalCurve(bakedPathOf(path)) !== null };
}
type ClipInspectorView = NonNullable<ReturnType<typeof clipInspectorView>>;

function ClipInspector({ view, selectedCount }: { view: ClipInspectorView; selectedCount: number }) {
  const { locations, cluster, running, sharedBy, inactive, label, owners } = view;
  const { track, clip } = locations[0]!;
  const clips = locations.map((l) => l.clip);
  const ids = clips.map((c) => c.id);
  const others = selectedCount - locations.length;
  return (
    <>
      <h2 className="inspector-heading">
        {label} — {view.targetName}
      </h2>
      {inactive && <p className="inactive-note" role="note">Inactive: {inactive}</p>}
      {sharedBy > 1 && (
        <p className="hint" data-testid="shared-graph">
          Its node graph “{view.graphName}” is shared by {sharedBy} tracks: editing the graph changes all of them.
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
      <CommonSection clips={clips} cluster={cluster} physical={view.physical} />
      <Section title="Timing">
        <NumberField label="Start" unit="s" value={clip.start} mixed={isMixed(clips.map((c) => c.start))} range={START_RANGE} onCommit={(start) => applyTiming(ids, { start })} />
        <NumberField
          label="Duration"
          unit="s"
          value={clip.duration}
          mixed={isMixed(clips.map((c) => c.duration))}
          range={durationRange(view.fps)}
          onCommit={(duration) => applyTiming(ids, { duration })}
        />
      </Section>
      {running ? (
        <>
          <StylizationSection track={track} cluster={cluster} clips={clips} paths={view.paths} />
          {cluster.action === 'motionPath' && <PathSection clip={clip} paths={view.paths} />}
        </>
      ) : (
        <p className="hint">Connect an Action node and an Animation node to its Effect node in the node graph to edit its parameters.</p>
      )}
    </>
  );
}

export function Inspector() {
  const selectedClipIds = useUi((state) => state.selectedClipIds);
  const objectId = useUi((state) => state.selectedObjectIds[0] ?? null);
  const view = useSceneValue((doc) => clipInspectorView(doc, selectedClipIds));
  const object = useScene((state) => (view || !objectId ? undefined : state.doc.objects.find((o) => o.id === objectId)));

  return (
    <aside className="inspector" aria-label="Inspector">
      {view ? (
        // Keyed by the clips edited, so typed drafts and errors never carry over to other clips.
        <ClipInspector key={view.locations.map((l) => l.clip.id).join(' ')} view={view} selectedCount={selectedClipIds.length} />
      ) : object ? (
        <ObjectSection key={object.id} object={object} />
      ) : (
        <p className="hint">Select a clip or an object to see its settings.</p>
      )}
    </aside>
  );
}
