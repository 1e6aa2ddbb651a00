// paper §4.2: the parameters of the selected clip's stylization, as its cluster's Action and
// Effect modules declare them (registry/types.ts FieldSpec). Nothing here knows a stylization.
import type { ResolvedCluster } from '../../engine/cluster';
import { actionModule, clipFields, clipHelp, clipParamsSchema, effectModule, type ActionType } from '../../engine/registry';
import type { FieldSpec } from '../../engine/registry/types';
import type { Clip, MotionPath, Track, Vec3 } from '../../engine/schema';
import { setTrackAction } from '../../store/action-edits';
import { useScene } from '../../store/scene-store';
import { paramRange } from '../fields/ranges';
import { applyParams, patchParams } from './clip-edits';
import { CheckboxField, Section, SelectField, SliderField, Vec3Field } from './ParamFields';

interface FieldProps {
  field: FieldSpec;
  clip: Clip;
  schema: ReturnType<typeof clipParamsSchema>;
  paths: readonly MotionPath[];
}

function ParamField({ field, clip, schema, paths }: FieldProps) {
  const value = clip.params[field.key];
  const set = (next: unknown) => applyParams(clip.id, { [field.key]: next });
  switch (field.kind) {
    case 'path':
      return (
        <SelectField
          label={field.label}
          value={String(value)}
          options={paths.map((path) => ({ value: path.id, label: path.name || path.id }))}
          onChange={set}
        />
      );
    case 'select':
      return <SelectField label={field.label} value={String(value)} options={field.options} onChange={set} />;
    case 'checkbox':
      return <CheckboxField label={field.label} checked={value === true} onChange={set} />;
    case 'vec3':
      return <Vec3Field label={field.label} unit={field.unit} value={value as Vec3} range={paramRange(schema, field.key)} onCommit={set} />;
    case 'slider':
      return (
        <SliderField
          label={field.label}
          value={value as number}
          range={paramRange(schema, field.key)}
          step={field.step}
          unit={field.unit}
          edit={(doc, next) => patchParams(doc, clip.id, { [field.key]: next })}
        />
      );
  }
}

interface SectionProps {
  track: Track;
  cluster: ResolvedCluster;
  clip: Clip;
  paths: readonly MotionPath[];
}

export function StylizationSection({ track, cluster, clip, paths }: SectionProps) {
  const stylization = track.stylization;
  const effect = effectModule(stylization);
  const action = actionModule(cluster.action);
  const schema = clipParamsSchema(stylization, cluster.action);
  const title = effect.action === cluster.action ? effect.label : `${effect.label} (${action.label})`;
  const help = clipHelp(stylization, cluster.action);
  return (
    <Section title={`${title} parameters`}>
      {effect.actions && (
        // paper §5.2, Figure 8d: the Effect's Action node can be switched; the clips keep their timing.
        <SelectField
          label="Action"
          value={cluster.action}
          options={effect.actions.map((type) => ({ value: type, label: actionModule(type as ActionType).label }))}
          onChange={(type) => useScene.getState().apply((doc) => setTrackAction(doc, track.id, type as ActionType))}
        />
      )}
      {clipFields(stylization, cluster.action)
        .filter((field) => !field.when || field.when(clip.params))
        .map((field) => (
          <ParamField key={field.key} field={field} clip={clip} schema={schema} paths={paths} />
        ))}
      {help && <p className="hint">{help}</p>}
    </Section>
  );
}
