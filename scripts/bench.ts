// npm run bench: one line per figure, `name: median ms (min …, max …)`, per frame.
// Built for Node by Vite (see package.json) so it runs the same TypeScript modules as the app.
import { AnimationClip, AnimationMixer, NumberKeyframeTrack, Object3D, QuaternionKeyframeTrack, VectorKeyframeTrack } from 'three';
import { evaluate } from '../src/engine/evaluate';
import { compileScene } from '../src/engine/compile';
import { moveClips } from '../src/store/edits';
import { deformPositions, LATTICE_FLOATS, type LatticeBox } from '../src/engine/ffd';
import { bakePath } from '../src/engine/path';
import type { SceneDoc } from '../src/engine/schema';
import { loadDemoScene } from '../src/io/demo';
import { parseScene } from '../src/io/restore';
import { parseSceneHash, toBase64Url } from '../src/io/share-link';
import { zlibSync } from 'fflate';
import { collisionStressInput, principlesStressInput, stressSceneInput } from '../tests/fixtures/stress-scene';
import { contactMarkers } from '../src/engine/collision/sweep';
import { CollisionWorld } from '../src/engine/collision/world';
import { LatticeDeformer } from '../src/engine/collision/lattice-deformer';
import { mulberry32 } from '../tests/unit/helpers/random';
import { installFileReader, loadModelGeometry } from '../tests/unit/helpers/gltf-node';
import { bakeScene } from '../src/export/gltf-bake';
import { exportGlb } from '../src/export/glb';
import type { BufferGeometry } from 'three';

interface Figure { median: number; min: number; max: number }

/**
 * Times each `frame(i)` in batches; each sample is one batch's time divided by its size. The
 * functions' batches alternate, so a slow spell of this shared machine hits all of them alike.
 */
function measure(frames: ((i: number) => void)[], batch = 50, samples = 80, warmup = 200): Figure[] {
  for (const frame of frames) for (let i = 0; i < warmup; i++) frame(i);
  const perFrame = frames.map(() => [] as number[]);
  for (let s = 0, i = 0; s < samples; s++, i += batch) {
    frames.forEach((frame, f) => {
      const start = performance.now();
      for (let b = 0; b < batch; b++) frame(i + b);
      perFrame[f]!.push((performance.now() - start) / batch);
    });
  }
  return perFrame.map((times) => {
    times.sort((a, b) => a - b);
    return { median: times[Math.floor(samples / 2)]!, min: times[0]!, max: times[samples - 1]! };
  });
}

function report(name: string, figure: Figure): void {
  const f = (ms: number) => ms.toFixed(4);
  console.log(`${name}: ${f(figure.median)} ms (min ${f(figure.min)}, max ${f(figure.max)})`);
}

/**
 * The keyframe playback a user would otherwise build: the scene's transforms baked at its fps.
 * With `lattices`, each object's 192 lattice offsets too, as one number track per object (the
 * deformation the transforms alone leave out).
 */
function bakeToMixer(doc: SceneDoc, { lattices = false } = {}): AnimationMixer {
  const root = new Object3D();
  const { fps, duration } = doc.settings;
  const frames = Math.round(duration * fps) + 1;
  const times = Float32Array.from({ length: frames }, (_, f) => f / fps);
  const positions = doc.objects.map(() => new Float32Array(frames * 3));
  const quaternions = doc.objects.map(() => new Float32Array(frames * 4));
  const scales = doc.objects.map(() => new Float32Array(frames * 3));
  const offsets = doc.objects.map(() => new Float32Array(lattices ? frames * LATTICE_FLOATS : 0));
  for (let f = 0; f < frames; f++) {
    evaluate(doc, times[f]!).forEach((pose, o) => {
      pose.position.toArray(positions[o]!, f * 3);
      pose.quaternion.toArray(quaternions[o]!, f * 4);
      pose.scale.toArray(scales[o]!, f * 3);
      if (lattices) offsets[o]!.set(pose.lattice, f * LATTICE_FLOATS);
    });
  }
  const tracks = doc.objects.flatMap((object, o) => {
    const node = Object.assign(new Object3D(), { lattice: new Array<number>(LATTICE_FLOATS).fill(0) });
    node.name = object.id;
    root.add(node);
    return [
      new VectorKeyframeTrack(`${object.id}.position`, times, positions[o]!),
      new QuaternionKeyframeTrack(`${object.id}.quaternion`, times, quaternions[o]!),
      new VectorKeyframeTrack(`${object.id}.scale`, times, scales[o]!),
      ...(lattices ? [new NumberKeyframeTrack(`${object.id}.lattice`, times, offsets[o]!)] : []),
    ];
  });
  const mixer = new AnimationMixer(root);
  mixer.clipAction(new AnimationClip('baked', duration, tracks)).play();
  return mixer;
}

