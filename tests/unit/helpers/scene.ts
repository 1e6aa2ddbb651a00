// Small scene documents for engine tests. Every document goes through parseScene, the one restore
// path, so tests exercise the same defaults the app applies to a file or a link.
import { parseScene } from '../../../src/io/restore';
import type { SceneDoc } from '../../../src/engine/schema';

export type Raw = Record<string, unknown>;

/** A raw document with the format tag and version filled in; `parts` sets the lists. */
export function rawScene(parts: Raw = {}): Raw {
  return { format: 'sway-scene', version: 1, objects: [], ...parts };
}

export function object(id: string, model = 'duck', extra: Raw = {}): Raw {
  return { id, name: id, model, ...extra };
}

/** A track; `target` names an object, or a group when written `group:<id>`. */
export function track(id: string, stylization: string, target: string, clips: Raw[], extra: Raw = {}): Raw {
  const [kind, targetId] = target.startsWith('group:') ? ['group', target.slice(6)] : ['object', target];
  return { id, target: { kind, id: targetId }, stylization, clips, ...extra };
}

/** A clip with easing None at speeds 1, so progress equals local time (paper Figure 5b). */
export function linearClip(id: string, start: number, duration: number, params: Raw, extra: Raw = {}): Raw {
  return { id, start, duration, easing: { mode: 'none', startSpeed: 1, endSpeed: 1 }, params, ...extra };
}

/** Parses a raw document and fails the test with the restore errors if it is rejected. */
export function restore(raw: unknown): SceneDoc {
  const result = parseScene(raw);
  if (!result.ok) throw new Error(`test scene rejected:\n${result.errors.join('\n')}`);
  return result.doc;
}
