import { evaluate } from '../src/engine/evaluate';
import { parseScene } from '../src/io/restore';
import { stressSceneInput } from '../tests/fixtures/stress-scene';
const r = parseScene(stressSceneInput()); if (!r.ok) throw new Error('x');
const d = r.doc;
const t0 = performance.now();
for (let i = 0; i < 60000; i++) evaluate(d, (i / 30) % 10);
console.log(((performance.now() - t0) / 60000).toFixed(4));
