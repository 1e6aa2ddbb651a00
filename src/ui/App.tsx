import { useEffect } from 'react';
import { redoStep, undoStep } from './history-commands';
import { LoadReport } from './panels/LoadReport';
import { Outliner } from './panels/Outliner';
import { openSceneFile, saveScene, TopBar } from './panels/TopBar';
import { TabConflict } from './panels/TabConflict';
import { ShortcutsPanel } from './panels/ShortcutsPanel';
import { ToastView } from './panels/ToastView';
import { useSessionKeys } from './session/useSessionKeys';
import { Inspector } from './inspector/Inspector';
import { LibraryPanel } from './library/LibraryPanel';
import { Timeline } from './timeline/Timeline';
import { GraphPanel } from './graph/GraphPanel';
import { useUi } from '../store/ui-store';
import { watchSceneEnd } from './timeline/scene-end';
import { watchContacts } from './collision/contact-sweeps';
import { Viewport } from './viewport/Viewport';

export function App() {
  useSessionKeys();
  const showGraph = useUi((state) => state.showGraph);
  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (!(event.ctrlKey || event.metaKey) || (event.target as HTMLElement | null)?.closest('input[type="text"], textarea')) return;
      const key = event.key.toLowerCase();
      if (key === 'z' && !event.shiftKey) undoStep();
      else if ((key === 'z' && event.shiftKey) || key === 'y') redoStep();
      else if (key === 's' && !event.shiftKey) saveScene();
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
    const stopWatching = watchSceneEnd();
    const stopContacts = watchContacts();
    window.addEventListener('keydown', onKey);
    window.addEventListener('dragover', onDragOver);
    window.addEventListener('drop', onDrop);
    return () => {
      stopWatching();
      stopContacts();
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
      <div className={`bottom-pane${showGraph ? ' with-graph' : ''}`}>
        <Timeline />
        {showGraph && <GraphPanel />}
      </div>
      <LoadReport />
      <ToastView />
      <TabConflict />
      <ShortcutsPanel />
    </div>
  );
}
