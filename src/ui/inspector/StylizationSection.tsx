// paper §4.2: the parameters of the selected clips' stylization, as their cluster's Action and
// Effect modules declare them (registry/types.ts FieldSpec). Nothing here knows a stylization:
// every field kind edits every clip being edited, showing "—" where they differ.
import type { ResolvedCluster } from '../../engine/cluster';
import { actionModule, clipFields, clipHelp, clipParamsSchema, effectModule, type ActionType } from '../../engine/registry';
import type { FieldSpec } from '../../engine/registry/types';
import type { Clip, MotionPath, Track, Vec3 } from '../../engine/schema';
import { setTrackAction } from '../../store/action-edits';
import { isMixed } from '../../store/multi-clip-edits';
import { useScene } from '../../store/scene-store';
import { paramRange } from '../fields/ranges';
import { applyParam, setClipsParam } from './clip-edits';
import { CheckboxField, ColorField, Section, SelectField, SliderField, Vec3Field } from './ParamFields';

interface FieldProps {
  field: FieldSpec;
  /** The clips being edited, the active one first: it gives the values shown. */
  clips: readonly Clip[];
  schema: ReturnType<typeof clipParamsSchema>;
  paths: readonly MotionPath[];
}

function ParamField({ field, clips, schema, paths }: FieldProps) {
  const ids = clips.map((c) => c.id);
  const values = clips.map((c) => c.params[field.key]);
  const value = values[0];
  const mixed = isMixed(values);
  const set = (next: unknown) => applyParam(ids, field.key, field.label, next);
  switch (field.kind) {
    case 'path':
      return (
        <SelectField
          label={field.label}
          value={String(value)}
          mixed={mixed}
          options={paths.map((path) => ({ value: path.id, label: path.name || path.id }))}
          onChange={set}
        />
      );
    case 'select':
      return <SelectField label={field.label} value={String(value)} mixed={mixed} options={field.options} onChange={set} />;
    case 'checkbox':
      return <CheckboxField label={field.label} checked={value === true} mixed={mixed} onChange={set} />;
    case 'color':
      return <ColorField label={field.label} value={String(value)} mixed={mixed} edit={(doc, next) => setClipsParam(doc, ids, field.key, next)} />;
    case 'vec3': {
      const axisMixed = [0, 1, 2].map((axis) => isMixed(values.map((v) => (v as Vec3)[axis]))) as [boolean, boolean, boolean];
      return (
        <Vec3Field
          label={field.label}
          unit={field.unit}
          value={value as Vec3}
          mixed={axisMixed}
          range={paramRange(schema, field.key)}
          onCommitAxis={(axis, component) =>
            applyParam(ids, field.key, field.label, (old: unknown) => {
              const next = [...(old as Vec3)] as Vec3;
              next[axis] = component;
              return next;
            })
          }
        />
      );
    }
    case 'slider':
      return (
        <SliderField
          label={field.label}
          value={value as number}
          mixed={mixed}
          range={paramRange(schema, field.key)}
          step={field.step}
          unit={field.unit}
          stepLabel={`change ${field.label}${ids.length > 1 ? ` of ${ids.length} clips` : ''}`}
          edit={(doc, next) => setClipsParam(doc, ids, field.key, next)}
        />
      );
  }
}

interface Props {
  /** The active clip's track (the Action switch applies to it). */
  track: Track;
  cluster: Pick<ResolvedCluster, 'action'>;
  /** The clips being edited, the active one first. */
  clips: readonly Clip[];
  paths: readonly MotionPath[];
}

export function StylizationSection({ track, cluster, clips, paths }: Props) {
  const stylization = track.stylization;
  const effect = effectModule(stylization);
  const action = actionModule(cluster.action);
  const schema = clipParamsSchema(stylization, cluster.action);
  const title = effect.action === cluster.action ? effect.label : `${effect.label} (${action.label})`;
  const help = clipHelp(stylization, cluster.action);
  const active = clips[0]!;
  return (
    <Section title={`${title} parameters`}>
      {effect.actions && (
        // paper §5.2, Figure 8d: the Effect's Action node can be switched; the clips keep their timing.
        <SelectField
          label="Action"
          value={cluster.action}
          options={effect.actions.map((type) => ({ value: type, label: actionModule(type as ActionType).label }))}
          onChange={(type) => useScene.getState().apply((doc) => setTrackAction(doc, track.id, type as ActionType), 'change Action')}
        />
      )}
      {clipFields(stylization, cluster.action)
        .filter((field) => !field.when || field.when(active.params))
        .map((field) => (
          <ParamField key={field.key} field={field} clips={clips} schema={schema} paths={paths} />
        ))}
      {help && <p className="hint">{help}</p>}
    </Section>
  );
}
