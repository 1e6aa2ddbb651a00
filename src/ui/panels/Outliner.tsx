import { useScene } from '../../store/scene-store';

/** The scene's objects; clicking one selects it, as clicking it in the viewport does. */
export function Outliner() {
  const objects = useScene((state) => state.doc.objects);
  const selectedId = useScene((state) => state.selectedObjectId);
  return (
    <aside className="outliner" aria-label="Objects">
      <h2>Objects</h2>
      <ul>
        {objects.map((object) => (
          <li key={object.id}>
            <button
              type="button"
              aria-pressed={object.id === selectedId}
              onClick={() => useScene.getState().select(object.id)}
            >
              <span className="swatch" style={{ background: object.color }} />
              {object.name}
              <span className="model">{object.model}</span>
            </button>
          </li>
        ))}
      </ul>
      <p className="selection" data-testid="selection">
        {selectedId ? `Selected: ${objects.find((o) => o.id === selectedId)?.name ?? selectedId}` : 'Nothing selected'}
      </p>
    </aside>
  );
}