const demo = loadDemoScene();
const stressResult = parseScene(stressSceneInput());
if (!stressResult.ok) throw new Error(stressResult.errors.join('\n'));
const stress = stressResult.doc;
const clipCount = stress.tracks.reduce((n, t) => n + t.clips.length, 0);
console.log(`# stress scene: ${stress.objects.length} objects, ${stress.tracks.length} tracks, ${clipCount} clips; times are per frame at 30 fps playback`);

const frameTime = (doc: SceneDoc) => (i: number) => ((i / doc.settings.fps) % doc.settings.duration);
const demoTime = frameTime(demo);
const stressTime = frameTime(stress);
const mixer = bakeToMixer(stress);
const [demoFigure, stressFigure, mixerFigure] = measure([
  (i) => evaluate(demo, demoTime(i)),
  (i) => evaluate(stress, stressTime(i)),
  () => mixer.update(1 / stress.settings.fps),
]);
report('evaluate demo', demoFigure!);
report('evaluate stress', stressFigure!);
report('mixer stress', mixerFigure!);
console.log(`# evaluate stress / mixer stress: ${(stressFigure!.median / mixerFigure!.median).toFixed(2)}× (medians)`);

// The principle presets (motion path with squash pauses, squash and stretch, follow through, arc, staging).
const principlesResult = parseScene(principlesStressInput());
if (!principlesResult.ok) throw new Error(principlesResult.errors.join('\n'));
const principles = principlesResult.doc;
const principlesTime = frameTime(principles);
const [principlesFigure, principlesMixer] = measure([(i) => evaluate(principles, principlesTime(i)), () => mixer.update(1 / stress.settings.fps)]);
report('evaluate principles stress', principlesFigure!);
console.log(`# evaluate principles stress / mixer stress: ${(principlesFigure!.median / principlesMixer!.median).toFixed(2)}× (medians, same run)`);

// Where the principles' cost is: the same scene with some stylizations' tracks left out. Arc and
// follow through are the two lattice writers that meet on every object (so the composition guard
// runs only while both are there).
const principlesWithout = (left: string[]) => {
  const input = principlesStressInput() as { tracks: { stylization: string }[] };
  input.tracks = input.tracks.filter((track) => !left.includes(track.stylization));
  const result = parseScene(input);
  if (!result.ok) throw new Error(result.errors.join('\n'));
  return result.doc;
};
const withoutCases = [['arc'], ['followThrough'], ['arc', 'followThrough']].map((left) => [left, principlesWithout(left)] as const);
measure([(i) => evaluate(principles, principlesTime(i)), ...withoutCases.map(([, doc]) => (i: number) => evaluate(doc, principlesTime(i)))]).forEach((figure, n) => {
  report(n === 0 ? 'evaluate principles stress (again, beside the next)' : `evaluate principles stress without ${withoutCases[n - 1]![0].join(' and ')}`, figure);
});

// For scale, not a target: keyframe playback of the stress scene's lattices as well as its
// transforms (what the transform-only mixer above leaves out). Measured alone, after the others:
// its 23 MB of keyframes would crowd the cache of whatever ran beside it.
report('mixer stress with lattices', measure([(() => {
  const withLattices = bakeToMixer(stress, { lattices: true });
  return () => withLattices.update(1 / stress.settings.fps);
})()])[0]!);

/**
 * Heap growth over 10,000 evaluations after a warm-up and a collection: the per-frame loop must
 * allocate nothing. The times are boxed once, here, in a tagged array (an array that has held a
 * non-number keeps its numbers as heap objects), so passing one to `evaluate` allocates nothing and
 * the figure is the engine's own.
 */
function heapGrowth(doc: SceneDoc, frames = 10_000): number {
  const gc = (globalThis as { gc?: () => void }).gc;
  if (!gc) throw new Error('run the bench with node --expose-gc (npm run bench does)');
  const fps = doc.settings.fps;
  const times: unknown[] = [null];
  for (let f = 0; f < doc.settings.duration * fps; f++) times.push(f / fps);
  times.shift();
  evaluateFrames(doc, times, 3000);
  gc();
  const before = process.memoryUsage().heapUsed;
  evaluateFrames(doc, times, frames);
  return process.memoryUsage().heapUsed - before;
}

