// paper §4.2.1 and §4.2.3: parameters every clip has — Clip Direction, Easing with its speeds
// (Slow-in exposes End Speed, Slow-out Start Speed, None both), and the Animation Curve.
import type { ResolvedCluster } from '../../engine/cluster';
import type { Clip, CurvePoint, EasingMode } from '../../engine/schema';
import { setClipDirection, setClipEasing } from '../../store/edits';
import { useScene } from '../../store/scene-store';
import { patchEasing } from './clip-edits';
import { CurvePlot } from './CurvePlot';
import { Section, SelectField, SliderField, type Option } from './ParamFields';
import { SPEED_RANGE } from '../fields/ranges';

const EASING_OPTIONS: readonly Option<EasingMode>[] = [
  { value: 'slowInSlowOut', label: 'Slow-in & Slow-out' },
  { value: 'slowIn', label: 'Slow-in' },
  { value: 'slowOut', label: 'Slow-out' },
  { value: 'none', label: 'None' },
];

const DIRECTIONS: readonly { value: Clip['direction']; label: string }[] = [
  { value: 'forward', label: 'Forward »' },
  { value: 'reverse', label: 'Reverse «' },
];

/** Which speeds an easing mode exposes (paper §4.2.3). */
export function exposedSpeeds(mode: EasingMode): { start: boolean; end: boolean } {
  return { start: mode === 'slowOut' || mode === 'none', end: mode === 'slowIn' || mode === 'none' };
}

/** `curve`: the clip's Animation curve as it runs (engine clipCurve: Easing, and pauses from squash clips). */
export function CommonSection({ clip, cluster, curve }: { clip: Clip; cluster: ResolvedCluster; curve: readonly CurvePoint[] }) {
  const clipId = clip.id;
  const { easing } = clip;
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
              aria-pressed={clip.direction === value}
              onClick={() => apply((doc) => setClipDirection(doc, clipId, value))}
            >
              {label}
            </button>
          ))}
        </div>
      </div>
      <SelectField
        label="Easing"
        value={easing.mode}
        options={EASING_OPTIONS}
        disabled={cluster.custom}
        onChange={(mode) => apply((doc) => setClipEasing(doc, clipId, { ...easing, mode }))}
      />
      {cluster.custom ? (
        <p className="hint">This track&apos;s node graph defines its own curve; Easing does not change it.</p>
      ) : (
        <>
          {speeds.start && (
            <SliderField
              label="Start Speed"
              value={easing.startSpeed}
              range={SPEED_RANGE}
              step={0.05}
              unit="×"
              edit={(doc, startSpeed) => patchEasing(doc, clipId, { startSpeed })}
            />
          )}
          {speeds.end && (
            <SliderField
              label="End Speed"
              value={easing.endSpeed}
              range={SPEED_RANGE}
              step={0.05}
              unit="×"
              edit={(doc, endSpeed) => patchEasing(doc, clipId, { endSpeed })}
            />
          )}
        </>
      )}
      <div className="field">
        <span className="field-label">Animation Curve</span>
        <CurvePlot points={curve} direction={clip.direction} />
      </div>
    </Section>
  );
}
