import { useRef, useState } from 'react';
import { renameScene } from '../../store/scene-edits';
import { downloadScene } from '../../io/files';
import { parseSceneOffThread } from '../../io/parse-off-thread';
import { MAX_DOCUMENT_BYTES } from '../../io/restore';
import { useScene } from '../../store/scene-store';
import { copyLink } from '../session/session';
import { addModelFile, isModelFile } from './add-model';
import { SceneMenu } from './SceneMenu';
import { ExportMenu } from '../export/ExportMenu';
import { redoStep, undoStep } from '../history-commands';
import { useToast } from './toast';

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
  const result = await parseSceneOffThread(text);
  // An opened file is a scene of its own (a record of its own); the one it replaces stays in Recent.
  useScene.getState().loadResult(result, file.name);
}

export function saveScene(): void {
  const name = downloadScene(useScene.getState().doc);
  useToast.getState().show(`Saved ${name}`);
}

/** The scene's name, edited in place: Enter or leaving the field renames, Escape goes back. */
function SceneName() {
  const name = useScene((state) => state.doc.name);
  const [draft, setDraft] = useState<string | null>(null);
  const commit = () => {
    if (draft === null) return;
    useScene.getState().apply((doc) => renameScene(doc, draft), 'rename scene');
    setDraft(null);
  };
  return (
    <input
      className="scene-name"
      aria-label="Scene name"
      title="Scene name: click to rename"
      maxLength={120}
      size={Math.min(48, Math.max(8, (draft ?? name).length + 1))}
      value={draft ?? name}
      onChange={(event) => setDraft(event.currentTarget.value)}
      onBlur={commit}
      onKeyDown={(event) => {
        if (event.key === 'Enter') event.currentTarget.blur();
        else if (event.key === 'Escape') {
          setDraft(null);
          // Blur after React has put the name back, so the blur commits nothing.
          const input = event.currentTarget;
          requestAnimationFrame(() => input.blur());
        }
      }}
    />
  );
}

export function TopBar() {
  const canUndo = useScene((state) => state.past.length > 0);
  const canRedo = useScene((state) => state.future.length > 0);
  const input = useRef<HTMLInputElement>(null);
  return (
    <header className="top-bar">
      <h1 className="brand">Sway</h1>
      <SceneName />
      <span className="spacer" />
      <button type="button" onClick={undoStep} disabled={!canUndo} title="Undo (Ctrl+Z)">Undo</button>
      <button type="button" onClick={redoStep} disabled={!canRedo} title="Redo (Ctrl+Shift+Z)">Redo</button>
      <button type="button" onClick={() => void copyLink()} title="Copy a link that holds the whole scene (Ctrl+Shift+C)">Copy link</button>
      <SceneMenu />
      <button type="button" onClick={() => input.current?.click()}>Open…</button>
      <button type="button" onClick={saveScene} title="Save the scene as a file">Save</button>
      <ExportMenu />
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