/** One loop for the warm-up and the measurement, so the measured loop runs code the warm-up optimised. */
function evaluateFrames(doc: SceneDoc, times: readonly unknown[], frames: number): void {
  for (let i = 0; i < frames; i++) evaluate(doc, times[i % times.length] as number);
}
const stressGrowth = heapGrowth(stress);
const principlesGrowth = heapGrowth(principles);
// The harness's own (process.memoryUsage's result, and the like): the same loop over a scene with
// nothing in it, measured last so that it cannot disturb the optimised code the others run.
const emptyResult = parseScene({ ...stressSceneInput(0), name: 'Empty' });
if (!emptyResult.ok) throw new Error(emptyResult.errors.join('\n'));
const harness = heapGrowth(emptyResult.doc);
// One boxed double per frame would be 160,000 bytes over 10,000 frames; one per object, 16 MB.
const perFrame = (bytes: number) => `${Math.max(0, bytes - harness)} bytes over 10000 frames (${(Math.max(0, bytes - harness) / 10_000).toFixed(2)} per frame; the harness's ${harness} bytes subtracted)`;
console.log(`evaluate stress heap growth: ${perFrame(stressGrowth)}`);
console.log(`evaluate principles stress heap growth: ${perFrame(principlesGrowth)}`);

const random = mulberry32(10_000);
const box: LatticeBox = { min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] };
const offsets = Float32Array.from({ length: LATTICE_FLOATS }, () => (random() - 0.5) * 0.2);
const vertices = Float32Array.from({ length: 30_000 }, () => random() - 0.5);
const deformed = new Float32Array(vertices.length);
report('ffd cpu 10k vertices', measure([() => deformPositions(box, offsets, vertices, deformed)], 2, 40, 10)[0]!);
// What the collision proxies pay each frame: the points' Bernstein weights found once (LatticeDeformer).
const deformer = new LatticeDeformer(box, vertices);
const deformedDoubles = new Float64Array(vertices.length);
report('ffd cpu 10k vertices, weights precomputed', measure([() => deformer.deform(offsets, deformedDoubles)], 2, 40, 10)[0]!);

// A share link that inflates to 64 MB of zeros is refused once its output passes the document limit.
const bomb = '#scene=' + toBase64Url(zlibSync(new Uint8Array(64 * 1024 * 1024), { level: 9 }));
report('refuse bomb link (64 MB of zeros)', measure([() => { if (parseSceneHash(bomb).ok) throw new Error('bomb accepted'); }], 1, 15, 2)[0]!);

// Motion paths (issue 8): re-baking the one path a vertex drag changed, and 100 objects on helix
// paths turned to them (rotation-minimising frames), each on a path of its own.
const rebakeRandom = mulberry32(50);
const fifty = Array.from({ length: 50 }, (_, i): [number, number, number] => [i * 0.3, rebakeRandom() * 2, rebakeRandom() * 2]);
report('path rebake', measure([(i) => {
  const points = fifty.slice();
  points[i % 50] = [fifty[i % 50]![0], (i % 7) * 0.1, 0];
  bakePath({ id: 'p', name: 'p', points, smoothness: 0.5, closed: false });
}], 2, 40, 10)[0]!);
const helixResult = parseScene({
  format: 'sway-scene', version: 1, settings: { fps: 30, duration: 4 },
  objects: Array.from({ length: 100 }, (_, o) => ({ id: `o${o}`, name: `o${o}`, model: 'fish', rotation: [0, o * 3.6, 0] })),
  paths: Array.from({ length: 100 }, (_, o) => ({ id: `h${o}`, name: `h${o}`, points: [[0, 0, 0], [1, 0, 0]], shape: { kind: 'helix', position: [(o % 10) * 3, 0, Math.floor(o / 10) * 3], turns: 2 + (o % 5) } })),
  tracks: Array.from({ length: 100 }, (_, o) => ({
    id: `t${o}`, target: { kind: 'object', id: `o${o}` }, stylization: 'motionPath',
    clips: [{ id: `c${o}`, start: 0, duration: 4, params: { pathId: `h${o}`, rotateToPath: true, alignAxis: '+X' } }],
  })),
});
if (!helixResult.ok) throw new Error(helixResult.errors.join('\n'));
const helixDoc = helixResult.doc;
report('evaluate paths stress', measure([(i) => evaluate(helixDoc, frameTime(helixDoc)(i))])[0]!);

