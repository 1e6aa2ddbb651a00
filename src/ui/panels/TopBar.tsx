import { useRef } from 'react';
import { downloadScene } from '../../io/files';
import { useScene } from '../../store/scene-store';

export async function openSceneFile(file: File): Promise<void> {
  const { load } = useScene.getState();
  try {
    load(await file.text(), file.name);
  } catch (error) {
    load(null, `${file.name} (${String(error)})`);
  }
}

export function TopBar() {
  const name = useScene((state) => state.doc.name);
  const canUndo = useScene((state) => state.past.length > 0);
  const canRedo = useScene((state) => state.future.length > 0);
  const input = useRef<HTMLInputElement>(null);
  return (
    <header className="top-bar">
      <span className="brand">Sway</span>
      <span className="scene-name" title="Scene name">{name}</span>
      <span className="spacer" />
      <button type="button" onClick={() => useScene.getState().undo()} disabled={!canUndo} title="Undo (Ctrl+Z)">Undo</button>
      <button type="button" onClick={() => useScene.getState().redo()} disabled={!canRedo} title="Redo (Ctrl+Shift+Z)">Redo</button>
      <button type="button" onClick={() => input.current?.click()}>Open…</button>
      <button type="button" onClick={() => downloadScene(useScene.getState().doc)}>Save</button>
      <input
        ref={input}
        type="file"
        accept=".json,application/json"
        aria-label="Open scene file"
        hidden
        onChange={(event) => {
          const file = event.currentTarget.files?.[0];
          event.currentTarget.value = '';
          if (file) void openSceneFile(file);
        }}
      />
    </header>
  );
}
