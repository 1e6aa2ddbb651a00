// The fields every frame export asks for: size, frame rate, range and background, each with its
// problem in words beside it (export-settings.ts decides them).
import type { SceneDoc } from '../../engine/schema';
import type { FieldProblems, FrameSettings, SizePreset } from './export-settings';

interface Props {
  settings: FrameSettings;
  change: (patch: Partial<FrameSettings>) => void;
  problems: FieldProblems;
  doc: SceneDoc;
  sizes: readonly SizePreset[];
  /** Frame rates offered in a list (GIF); otherwise a number field. */
  frameRates?: readonly number[];
  transparentAllowed: boolean;
  disabled: boolean;
}

const num = (value: string) => (value.trim() === '' ? NaN : Number(value));

function Problem({ id, text }: { id: string; text?: string }) {
  return text ? <span className="field-problem" id={id} role="alert">{text}</span> : null;
}

export function FrameFields({ settings, change, problems, doc, sizes, frameRates, transparentAllowed, disabled }: Props) {
  const custom = settings.size === 'custom';
  return (
    <fieldset className="export-fields" disabled={disabled}>
      <label>
        Size
        <select
          value={settings.size}
          onChange={(event) => {
            const preset = sizes.find((s) => s.label === event.currentTarget.value);
            change(preset ? { size: preset.label, width: preset.width, height: preset.height } : { size: 'custom' });
          }}
        >
          {sizes.map((s) => (
            <option key={s.label} value={s.label}>{`${s.label} (${s.width} × ${s.height})`}</option>
          ))}
          <option value="custom">Custom…</option>
        </select>
      </label>
      {custom && (
        <div className="export-row">
          <label>
            Width
            <input type="number" min={16} step={2} value={Number.isNaN(settings.width) ? '' : settings.width} aria-invalid={!!problems.width} aria-describedby="problem-width" onChange={(e) => change({ width: num(e.currentTarget.value) })} />
          </label>
          <label>
            Height
            <input type="number" min={16} step={2} value={Number.isNaN(settings.height) ? '' : settings.height} aria-invalid={!!problems.height} aria-describedby="problem-height" onChange={(e) => change({ height: num(e.currentTarget.value) })} />
          </label>
        </div>
      )}
      <Problem id="problem-width" text={problems.width} />
      <Problem id="problem-height" text={problems.height} />
      <label>
        Frame rate
        {frameRates ? (
          <select value={settings.fps} onChange={(e) => change({ fps: Number(e.currentTarget.value) })}>
            {frameRates.map((fps) => (
              <option key={fps} value={fps}>{`${fps} fps`}</option>
            ))}
          </select>
        ) : (
          <input type="number" min={1} max={60} value={Number.isNaN(settings.fps) ? '' : settings.fps} aria-invalid={!!problems.fps} aria-describedby="problem-fps" onChange={(e) => change({ fps: num(e.currentTarget.value) })} />
        )}
      </label>
      <Problem id="problem-fps" text={problems.fps} />
      <div className="export-row" role="radiogroup" aria-label="Range">
        <label className="inline">
          <input type="radio" name="range" checked={settings.wholeScene} onChange={() => change({ wholeScene: true })} />
          {`Whole scene (0 – ${doc.settings.duration} s)`}
        </label>
        <label className="inline">
          <input type="radio" name="range" checked={!settings.wholeScene} onChange={() => change({ wholeScene: false })} />
          Span
        </label>
      </div>
      {!settings.wholeScene && (
        <div className="export-row">
          <label>
            From (s)
            <input type="number" min={0} step={0.1} value={Number.isNaN(settings.start) ? '' : settings.start} aria-invalid={!!problems.start} aria-describedby="problem-start" onChange={(e) => change({ start: num(e.currentTarget.value) })} />
          </label>
          <label>
            To (s)
            <input type="number" min={0} step={0.1} value={Number.isNaN(settings.end) ? '' : settings.end} aria-invalid={!!problems.end} aria-describedby="problem-end" onChange={(e) => change({ end: num(e.currentTarget.value) })} />
          </label>
        </div>
      )}
      <Problem id="problem-start" text={problems.start} />
      <Problem id="problem-end" text={problems.end} />
      <label>
        Background
        <select value={settings.background} onChange={(e) => change({ background: e.currentTarget.value as FrameSettings['background'] })}>
          <option value="stage">The viewport's</option>
          <option value="color">A colour</option>
          {transparentAllowed && <option value="transparent">Transparent</option>}
        </select>
      </label>
      {settings.background === 'color' && (
        <label>
          Background colour
          <input type="color" value={settings.color} onChange={(e) => change({ color: e.currentTarget.value })} />
        </label>
      )}
    </fieldset>
  );
}
