import { useRef } from 'react';
import { downloadScene } from '../../io/files';
import { MAX_DOCUMENT_BYTES } from '../../io/restore';
import { useScene } from '../../store/scene-store';
import { copyLink, startNewSceneRecord } from '../session/session';
import { addModelFile, isModelFile } from './add-model';
import { SceneMenu } from './SceneMenu';

export async function openSceneFile(file: File): Promise<void> {
  if (isModelFile(file)) {
    await addModelFile(file);
    return;
  }
  const refuse = (error: string) => useScene.setState({ loadReport: { source: file.name, errors: [error], warnings: [] } });
  // Refuse a huge file before reading it into memory.
  if (file.size > MAX_DOCUMENT_BYTES) {
    return refuse(`(file): is ${(file.size / 1048576).toFixed(1)} MB, more than the ${MAX_DOCUMENT_BYTES / 1048576} MB a scene may be`);
  }
  let text: string;
  try {
    text = await file.text();
  } catch (error) {
    return refuse(`(file): could not be read (${String(error)})`);
  }
  // An opened file starts a scene of its own in the autosave; the one it replaces stays in Recent.
  if (useScene.getState().load(text, file.name)) startNewSceneRecord();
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
      <button type="button" onClick={() => void copyLink()} title="Copy a link that holds the whole scene (Ctrl+Shift+C)">Copy link</button>
      <SceneMenu />
      <button type="button" onClick={() => input.current?.click()}>Open…</button>
      <button type="button" onClick={() => downloadScene(useScene.getState().doc)}>Save</button>
      <input
        ref={input}
        type="file"
        accept=".json,application/json,.glb,.gltf"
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
