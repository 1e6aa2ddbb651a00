import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';

/** The scene's objects; clicking one selects it, as clicking it in the viewport does. */
export function Outliner() {
  const objects = useScene((state) => state.doc.objects);
  const selectedIds = useUi((state) => state.selectedObjectIds);
  const showLattice = useUi((state) => state.showLattice);
  return (
    <aside className="outliner" aria-label="Objects">
      <h2>Objects</h2>
      <ul>
        {objects.map((object) => (
          <li key={object.id}>
            <button
              type="button"
              aria-pressed={selectedIds.includes(object.id)}
              onClick={(event) => useUi.getState().selectObject(object.id, event.shiftKey)}
            >
              <span className="swatch" style={{ background: object.color }} />
              {object.name}
              <span className="model">{object.custom?.file ?? object.model}</span>
            </button>
          </li>
        ))}
      </ul>
      <label className="lattice-toggle">
        <input type="checkbox" checked={showLattice} onChange={(event) => useUi.getState().setShowLattice(event.currentTarget.checked)} />
        Show the selected object’s lattice
      </label>
      <p className="selection" data-testid="selection">
        {selectedIds.length ? `Selected: ${selectedIds.map((id) => objects.find((o) => o.id === id)?.name ?? id).join(', ')}` : 'Nothing selected'}
      </p>
    </aside>
  );
}
