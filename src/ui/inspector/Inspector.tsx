// The Inspector: the selected clip's parameters (paper §4.2, Figure 2) or the selected object's.
// It re-renders on document and selection changes only, never on playhead moves.
import type { SceneDoc } from '../../engine/schema';
import { targetName } from '../timeline/rows';
import { presetInfo } from '../../engine/presets';
import { findClip, type ClipLocation } from '../../store/edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { trackCluster } from '../../engine/cluster';
import { clipCurve } from '../../engine/evaluate';
import { clipInactiveReason } from '../../engine/requirements';
import { applyTiming } from './clip-edits';
import { CommonSection } from './CommonSection';
import { ObjectSection } from './ObjectSection';
import { NumberField, Section } from './ParamFields';
import { durationRange, START_RANGE } from '../fields/ranges';
import { PathSection } from './PathSection';
import { StylizationSection } from './StylizationSection';

function ClipInspector({ doc, location }: { doc: SceneDoc; location: ClipLocation }) {
  const { track, clip } = location;
  const cluster = trackCluster(doc, track);
  const inactive = clipInactiveReason(doc, track, clip);
  return (
    <>
      <h2 className="inspector-heading">
        {presetInfo(track.stylization).label} — {targetName(doc, track.target)}
      </h2>
      {inactive && <p className="inactive-note" role="note">Inactive: {inactive}</p>}
      <CommonSection clip={clip} cluster={cluster} curve={clipCurve(doc, track, clip)} />
      <Section title="Timing">
        <NumberField label="Start" unit="s" value={clip.start} range={START_RANGE} onCommit={(start) => applyTiming(clip.id, { start })} />
        <NumberField
          label="Duration"
          unit="s"
          value={clip.duration}
          range={durationRange(doc.settings.fps)}
          onCommit={(duration) => applyTiming(clip.id, { duration })}
        />
      </Section>
      <StylizationSection track={track} cluster={cluster} clip={clip} paths={doc.paths} />
      {cluster.action === 'motionPath' && <PathSection clip={clip} paths={doc.paths} />}
    </>
  );
}

export function Inspector() {
  const doc = useScene((state) => state.doc);
  const clipId = useUi((state) => state.selectedClipIds[0] ?? null);
  const objectId = useUi((state) => state.selectedObjectIds[0] ?? null);
  const location = clipId ? findClip(doc, clipId) : null;
  const object = !location && objectId ? doc.objects.find((o) => o.id === objectId) : undefined;

  return (
    <aside className="inspector" aria-label="Inspector">
      {location ? (
        // Keyed by clip, so typed drafts and errors never carry over to another clip.
        <ClipInspector key={location.clip.id} doc={doc} location={location} />
      ) : object ? (
        <ObjectSection key={object.id} object={object} />
      ) : (
        <p className="hint">Select a clip or an object to see its settings.</p>
      )}
    </aside>
  );
}
