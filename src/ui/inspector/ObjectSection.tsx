// The selected object: its name (committed on Enter or blur), its colour and its model.
import { useId, useState } from 'react';
import { MAX_COORDINATE, type SceneObject, type Vec3 } from '../../engine/schema';
import { setObjectsCollider, setObjectsHidden, setObjectTransform, type RestPose } from '../../store/object-edits';
import { useUi } from '../../store/ui-store';
import { duplicateSelectedObjects, removeSelectedObjects } from '../timeline/commands';
import { renameObject, setObjectColor } from '../../store/scene-edits';
import { useScene } from '../../store/scene-store';
import { CheckboxField, ColorField, Section, Vec3Field } from './ParamFields';

function NameField({ object }: { object: SceneObject }) {
  const id = useId();
  const [draft, setDraft] = useState<string | null>(null);
  const commit = () => {
    if (draft === null) return;
    // An empty or unchanged name is no edit: the field goes back to the object's name.
    useScene.getState().apply((doc) => renameObject(doc, object.id, draft), 'rename object');
    setDraft(null);
  };
  return (
    <div className="field">
      <label htmlFor={id}>Name</label>
      <input
        id={id}
        type="text"
        maxLength={120}
        value={draft ?? object.name}
        onChange={(event) => setDraft(event.currentTarget.value)}
        onBlur={commit}
        onKeyDown={(event) => {
          if (event.key === 'Enter') commit();
          else if (event.key === 'Escape') setDraft(null);
        }}
      />
    </div>
  );
}

const POSITION_RANGE = { min: -MAX_COORDINATE, max: MAX_COORDINATE };
const SCALE_RANGE = { min: 0.001, max: 1000 };

/** The rest pose: where the object stands before any clip moves it; the viewport's gizmo sets it too. */
function PlacementSection({ object }: { object: SceneObject }) {
  const set = (key: keyof RestPose, label: string) => (axis: number, component: number) =>
    useScene.getState().apply((doc) => {
      const current = doc.objects.find((o) => o.id === object.id);
      if (!current) return doc;
      const value = [...current[key]] as Vec3;
      value[axis] = component;
      return setObjectTransform(doc, object.id, { [key]: value });
    }, label);
  return (
    <Section title="Placement">
      <Vec3Field label="Position" value={object.position} range={POSITION_RANGE} onCommitAxis={set('position', 'move object')} />
      <Vec3Field label="Rotation" unit="°" value={object.rotation} range={POSITION_RANGE} onCommitAxis={set('rotation', 'rotate object')} />
      <Vec3Field label="Scale" unit="×" value={object.scale} range={SCALE_RANGE} onCommitAxis={set('scale', 'scale object')} />
      <p className="hint">Where it stands before any clip; a Motion Path clip places it on its path instead.</p>
    </Section>
  );
}

export function ObjectSection({ object }: { object: SceneObject }) {
  return (
    <>
      <h2 className="inspector-heading">{object.name}</h2>
      <Section title="Object">
        <NameField object={object} />
        <ColorField label="Colour" value={object.color} edit={(doc, color) => setObjectColor(doc, object.id, color)} />
        <div className="field">
          <span className="field-label">Model</span>
          <span className="model-name">{object.custom?.file ?? object.model}</span>
        </div>
        <CheckboxField
          label="Hidden"
          checked={object.hidden}
          onChange={(hidden) => useScene.getState().apply((doc) => setObjectsHidden(doc, [object.id], hidden), hidden ? 'hide object' : 'show object')}
        />
        <CheckboxField
          label="Collider"
          checked={object.collider}
          onChange={(collider) => useScene.getState().apply((doc) => setObjectsCollider(doc, [object.id], collider), collider ? 'make collider' : 'make not a collider')}
        />
        <p className="hint">A collider gets event markers on the timeline where it touches another collider.</p>
        <div className="object-actions">
          <button type="button" onClick={() => { useUi.getState().selectObject(object.id); duplicateSelectedObjects(); }} title="Duplicate, with its clips (Ctrl+D)">Duplicate</button>
          <button type="button" onClick={() => { useUi.getState().selectObject(object.id); removeSelectedObjects(); }} title="Remove, with its tracks (Delete)">Remove</button>
        </div>
      </Section>
      <PlacementSection object={object} />
    </>
  );
}
