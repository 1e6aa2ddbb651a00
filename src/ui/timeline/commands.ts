// Timeline commands shared by the toolbar buttons and the keyboard shortcuts.
import { copyClips, deleteClips, duplicateClips, pasteClips, toggleDirection } from '../../store/edits';
import { groupObjects } from '../../store/scene-edits';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';

const selected = () => useUi.getState().selectedClipIds;

export function deleteSelectedClips(): void {
  const ids = selected();
  if (ids.length === 0) return;
  useScene.getState().apply((doc) => deleteClips(doc, ids));
  useUi.getState().selectClips([]);
}

export function reverseSelectedClips(): void {
  const ids = selected();
  if (ids.length) useScene.getState().apply((doc) => toggleDirection(doc, ids));
}

export function duplicateSelectedClips(): void {
  const ids = selected();
  if (ids.length === 0) return;
  let created: string[] = [];
  useScene.getState().apply((doc) => {
    const result = duplicateClips(doc, ids);
    created = result.clipIds;
    return result.doc;
  });
  useUi.getState().selectClips(created);
}

export function copySelectedClips(): void {
  const ids = selected();
  if (ids.length === 0) return;
  useUi.getState().setClipboard(copyClips(useScene.getState().doc, ids));
  useUi.getState().setStatus(`Copied ${ids.length} clip${ids.length === 1 ? '' : 's'}.`);
}

export function pasteClipsAtPlayhead(): void {
  const entries = useUi.getState().clipboard;
  if (entries.length === 0) return;
  let created: string[] = [];
  useScene.getState().apply((doc) => {
    const result = pasteClips(doc, entries, usePlayback.getState().time);
    created = result.clipIds;
    return result.doc;
  });
  useUi.getState().selectClips(created);
}

export function groupSelectedObjects(): void {
  const ids = useUi.getState().selectedObjectIds;
  let groupId: string | null = null;
  useScene.getState().apply((doc) => {
    const result = groupObjects(doc, ids);
    groupId = result.groupId;
    return result.doc;
  });
  if (groupId) useUi.getState().setStatus('Grouped: clips on the group’s row apply to each member.');
}

export function stepFrames(frames: number): void {
  const { time, setTime, setPlaying } = usePlayback.getState();
  const { fps, duration } = useScene.getState().doc.settings;
  setPlaying(false);
  setTime(Math.min(duration, Math.max(0, Math.round((time + frames / fps) * fps) / fps)));
}

export function jumpToStart(): void {
  usePlayback.getState().setTime(0);
}
