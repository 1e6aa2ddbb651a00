// paper §4.2.1 and §4.2.3: parameters every clip has — Clip Direction, Easing with its speeds
// (Slow-in exposes End Speed, Slow-out Start Speed, None both; a motion path clip may also take
// Physical timing, engine/physical-timing.ts), and the Animation Curve.
import type { ResolvedCluster } from '../../engine/cluster';
import type { Clip, EasingMode } from '../../engine/schema';
import { isMixed, patchClipsEasing, setClipsDirection } from '../../store/multi-clip-edits';
import { useScene } from '../../store/scene-store';
import { ClipCurvePlot } from './CurvePlot';
import { Section, SelectField, SliderField, type Option } from './ParamFields';
import { SPEED_RANGE } from '../fields/ranges';

const EASING_OPTIONS: readonly Option<EasingMode>[] = [
  { value: 'slowInSlowOut', label: 'Slow-in & Slow-out' },
  { value: 'slowIn', label: 'Slow-in' },
  { value: 'slowOut', label: 'Slow-out' },
  { value: 'none', label: 'None' },
];
const PHYSICAL_OPTION: Option<EasingMode> = { value: 'physical', label: 'Physical (gravity)' };

/**
 * Whether a clip can take Physical timing: null when it cannot (not a Motion Path clip), else
 * whether its path has hops gravity can time (corners and height).
 */
export type PhysicalTiming = null | { hops: boolean };

const DIRECTIONS: readonly { value: Clip['direction']; label: string }[] = [
  { value: 'forward', label: 'Forward »' },
  { value: 'reverse', label: 'Reverse «' },
];

/** Which speeds an easing mode exposes (paper §4.2.3). */
export function exposedSpeeds(mode: EasingMode): { start: boolean; end: boolean } {
  return { start: mode === 'slowOut' || mode === 'none', end: mode === 'slowIn' || mode === 'none' };
}

/** `clips`: the clips being edited, the active one first (its values are the ones shown). */
export function CommonSection({ clips, cluster, physical = null }: { clips: readonly Clip[]; cluster: Pick<ResolvedCluster, 'custom'>; physical?: PhysicalTiming }) {
  const clip = clips[0]!;
  const clipId = clip.id;
  const ids = clips.map((c) => c.id);
  const { easing } = clip;
  const mixed = (read: (c: Clip) => unknown) => isMixed(clips.map(read));
  const subject = clips.length > 1 ? ` of ${clips.length} clips` : '';
  const speeds = exposedSpeeds(easing.mode);
  const apply = useScene.getState().apply;

  return (
    <Section title="Common">
      <div className="field">
        <span className="field-label" id={`${clipId}-direction`}>Clip Direction</span>
        <div className="toggle-group" role="group" aria-labelledby={`${clipId}-direction`}>
          {DIRECTIONS.map(({ value, label }) => (
            <button
              key={value}
              type="button"
              aria-pressed={!mixed((c) => c.direction) && clip.direction === value}
              onClick={() => apply((doc) => setClipsDirection(doc, ids, value), `change Clip Direction${subject}`)}
            >
              {label}
            </button>
          ))}
        </div>
      </div>
      <SelectField
        label="Easing"
        value={easing.mode}
        mixed={mixed((c) => c.easing.mode)}
        options={physical ? [...EASING_OPTIONS, PHYSICAL_OPTION] : EASING_OPTIONS}
        disabled={cluster.custom}
        onChange={(mode) => apply((doc) => patchClipsEasing(doc, ids, { mode }), `change Easing${subject}`)}
      />
      {cluster.custom ? (
        <p className="hint">This track&apos;s node graph defines its own curve; Easing does not change it.</p>
      ) : (
        <>
          {easing.mode === 'physical' && (
            <p className="hint" data-testid="physical-hint">
              {physical?.hops
                ? 'Each hop between corner vertices lasts as long as gravity makes it: slow at the top, fast at the floor.'
                : 'Physical timing needs a path with corner vertices and height (a Bounce path); until then the clip eases in and out.'}
            </p>
          )}
          {speeds.start && (
            <SliderField
              label="Start Speed"
              value={easing.startSpeed}
              mixed={mixed((c) => c.easing.startSpeed)}
              range={SPEED_RANGE}
              step={0.05}
              unit="×"
              stepLabel={`change Start Speed${subject}`}
              edit={(doc, startSpeed) => patchClipsEasing(doc, ids, { startSpeed })}
            />
          )}
          {speeds.end && (
            <SliderField
              label="End Speed"
              value={easing.endSpeed}
              mixed={mixed((c) => c.easing.endSpeed)}
              range={SPEED_RANGE}
              step={0.05}
              unit="×"
              stepLabel={`change End Speed${subject}`}
              edit={(doc, endSpeed) => patchClipsEasing(doc, ids, { endSpeed })}
            />
          )}
        </>
      )}
      <div className="field">
        <span className="field-label">Animation Curve</span>
        <ClipCurvePlot clipId={clipId} direction={clip.direction} />
      </div>
    </Section>
  );
}
