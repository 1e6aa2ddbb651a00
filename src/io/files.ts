// Scenes travel as files: one JSON document each.
import type { SceneDoc } from '../engine/schema';

/**
 * The scene as Save writes it: compact JSON (about half the size of pretty-printed), so a scene
 * within the document limits always saves under the size limit that Open… reads.
 */
export function serializeScene(doc: SceneDoc): string {
  return `${JSON.stringify(doc)}\n`;
}

/** The scene's name as written, less what file systems refuse: every file made from the scene starts with it. */
export function fileStem(doc: SceneDoc): string {
  // eslint-disable-next-line no-control-regex
  const stem = doc.name.replace(/[\u0000-\u001f<>:"/\\|?*]+/g, ' ').replace(/\s+/g, ' ').trim().replace(/^\.+/, '').slice(0, 100);
  return stem || 'Untitled';
}

/** `<scene name>.sway.json`. */
export function sceneFileName(doc: SceneDoc): string {
  return `${fileStem(doc)}.sway.json`;
}

/** Hands `blob` to the browser as a download named `name`. */
export function downloadBlob(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const link = document.createElement('a');
  link.href = url;
  link.download = name;
  link.click();
  // Some browsers read a large download's blob after the click returns: keep it a while.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

/** Downloads the scene as a file; returns the file's name. */
export function downloadScene(doc: SceneDoc): string {
  const name = sceneFileName(doc);
  downloadBlob(new Blob([serializeScene(doc)], { type: 'application/json' }), name);
  return name;
}
