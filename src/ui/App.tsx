import { useEffect } from 'react';
import { useScene } from '../store/scene-store';
import { LoadReport } from './panels/LoadReport';
import { Outliner } from './panels/Outliner';
import { openSceneFile, TopBar } from './panels/TopBar';
import { TabConflict } from './panels/TabConflict';
import { ToastView } from './panels/ToastView';
import { useSessionKeys } from './session/useSessionKeys';
import { Inspector } from './inspector/Inspector';
import { LibraryPanel } from './library/LibraryPanel';
import { Timeline } from './timeline/Timeline';
import { Viewport } from './viewport/Viewport';

export function App() {
  useSessionKeys();
  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (!(event.ctrlKey || event.metaKey) || (event.target as HTMLElement | null)?.closest('input[type="text"], textarea')) return;
      const key = event.key.toLowerCase();
      if (key === 'z' && !event.shiftKey) useScene.getState().undo();
      else if ((key === 'z' && event.shiftKey) || key === 'y') useScene.getState().redo();
      else return;
      event.preventDefault();
    };
    // A scene file dropped anywhere on the window opens it.
    const onDragOver = (event: DragEvent) => event.preventDefault();
    const onDrop = (event: DragEvent) => {
      const file = event.dataTransfer?.files[0];
      if (!file) return;
      event.preventDefault();
      void openSceneFile(file);
    };
    window.addEventListener('keydown', onKey);
    window.addEventListener('dragover', onDragOver);
    window.addEventListener('drop', onDrop);
    return () => {
      window.removeEventListener('keydown', onKey);
      window.removeEventListener('dragover', onDragOver);
      window.removeEventListener('drop', onDrop);
    };
  }, []);

  return (
    <div className="app">
      <TopBar />
      <main className="workspace">
        <LibraryPanel />
        <Viewport />
        <div className="side-column">
          <Outliner />
          <Inspector />
        </div>
      </main>
      <Timeline />
      <LoadReport />
      <ToastView />
      <TabConflict />
    </div>
  );
}
