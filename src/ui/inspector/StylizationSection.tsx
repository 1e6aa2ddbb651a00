// paper §4.2.2: each basic manipulation's parameters, grouped and named as the paper presents them.
import { AXES, CENTERS, type Axis, type BendParams, type Center, type Clip, type MotionPath, type MotionPathParams, type RotateParams, type ScaleParams, type Stylization } from '../../engine/schema';
import { presetInfo } from '../../engine/presets';
import { applyParams, patchParams } from './clip-edits';
import { CheckboxField, Section, SelectField, SliderField, Vec3Field, type Option } from './ParamFields';
import { paramRange } from '../fields/ranges';

const CENTER_LABELS: Record<Center, string> = { topCenter: 'Top Center', center: 'Center', bottomCenter: 'Bottom Center', freeform: 'Freeform' };
const CENTER_OPTIONS: readonly Option<Center>[] = CENTERS.map((value) => ({ value, label: CENTER_LABELS[value] }));
const AXIS_OPTIONS: readonly Option<Axis>[] = AXES.map((value) => ({ value, label: value.replace('-', '−') }));
const BEND_DIRECTION_OPTIONS: readonly Option<Axis | 'freeform'>[] = [...AXIS_OPTIONS, { value: 'freeform', label: 'Freeform' }];

function MotionPathFields({ clipId, p, paths }: { clipId: string; p: MotionPathParams; paths: readonly MotionPath[] }) {
  const range = (key: string) => paramRange('motionPath', key);
  return (
    <>
      <SelectField
        label="Path"
        value={p.pathId}
        options={paths.map((path) => ({ value: path.id, label: path.name || path.id }))}
        onChange={(pathId) => applyParams(clipId, { pathId })}
      />
      <Vec3Field label="Path Offset" value={p.pathOffset} range={range('pathOffset')} onCommit={(pathOffset) => applyParams(clipId, { pathOffset })} />
      <CheckboxField label="Is Rotate To Path" checked={p.rotateToPath} onChange={(rotateToPath) => applyParams(clipId, { rotateToPath })} />
      {p.rotateToPath && (
        <SelectField label="Align Axis" value={p.alignAxis} options={AXIS_OPTIONS} onChange={(alignAxis) => applyParams(clipId, { alignAxis })} />
      )}
    </>
  );
}

function ScaleFields({ clipId, p }: { clipId: string; p: ScaleParams }) {
  const range = (key: string) => paramRange('scale', key);
  return (
    <>
      <Vec3Field label="Start Scale" unit="×" value={p.startScale} range={range('startScale')} onCommit={(startScale) => applyParams(clipId, { startScale })} />
      <Vec3Field label="End Scale" unit="×" value={p.endScale} range={range('endScale')} onCommit={(endScale) => applyParams(clipId, { endScale })} />
      <SelectField label="Scale Center" value={p.scaleCenter} options={CENTER_OPTIONS} onChange={(scaleCenter) => applyParams(clipId, { scaleCenter })} />
      {p.scaleCenter === 'freeform' && (
        <Vec3Field
          label="Center Point"
          value={p.scaleCenterPoint}
          range={range('scaleCenterPoint')}
          onCommit={(scaleCenterPoint) => applyParams(clipId, { scaleCenterPoint })}
        />
      )}
    </>
  );
}

function RotateFields({ clipId, p }: { clipId: string; p: RotateParams }) {
  const range = (key: string) => paramRange('rotate', key);
  return (
    <>
      <Vec3Field label="Start Rotation" unit="°" value={p.startRotation} range={range('startRotation')} onCommit={(startRotation) => applyParams(clipId, { startRotation })} />
      <Vec3Field label="End Rotation" unit="°" value={p.endRotation} range={range('endRotation')} onCommit={(endRotation) => applyParams(clipId, { endRotation })} />
    </>
  );
}

function BendFields({ clipId, p }: { clipId: string; p: BendParams }) {
  const range = (key: string) => paramRange('bend', key);
  return (
    <>
      <SelectField label="Bend Center" value={p.bendCenter} options={CENTER_OPTIONS} onChange={(bendCenter) => applyParams(clipId, { bendCenter })} />
      {p.bendCenter === 'freeform' && (
        <Vec3Field
          label="Center Point"
          value={p.bendCenterPoint}
          range={range('bendCenterPoint')}
          onCommit={(bendCenterPoint) => applyParams(clipId, { bendCenterPoint })}
        />
      )}
      <SelectField
        label="Bend Direction"
        value={p.bendDirection}
        options={BEND_DIRECTION_OPTIONS}
        onChange={(bendDirection) => applyParams(clipId, { bendDirection })}
      />
      {p.bendDirection === 'freeform' && (
        <Vec3Field
          label="Direction Vector"
          value={p.bendDirectionVector}
          range={range('bendDirectionVector')}
          onCommit={(bendDirectionVector) => applyParams(clipId, { bendDirectionVector })}
        />
      )}
      <SliderField
        label="Bend Factor"
        value={p.bendFactor}
        range={range('bendFactor')}
        step={0.01}
        unit="×"
        edit={(doc, bendFactor) => patchParams(doc, clipId, { bendFactor })}
      />
    </>
  );
}

export function StylizationSection({ stylization, clip, paths }: { stylization: Stylization; clip: Clip; paths: readonly MotionPath[] }) {
  return (
    <Section title={`${presetInfo(stylization).label} parameters`}>
      {stylization === 'motionPath' && <MotionPathFields clipId={clip.id} p={clip.params as MotionPathParams} paths={paths} />}
      {stylization === 'scale' && <ScaleFields clipId={clip.id} p={clip.params as ScaleParams} />}
      {stylization === 'rotate' && <RotateFields clipId={clip.id} p={clip.params as RotateParams} />}
      {stylization === 'bend' && <BendFields clipId={clip.id} p={clip.params as BendParams} />}
    </Section>
  );
}