// Hostile and huge documents: the duplicate-id repair is linear, and a scene at the clip limit
// restores and compiles in bounded time.
function clipsScene(tracks: number, perTrack: number, id: (t: number, c: number) => string): Record<string, unknown> {
  return {
    format: 'sway-scene', version: 1, settings: { fps: 30, duration: 1000 },
    objects: [{ id: 'a', name: 'a', model: 'duck' }],
    tracks: Array.from({ length: tracks }, (_, t) => ({
      id: `t${t}`, target: { kind: 'object', id: 'a' }, stylization: 'bend',
      clips: Array.from({ length: perTrack }, (_, c) => ({ id: id(t, c), start: c * 0.5, duration: 0.4, params: { bendFactor: 0.3 } })),
    })),
  };
}
const duplicates = JSON.stringify(clipsScene(8, 2000, () => 'c'));
const atLimit = JSON.stringify(clipsScene(8, 2000, (t, c) => `c${t}-${c}`));
// 100,000 clips with one id (the 3.7 MB file) are over the clip limit: refused before any repair.
const duplicates100k = JSON.stringify(clipsScene(50, 2000, () => 'c'));
if (parseScene(duplicates100k).ok) throw new Error('100k clips should be refused');
report('restore 100k duplicate ids (refused: over the clip limit)', measure([() => parseScene(duplicates100k)], 1, 5, 1)[0]!);
report('restore 16k duplicate ids', measure([() => parseScene(duplicates)], 1, 5, 1)[0]!);
report('restore at the clip limit', measure([() => parseScene(atLimit)], 1, 5, 1)[0]!);
const limitResult = parseScene(atLimit);
if (!limitResult.ok) throw new Error(limitResult.errors.join('\n'));
const limitDoc = limitResult.doc;
report('compile at the clip limit', measure([() => compileScene(limitDoc)], 1, 5, 1)[0]!);
// An edit at the limit: one clip moved; the document compiles from the one before it, and the
// seven tracks it kept reuse their clips.
const limitMoved = moveClips(limitDoc, ['c3-1000'], 0.05);
if (limitMoved === limitDoc) throw new Error('the clip did not move');
const limitCompiled = compileScene(limitDoc);
report('compile at the clip limit after one clip moved', measure([() => compileScene(limitMoved, limitCompiled.memos)], 1, 9, 1)[0]!);

// A ball bouncing 2,000 times: a motion path clip per hop and a squash at each landing, which
// pauses the hop it overlaps (issue 20: compile was motion clips × squash clips); the same with
// Scale clips in the squashes' place, which pause nothing, for comparison.
function bouncesScene(hops: number, stylization: 'squashStretch' | 'scale'): SceneDoc {
  const result = parseScene({
    format: 'sway-scene', version: 2, settings: { fps: 30, duration: hops * 0.5 + 1 },
    objects: [{ id: 'ball', name: 'Ball', model: 'ball' }],
    paths: [{ id: 'hop', name: 'hop', points: [[0, 0.5, 0], [0.5, 1.5, 0], [1, 0.5, 0]], smoothness: 0.5 }],
    tracks: [
      { id: 'm', target: { kind: 'object', id: 'ball' }, stylization: 'motionPath', clips: Array.from({ length: hops }, (_, i) => ({ id: `m${i}`, start: i * 0.5, duration: 0.5, params: { pathId: 'hop' } })) },
      { id: 's', target: { kind: 'object', id: 'ball' }, stylization, clips: Array.from({ length: hops }, (_, i) => ({ id: `s${i}`, start: i * 0.5 + 0.45, duration: 0.1, params: stylization === 'scale' ? {} : { squashOrStretch: 'squash' } })) },
    ],
  });
  if (!result.ok) throw new Error(result.errors.join('\n'));
  return result.doc;
}
const squashBounces = bouncesScene(2000, 'squashStretch'), scaleBounces = bouncesScene(2000, 'scale');
report('compile 2000-bounce squash track', measure([() => compileScene(squashBounces)], 1, 7, 1)[0]!);
report('compile 2000-bounce scale track', measure([() => compileScene(scaleBounces)], 1, 7, 1)[0]!);

