// Timeline commands shared by the toolbar buttons and the keyboard shortcuts.
import { copyClips, deleteClips, duplicateClips, pasteClips, toggleDirection } from '../../store/edits';
import { duplicateObjects, removeObjects, setObjectsHidden } from '../../store/object-edits';
import { groupObjects } from '../../store/scene-edits';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { fitTimeline } from './zoom';

const selected = () => useUi.getState().selectedClipIds;

export function deleteSelectedClips(): void {
  const ids = selected();
  if (ids.length === 0) return;
  useScene.getState().apply((doc) => deleteClips(doc, ids), ids.length === 1 ? 'delete clip' : `delete ${ids.length} clips`);
  useUi.getState().selectClips([]);
}

const objectsLabel = (verb: string, ids: readonly string[]) => (ids.length === 1 ? `${verb} object` : `${verb} ${ids.length} objects`);

/** Delete: the selected clips, or with none the selected objects (with their tracks). */
export function deleteSelection(): void {
  if (selected().length) return deleteSelectedClips();
  removeSelectedObjects();
}

export function removeSelectedObjects(): void {
  const ids = useUi.getState().selectedObjectIds;
  if (ids.length === 0) return;
  useScene.getState().apply((doc) => removeObjects(doc, ids), objectsLabel('remove', ids));
  useUi.getState().selectObject(null);
}

/** Ctrl+D: the selected clips, or with none the selected objects (with their clips). */
export function duplicateSelection(): void {
  if (selected().length) return duplicateSelectedClips();
  duplicateSelectedObjects();
}

export function duplicateSelectedObjects(): void {
  const ids = useUi.getState().selectedObjectIds;
  if (ids.length === 0) return;
  let created: string[] = [];
  useScene.getState().apply((doc) => {
    const result = duplicateObjects(doc, ids);
    created = result.objectIds;
    return result.doc;
  }, objectsLabel('duplicate', ids));
  if (created.length) {
    useUi.getState().selectObject(created[0]!);
    for (const id of created.slice(1)) useUi.getState().selectObject(id, true);
  }
}

export function toggleSelectedHidden(): void {
  const ids = useUi.getState().selectedObjectIds;
  const { doc } = useScene.getState();
  if (ids.length === 0) return;
  const hide = ids.some((id) => !doc.objects.find((o) => o.id === id)?.hidden);
  useScene.getState().apply((d) => setObjectsHidden(d, ids, hide), objectsLabel(hide ? 'hide' : 'show', ids));
}

export function reverseSelectedClips(): void {
  const ids = selected();
  if (ids.length) useScene.getState().apply((doc) => toggleDirection(doc, ids), 'reverse clip direction');
}

export function duplicateSelectedClips(): void {
  const ids = selected();
  if (ids.length === 0) return;
  let created: string[] = [];
  useScene.getState().apply((doc) => {
    const result = duplicateClips(doc, ids);
    created = result.clipIds;
    return result.doc;
  }, ids.length === 1 ? 'duplicate clip' : `duplicate ${ids.length} clips`);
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
  }, entries.length === 1 ? 'paste clip' : `paste ${entries.length} clips`);
  useUi.getState().selectClips(created);
}

export function groupSelectedObjects(): void {
  const ids = useUi.getState().selectedObjectIds;
  let groupId: string | null = null;
  useScene.getState().apply((doc) => {
    const result = groupObjects(doc, ids);
    groupId = result.groupId;
    return result.doc;
  }, 'group objects');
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

export function jumpToEnd(): void {
  usePlayback.getState().setPlaying(false);
  usePlayback.getState().setTime(useScene.getState().doc.settings.duration);
}

/** Fits the whole scene in the timeline's view (F). */
export function fitScene(): void {
  fitTimeline(0, useScene.getState().doc.settings.duration);
}
