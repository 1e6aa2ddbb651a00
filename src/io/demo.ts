import type { SceneDoc } from '../engine/schema';
import demoScene from './demo-scene.json';
import duckScene from './duck-demo-scene.json';
import hopScene from './hop-demo-scene.json';
import { parseScene } from './restore';

/** The bundled demo scenes, in the order the Scene menu lists them. */
export const DEMO_SCENES = {
  ball: { label: 'Bouncing ball and fish (Figure 2 e–h)', source: demoScene },
  duck: { label: 'Duck dash (Figure 2 a–d)', source: duckScene },
  hop: { label: 'Hopping duck (five presets on one object)', source: hopScene },
} as const;
export type DemoName = keyof typeof DEMO_SCENES;

/** A bundled demo, read through the same restore path as any file or link. */
export function loadDemoScene(name: DemoName = 'ball'): SceneDoc {
  const result = parseScene(DEMO_SCENES[name].source);
  if (!result.ok) throw new Error(`the bundled demo scene "${name}" is invalid:\n${result.errors.join('\n')}`);
  return result.doc;
}