// Collisions (issue 9): the whole timeline swept for event markers (what the worker does after
// an edit), and the live check of one frame during playback, on the demo and on 20 colliding
// ~2k-triangle objects that move and deform in every frame (10 s at 60 fps).
const collisionResult = parseScene(collisionStressInput());
if (!collisionResult.ok) throw new Error(collisionResult.errors.join('\n'));
const collisionDoc = collisionResult.doc;
const demoMarkers = contactMarkers(demo);
const stressMarkers = contactMarkers(collisionDoc);
report('collision sweep demo', measure([() => contactMarkers(demo)], 1, 15, 3)[0]!);
report('collision sweep stress', measure([() => contactMarkers(collisionDoc)], 1, 7, 1)[0]!);
const liveWorld = new CollisionWorld();
const collisionTime = frameTime(collisionDoc);
report('collision frame stress', measure([(i) => liveWorld.stepAt(collisionDoc, collisionTime(i))], 20, 40, 60)[0]!);
/**
 * Heap growth of `step` over 10,000 frames of `doc`, after a warm-up of as many and a collection
 * (times boxed up front, in a tagged array, so passing one allocates nothing). The warm-up is that
 * long, and runs the loop in ten calls, so that V8 has optimised every function of the live check
 * (again after the deopts a first contact or a first clamped lattice brings) and the loop itself:
 * after 3,000 frames in one call, compiling them (some 170 KB of code) still fell in the measurement.
 */
function frameGrowth(doc: SceneDoc, step: (t: number) => void, frames = 10_000): number {
  const gc = (globalThis as { gc?: () => void }).gc;
  if (!gc) throw new Error('run the bench with node --expose-gc (npm run bench does)');
  const times: unknown[] = [null];
  for (let f = 0; f < doc.settings.duration * doc.settings.fps; f++) times.push(f / doc.settings.fps);
  times.shift();
  const run = (count: number) => {
    for (let i = 0; i < count; i++) step(times[i % times.length] as number);
  };
  for (let call = 0; call < 10; call++) run(frames / 10);
  gc();
  const before = process.memoryUsage().heapUsed;
  run(frames);
  return process.memoryUsage().heapUsed - before;
}
const collisionGrowth = frameGrowth(collisionDoc, (t) => liveWorld.stepAt(collisionDoc, t));
console.log(`# collisions: ${demoMarkers.length} markers on the demo, ${stressMarkers.length} on the stress scene; collision frame stress heap growth ${collisionGrowth} bytes over 10000 frames`);
// The live check's own allocations: its growth less that of evaluate alone, measured the same way
// over the same frames (which holds the harness's too), after it for the same reason as evaluate's harness.
const collisionEvaluate = frameGrowth(collisionDoc, (t) => evaluate(collisionDoc, t));
const collisionBytes = Math.max(0, collisionGrowth - collisionEvaluate);
console.log(`collision frame stress heap growth: ${collisionBytes} bytes over 10000 frames (${(collisionBytes / 10_000).toFixed(2)} per frame; evaluate's ${collisionEvaluate} bytes over the same frames subtracted)`);

// glTF bake (issue 22): each demo sampled at its fps over its duration, its lattices as morph
// targets, and written as a .glb (bake + export, the Export menu's wait); then the file's size.
installFileReader();
const bakeGeometries = new Map<string, BufferGeometry>();
for (const name of ['ball', 'duck', 'hop'] as const) {
  const doc = loadDemoScene(name);
  for (const object of doc.objects) if (!bakeGeometries.has(object.model)) bakeGeometries.set(object.model, await loadModelGeometry(object.model));
  const bakeOnce = async () => {
    const baked = bakeScene(doc, (object) => ({ geometry: bakeGeometries.get(object.model)! }), { fps: doc.settings.fps, start: 0, end: doc.settings.duration });
    return { baked, bytes: await exportGlb(baked.scene, [baked.clip]) };
  };
  for (let i = 0; i < 2; i++) await bakeOnce();
  const times: number[] = [];
  let last = await bakeOnce();
  for (let i = 0; i < 9; i++) {
    const start = performance.now();
    last = await bakeOnce();
    times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  report(`gltf bake ${name}`, { median: times[4]!, min: times[0]!, max: times[8]! });
  const targets = last.baked.report.objects.map((o) => `${o.id} ${o.morphTargets}`).join(', ');
  console.log(`gltf bake ${name} glb: ${last.bytes.byteLength} bytes (${last.baked.report.frames} frames; morph targets: ${targets})`);
}
