// paper §4.1 "Motion path": the selected Motion Path clip's path — make a new one (freeform or one
// of the 8 parametric shapes), its shape's parameters, position and orientation (reshaping live),
// Smoothness and Closed, moving the whole path, and the vertex selected in the viewport.
import { useState } from 'react';
import type { z } from 'zod/mini';
import { SHAPE_KINDS, SHAPES, shapeSchema, type PathShape } from '../../engine/path-shapes';
import type { Clip, MotionPath, SceneDoc, Vec3 } from '../../engine/schema';
import {
  createPathForClip, deleteVertex, isCorner, moveVertex, setPathProps, setShapeParams, setVertexCorner, translatePath, type PathKind,
} from '../../store/path-edits';
import { useScene } from '../../store/scene-store';
import { useUi, type WorkingPlane } from '../../store/ui-store';
import { rangeOf, type Range } from '../fields/ranges';
import { CheckboxField, Section, SelectField, SliderField, Vec3Field } from './ParamFields';

const KIND_OPTIONS: { value: PathKind; label: string }[] = [
  { value: 'freeform', label: 'Freeform' },
  ...SHAPE_KINDS.map((kind) => ({ value: kind, label: SHAPES[kind].label })),
];
const PLANE_OPTIONS: { value: WorkingPlane; label: string }[] = [
  { value: 'xz', label: 'Ground (XZ)' },
  { value: 'xy', label: 'Front (XY)' },
  { value: 'yz', label: 'Side (YZ)' },
];
const SMOOTHNESS: Range = { min: 0, max: 1 };
const COORDINATES: Range = rangeOf(shapeSchema.def.options[0].shape.position);
const ANGLES: Range = rangeOf(shapeSchema.def.options[0].shape.rotation);

function shapeFieldRange(shape: PathShape, key: string, max?: number): Range {
  const option = shapeSchema.def.options.find((o) => o.shape.kind.def.values[0] === shape.kind)!;
  const range = rangeOf((option.shape as Record<string, z.ZodMiniType>)[key]!);
  return { min: range.min, max: Math.min(range.max, max ?? Infinity) };
}

const apply = (edit: (doc: SceneDoc) => SceneDoc, label: string) => useScene.getState().apply(edit, label);

function centroid(points: readonly Vec3[]): Vec3 {
  const sum: Vec3 = [0, 0, 0];
  for (const p of points) for (let a = 0; a < 3; a++) sum[a]! += p[a]!;
  return sum.map((c) => c / points.length) as Vec3;
}

function ShapeFields({ path, shape }: { path: MotionPath; shape: PathShape }) {
  const values = shape as unknown as Record<string, number>;
  return (
    <>
      {SHAPES[shape.kind].fields.map((field) => (
        <SliderField
          key={field.key}
          label={field.label}
          value={values[field.key]!}
          range={shapeFieldRange(shape, field.key, field.max)}
          step={field.step}
          unit={field.unit}
          edit={(doc, value) => setShapeParams(doc, path.id, { [field.key]: value })}
        />
      ))}
      <Vec3Field label="Path Position" value={shape.position} range={COORDINATES} onCommit={(position) => apply((doc) => setShapeParams(doc, path.id, { position }), 'change Path Position')} />
      <Vec3Field label="Path Rotation" unit="°" value={shape.rotation} range={ANGLES} onCommit={(rotation) => apply((doc) => setShapeParams(doc, path.id, { rotation }), 'change Path Rotation')} />
    </>
  );
}

function VertexFields({ path }: { path: MotionPath }) {
  const selected = useUi((state) => state.selectedVertex);
  const index = selected?.pathId === path.id && selected.index < path.points.length ? selected.index : null;
  if (index === null) return null;
  return (
    <>
      <Vec3Field
        label={`Vertex ${index + 1} of ${path.points.length}`}
        value={path.points[index]!}
        range={COORDINATES}
        onCommit={(point) => apply((doc) => moveVertex(doc, path.id, index, point), 'move path vertex')}
      />
      <CheckboxField
        label="Corner"
        checked={isCorner(path, index)}
        onChange={(corner) => apply((doc) => setVertexCorner(doc, path.id, index, corner), corner ? 'make vertex a corner' : 'make vertex smooth')}
      />
      <button
        type="button"
        disabled={path.points.length <= 2}
        onClick={() => {
          apply((doc) => deleteVertex(doc, path.id, index), 'delete path vertex');
          useUi.getState().selectVertex(null);
        }}
      >
        Delete vertex
      </button>
    </>
  );
}

export function PathSection({ clip, paths }: { clip: Clip; paths: readonly MotionPath[] }) {
  const [kind, setKind] = useState<PathKind>('freeform');
  const workingPlane = useUi((state) => state.workingPlane);
  const path = paths.find((p) => p.id === clip.params.pathId);
  return (
    <Section title="Motion path">
      <SelectField<PathKind> label="New Path Shape" value={kind} options={KIND_OPTIONS} onChange={setKind} />
      <button type="button" onClick={() => apply((doc) => createPathForClip(doc, clip.id, kind), 'create path')}>
        Create path
      </button>
      {path && (
        <>
          <p className="hint" data-testid="path-shape">
            {path.name}: {path.shape ? SHAPES[path.shape.kind].label : 'Freeform'}, {path.points.length} vertices
          </p>
          {path.shape ? (
            <ShapeFields path={path} shape={path.shape} />
          ) : (
            <Vec3Field
              label="Path Position"
              value={centroid(path.points)}
              range={COORDINATES}
              onCommit={(next) => {
                const at = centroid(path.points);
                apply((doc) => translatePath(doc, path.id, [next[0] - at[0], next[1] - at[1], next[2] - at[2]]), 'move path');
              }}
            />
          )}
          <SliderField label="Smoothness" value={path.smoothness} range={SMOOTHNESS} step={0.05} edit={(doc, smoothness) => setPathProps(doc, path.id, { smoothness })} />
          <CheckboxField label="Closed" checked={path.closed} onChange={(closed) => apply((doc) => setPathProps(doc, path.id, { closed }), 'change Closed')} />
          <SelectField<WorkingPlane> label="Working Plane" value={workingPlane} options={PLANE_OPTIONS} onChange={(plane) => useUi.getState().setWorkingPlane(plane)} />
          <VertexFields path={path} />
          <p className="hint">
            In the viewport: drag a handle to move a vertex on the working plane, drag the line to move the path, click the line to add a
            vertex, shift-click to add one after the selected vertex, Delete to remove it, double-click a vertex (or press C) to make it a
            corner (sharp, like a bounce&apos;s contact) or smooth.
          </p>
        </>
      )}
    </Section>
  );
}
