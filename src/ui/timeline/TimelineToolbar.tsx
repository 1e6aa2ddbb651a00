import { setSceneDuration, MAX_SCENE_SECONDS } from '../../store/scene-edits';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { MAX_ZOOM, MIN_ZOOM, useUi } from '../../store/ui-store';
import {
  copySelectedClips, deleteSelectedClips, duplicateSelectedClips, fitScene, groupSelectedObjects, jumpToStart, pasteClipsAtPlayhead,
  reverseSelectedClips, stepFrames,
} from './commands';
import { zoomTimeline } from './zoom';
import { TimeReadout } from './TimeReadout';
import { useNumberEntry } from '../fields/useNumberEntry';

const SCENE_DURATION_RANGE = { min: 0.1, max: MAX_SCENE_SECONDS };

function DurationField() {
  const duration = useScene((state) => state.doc.settings.duration);
  const { error, inputProps } = useNumberEntry(duration, SCENE_DURATION_RANGE, (seconds) => {
    useScene.getState().apply((doc) => setSceneDuration(doc, seconds), 'change scene duration');
  });
  return (
    <label className="duration-field" title="Scene duration">
      Duration
      <input size={4} aria-label="Scene duration" {...inputProps} />
      s
      {error && <span role="alert" className="field-error">{error}</span>}
    </label>
  );
}

export function TimelineToolbar() {
  const playing = usePlayback((state) => state.playing);
  const loop = usePlayback((state) => state.loop);
  const zoom = useUi((state) => state.zoom);
  const hasClips = useUi((state) => state.selectedClipIds.length > 0);
  const canGroup = useUi((state) => state.selectedObjectIds.length > 1);
  const canPaste = useUi((state) => state.clipboard.length > 0);
  const status = useUi((state) => state.status);
  const showGraph = useUi((state) => state.showGraph);
  return (
    <div className="tl-toolbar" role="toolbar" aria-label="Timeline">
      <button type="button" onClick={jumpToStart} aria-label="Jump to start" title="Jump to start (Home)">|◂</button>
      <button type="button" onClick={() => stepFrames(-1)} aria-label="Previous frame" title="Previous frame (← or ,)">◂</button>
      <button type="button" className="play" onClick={() => usePlayback.getState().toggle()} aria-label={playing ? 'Pause' : 'Play'} title="Play / pause (Space)">
        {playing ? '❚❚' : '▶'}
      </button>
      <button type="button" onClick={() => stepFrames(1)} aria-label="Next frame" title="Next frame (→ or .)">▸</button>
      <button type="button" aria-pressed={loop} aria-label="Loop" title="Loop playback" onClick={() => usePlayback.getState().setLoop(!loop)}>⟲</button>
      <TimeReadout />
      <DurationField />
      <span className="tl-sep" />
      <button type="button" disabled={!hasClips} onClick={reverseSelectedClips} title="Toggle Clip Direction » / «">Reverse</button>
      <button type="button" disabled={!hasClips} onClick={duplicateSelectedClips} title="Duplicate (Ctrl+D)">Duplicate</button>
      <button type="button" disabled={!hasClips} onClick={copySelectedClips} title="Copy (Ctrl+C)">Copy</button>
      <button type="button" disabled={!canPaste} onClick={pasteClipsAtPlayhead} title="Paste at the playhead (Ctrl+V)">Paste</button>
      <button type="button" disabled={!hasClips} onClick={deleteSelectedClips} title="Delete (Del)">Delete</button>
      <button type="button" disabled={!canGroup} onClick={groupSelectedObjects} title="Group the selected objects (shift-click to select several)">Group</button>
      {/* Cut to the room it has: its whole text is the tooltip (and is read out in full). */}
      <span className="tl-status" role="status" aria-live="polite" title={status || undefined}>{status}</span>
      <label className="zoom" title="Zoom (Ctrl + wheel on the timeline)">
        {/* Logarithmic, so each step of the slider zooms by the same factor. */}
        <input
          type="range"
          aria-label="Zoom"
          min={Math.log(MIN_ZOOM)}
          max={Math.log(MAX_ZOOM)}
          step={0.01}
          value={Math.log(zoom)}
          aria-valuetext={`${Math.round(zoom)} pixels per second`}
          onChange={(event) => zoomTimeline(Math.exp(Number(event.currentTarget.value)))}
        />
      </label>
      <button type="button" onClick={fitScene} title="Fit the scene in the timeline (F)">Fit</button>
      <button type="button" aria-pressed={showGraph} onClick={() => useUi.getState().setShowGraph(!showGraph)} title="Show the node graph of the selected object beside the timeline">
        Node graph
      </button>
      <button type="button" aria-label="Keyboard shortcuts" title="Keyboard shortcuts (?)" onClick={() => useUi.getState().setShowShortcuts(true)}>?</button>
    </div>
  );
}
