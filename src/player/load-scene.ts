// The player reads a scene the way the editor's Open and links do: through the one restore path,
// so a bad document gets the same readable messages. Never throws.
import type { SceneDoc } from '../engine/schema';
import { parseScene, type ParseResult } from '../io/restore';
import { LINK_PREFIX, parseSceneHash } from '../io/share-link';

/** A scene as a player is given it: a document, a URL of a .sway.json, or a link's `#scene=` payload. */
export type SceneSource = SceneDoc | { url: string } | { scene: string };

export async function loadScene(source: SceneSource, signal?: AbortSignal): Promise<ParseResult> {
  if ('url' in source) {
    let text: string;
    try {
      const response = await fetch(source.url, { signal });
      if (!response.ok) return { ok: false, errors: [`(file): ${source.url} could not be fetched (HTTP ${response.status})`] };
      text = await response.text();
    } catch (error) {
      if (signal?.aborted) throw error;
      return { ok: false, errors: [`(file): ${source.url} could not be fetched (${error instanceof Error ? error.message : String(error)})`] };
    }
    return parseScene(text);
  }
  if ('scene' in source && typeof source.scene === 'string') {
    const payload = source.scene.replace(/^.*#scene=/, '');
    return parseSceneHash(`${LINK_PREFIX}${payload}`);
  }
  return parseScene(source);
}
