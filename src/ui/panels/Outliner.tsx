import { useRef, useState } from 'react';
import { presetInfo } from '../../engine/presets';
import type { SceneDoc } from '../../engine/schema';
import { findClip } from '../../store/edits';
import { addObject, ADDABLE_MODELS, setObjectsHidden } from '../../store/object-edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { targetName } from '../timeline/rows';
import { useDismiss } from '../useDismiss';
import { ModelFileInput } from './ModelFileInput';

export function addBundledObject(model: string): void {
  let objectId: string | null = null;
  const label = ADDABLE_MODELS.find((m) => m.model === model)?.label.toLowerCase() ?? model;
  useScene.getState().apply((doc) => {
    const result = addObject(doc, model);
    objectId = result.objectId;
    return result.doc;
  }, `add ${label}`);
  if (objectId) useUi.getState().selectObject(objectId);
  else useUi.getState().setStatus('The scene already has as many objects as it may.');
}

/** The Add menu: the bundled models and primitives, or a model file of your own. */
function AddMenu() {
  // Fixed where the button is, so the Objects panel's scrolling does not clip it.
  const [open, setOpen] = useState<{ right: number; top: number } | null>(null);
  const root = useRef<HTMLDivElement>(null);
  const fileInput = useRef<HTMLInputElement>(null);
  useDismiss(open !== null, root, () => setOpen(null));
  return (
    <div className="add-object" ref={root}>
      <button
        type="button"
        aria-haspopup="menu"
        aria-expanded={open !== null}
        title="Add an object to the scene"
        onClick={(event) => {
          const rect = event.currentTarget.getBoundingClientRect();
          setOpen(open ? null : { right: window.innerWidth - rect.right, top: rect.bottom + 4 });
        }}
      >
        Add ▾
      </button>
      {open && (
        <div className="menu" role="menu" aria-label="Add object" style={open}>
          {ADDABLE_MODELS.map(({ model, label, color }) => (
            <button key={model} type="button" role="menuitem" onClick={() => { setOpen(null); addBundledObject(model); }}>
              <span className="swatch" style={{ background: color }} /> {label}
            </button>
          ))}
          <button type="button" role="menuitem" onClick={() => { setOpen(null); fileInput.current?.click(); }}>Your own model (.glb, .gltf)…</button>
        </div>
      )}
      <ModelFileInput ref={fileInput} label="Add your own model file" />
    </div>
  );
}

/** What is selected, in words: objects, a group, or the clips and whose they are. */
function selectionText(doc: SceneDoc, objectIds: readonly string[], clipIds: readonly string[], groupId: string | null): string {
  let text = 'Nothing selected';
  const clips = clipIds.map((id) => findClip(doc, id)).filter((c) => c !== null);
  if (clips.length === 1) {
    const { track } = clips[0]!;
    text = `Selected: ${presetInfo(track.stylization).label} clip of ${targetName(doc, track.target)}`;
  } else if (clips.length > 1) {
    const owners = [...new Set(clips.map(({ track }) => targetName(doc, track.target)))];
    text = `Selected: ${clips.length} clips of ${owners.join(', ')}`;
  } else if (groupId && doc.groups.some((g) => g.id === groupId)) {
    text = `Selected: group ${targetName(doc, { kind: 'group', id: groupId })}`;
  } else if (objectIds.length) {
    text = `Selected: ${objectIds.map((id) => doc.objects.find((o) => o.id === id)?.name ?? id).join(', ')}`;
  }
  return text;
}

function SelectionText() {
  const objectIds = useUi((state) => state.selectedObjectIds);
  const clipIds = useUi((state) => state.selectedClipIds);
  const groupId = useUi((state) => state.selectedGroupId);
  const text = useScene((state) => selectionText(state.doc, objectIds, clipIds, groupId));
  return <p className="selection" data-testid="selection">{text}</p>;
}

/** The scene's objects; clicking one selects it, as clicking it in the viewport does. */
export function Outliner() {
  const objects = useScene((state) => state.doc.objects);
  const selectedIds = useUi((state) => state.selectedObjectIds);
  const showLattice = useUi((state) => state.showLattice);
  return (
    <aside className="outliner" aria-label="Objects">
      <div className="outliner-head">
        <h2>Objects</h2>
        <AddMenu />
      </div>
      <ul>
        {objects.map((object) => (
          <li key={object.id} className={object.hidden ? 'hidden-object' : undefined}>
            <button
              type="button"
              aria-pressed={selectedIds.includes(object.id)}
              onClick={(event) => useUi.getState().selectObject(object.id, event.shiftKey)}
            >
              <span className="swatch" style={{ background: object.color }} />
              {object.name}
              <span className="model">{object.custom?.file ?? object.model}</span>
            </button>
            <button
              type="button"
              className="eye"
              aria-pressed={object.hidden}
              aria-label={`${object.hidden ? 'Show' : 'Hide'} ${object.name}`}
              title={object.hidden ? 'Hidden: click to show (H)' : 'Hide (H)'}
              onClick={() => useScene.getState().apply((doc) => setObjectsHidden(doc, [object.id], !object.hidden), `${object.hidden ? 'show' : 'hide'} ${object.name}`)}
            >
              {object.hidden ? '◌' : '●'}
            </button>
          </li>
        ))}
      </ul>
      <label className="lattice-toggle">
        <input type="checkbox" checked={showLattice} onChange={(event) => useUi.getState().setShowLattice(event.currentTarget.checked)} />
        Show the selected object’s lattice
      </label>
      <SelectionText />
    </aside>
  );
}
