// Scenes travel as files: one JSON document each.
import type { SceneDoc } from '../engine/schema';

export function serializeScene(doc: SceneDoc): string {
  return `${JSON.stringify(doc, null, 2)}\n`;
}

export function sceneFileName(doc: SceneDoc): string {
  const stem = doc.name.trim().replace(/[^\p{L}\p{N}]+/gu, '-').replace(/^-|-$/g, '').toLowerCase();
  return `${stem || 'scene'}.sway.json`;
}

export function downloadScene(doc: SceneDoc): void {
  const url = URL.createObjectURL(new Blob([serializeScene(doc)], { type: 'application/json' }));
  const link = document.createElement('a');
  link.href = url;
  link.download = sceneFileName(doc);
  link.click();
  setTimeout(() => URL.revokeObjectURL(url), 0);
}
