import { AnimationClip, AnimationMixer, Object3D, QuaternionKeyframeTrack, VectorKeyframeTrack } from 'three';
import { evaluate } from '../src/engine/evaluate';
import { parseScene } from '../src/io/restore';
import { stressSceneInput } from '../tests/fixtures/stress-scene';
const r = parseScene(stressSceneInput()); if (!r.ok) throw new Error('x');
const d = r.doc;
const mode = process.argv[2]; const n = Number(process.argv[3]);
const root = new Object3D(); const tracks = [];
const times = Float32Array.from({ length: 301 }, (_, f) => f / 30);
for (let o = 0; o < 100; o++) { const node = new Object3D(); node.name = `o${o}`; root.add(node);
  tracks.push(new VectorKeyframeTrack(`o${o}.position`, times, new Float32Array(301 * 3).map(Math.random)), new QuaternionKeyframeTrack(`o${o}.quaternion`, times, new Float32Array(301 * 4).fill(0.5)), new VectorKeyframeTrack(`o${o}.scale`, times, new Float32Array(301 * 3).fill(1))); }
const mixer = new AnimationMixer(root); mixer.clipAction(new AnimationClip('b', 10, tracks)).play();
for (let i = 0; i < 3000; i++) { evaluate(d, (i / 30) % 10); mixer.update(1 / 30); } // warm both
if (mode === 'evaluate') for (let i = 0; i < n; i++) evaluate(d, (i / 30) % 10);
if (mode === 'mixer') for (let i = 0; i < n; i++) mixer.update(1 / 30);
