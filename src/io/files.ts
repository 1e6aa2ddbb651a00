// Scenes travel as files: one JSON document each.
import type { SceneDoc } from '../engine/schema';

/**
 * The scene as Save writes it: compact JSON (about half the size of pretty-printed), so a scene
 * within the document limits always saves under the size limit that Open… reads.
 */
export function serializeScene(doc: SceneDoc): string {
  return `${JSON.stringify(doc)}\n`;
}

/** `<scene name>.sway.json`, the name as written less what file systems refuse. */
export function sceneFileName(doc: SceneDoc): string {
  // eslint-disable-next-line no-control-regex
  const stem = doc.name.replace(/[\u0000-\u001f<>:"/\\|?*]+/g, ' ').replace(/\s+/g, ' ').trim().replace(/^\.+/, '').slice(0, 100);
  return `${stem || 'Untitled'}.sway.json`;
}

/** Downloads the scene as a file; returns the file's name. */
export function downloadScene(doc: SceneDoc): string {
  const url = URL.createObjectURL(new Blob([serializeScene(doc)], { type: 'application/json' }));
  const link = document.createElement('a');
  link.href = url;
  link.download = sceneFileName(doc);
  link.click();
  setTimeout(() => URL.revokeObjectURL(url), 0);
  return link.download;
}
