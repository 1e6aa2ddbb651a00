// The selected object: its name (committed on Enter or blur), its colour and its model.
import { useId, useRef, useState } from 'react';
import type { SceneObject } from '../../engine/schema';
import { renameObject, setObjectColor } from '../../store/scene-edits';
import { useScene } from '../../store/scene-store';
import { Section } from './ParamFields';

function NameField({ object }: { object: SceneObject }) {
  const id = useId();
  const [draft, setDraft] = useState<string | null>(null);
  const commit = () => {
    if (draft === null) return;
    // An empty or unchanged name is no edit: the field goes back to the object's name.
    useScene.getState().apply((doc) => renameObject(doc, object.id, draft));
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

/** The native picker sends input while it is open and change when it closes: one undo step. */
function ColourField({ object }: { object: SceneObject }) {
  const id = useId();
  const picking = useRef(false);
  const finish = () => {
    if (!picking.current) return;
    picking.current = false;
    useScene.getState().commitGesture();
  };
  return (
    <div className="field">
      <label htmlFor={id}>Colour</label>
      <span className="entry">
        <input
          id={id}
          type="color"
          value={object.color}
          onChange={(event) => {
            const color = event.currentTarget.value;
            const store = useScene.getState();
            if (!picking.current) {
              picking.current = true;
              store.beginGesture();
            }
            store.preview((doc) => setObjectColor(doc, object.id, color));
          }}
          ref={(input) => {
            // React's onChange is the input event; the native change event ends the pick.
            input?.addEventListener('change', finish);
            return () => input?.removeEventListener('change', finish);
          }}
          onBlur={finish}
        />
        <code className="colour-value">{object.color}</code>
      </span>
    </div>
  );
}

export function ObjectSection({ object }: { object: SceneObject }) {
  return (
    <>
      <h2 className="inspector-heading">{object.name}</h2>
      <Section title="Object">
        <NameField object={object} />
        <ColourField object={object} />
        <div className="field">
          <span className="field-label">Model</span>
          <span className="model-name">{object.model}</span>
        </div>
      </Section>
    </>
  );
}
