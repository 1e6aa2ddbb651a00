import { Suspense, lazy, useEffect } from 'react';
import { redoStep, undoStep } from './history-commands';
import { LoadReport } from './panels/LoadReport';
import { Outliner } from './panels/Outliner';
import { openSceneFile, saveScene, TopBar } from './panels/TopBar';
import { TabConflict } from './panels/TabConflict';
import { StorageNotices } from './panels/StorageNotices';
import { PanelBoundary } from './PanelBoundary';
import { ShortcutsPanel } from './panels/ShortcutsPanel';
import { ToastView } from './panels/ToastView';
import { useSessionKeys } from './session/useSessionKeys';
import { Inspector } from './inspector/Inspector';
import { LibraryPanel } from './library/LibraryPanel';
import { Timeline } from './timeline/Timeline';
import { TimelineToolbar } from './timeline/TimelineToolbar';
import { PaneSplitter } from './panels/PaneSplitter';
import { useUi } from '../store/ui-store';
import { watchSceneEnd } from './timeline/scene-end';
import { watchContacts } from './collision/contact-sweeps';
import { Viewport } from './viewport/Viewport';

// The node graph (React Flow and the curve editor) loads the first time it is opened (issue 25).
const GraphPanel = lazy(() => import('./graph/GraphPanel').then((module) => ({ default: module.GraphPanel })));

export function App() {
  useSessionKeys();
  const showGraph = useUi((state) => state.showGraph);
  const timelineHeight = useUi((state) => state.timelineHeight);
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
    // The timeline's height is the user's (PaneSplitter), within what the window leaves the viewport.
    <div className="app" style={timelineHeight === null ? undefined : { gridTemplateRows: `auto minmax(200px, 1fr) min(${timelineHeight}px, calc(100vh - 240px))` }}>
      <PanelBoundary name="top bar"><TopBar /></PanelBoundary>
      <main className="workspace">
        <PanelBoundary name="library"><LibraryPanel /></PanelBoundary>
        <PanelBoundary name="viewport"><Viewport /></PanelBoundary>
        <div className="side-column">
          <PanelBoundary name="objects panel"><Outliner /></PanelBoundary>
          <PanelBoundary name="inspector"><Inspector /></PanelBoundary>
        </div>
      </main>
      <section className={`bottom-pane${showGraph ? ' with-graph' : ''}`} aria-label="Animation editor">
        <PaneSplitter />
        {/* Across the timeline and the node graph, so that it keeps to one row with the graph open. */}
        <PanelBoundary name="timeline toolbar"><TimelineToolbar /></PanelBoundary>
        <PanelBoundary name="timeline"><Timeline /></PanelBoundary>
        {showGraph && (
          <PanelBoundary name="node graph">
            <Suspense fallback={<div className="graph-loading" role="status">Loading the node graph…</div>}>
              <GraphPanel />
            </Suspense>
          </PanelBoundary>
        )}
      </section>
      <PanelBoundary name="messages">
        <StorageNotices />
        <LoadReport />
        <ToastView />
        <TabConflict />
        <ShortcutsPanel />
      </PanelBoundary>
    </div>
  );
}
