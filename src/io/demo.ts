import type { SceneDoc } from '../engine/schema';
import demoScene from './demo-scene.json';
import { parseScene } from './restore';

/** The bundled demo, read through the same restore path as any file or link. */
export function loadDemoScene(): SceneDoc {
  const result = parseScene(demoScene);
  if (!result.ok) throw new Error(`the bundled demo scene is invalid:\n${result.errors.join('\n')}`);
  return result.doc;
}
