// The glTF bake (issue 22) against the engine: each demo is baked, written as a .glb, read back by
// three's GLTFLoader and played by an AnimationMixer; at every sampled frame every vertex, with the
// morph targets applied on the CPU, must sit where the engine's FFD and transform put it.
import { Matrix, SingularValueDecomposition } from 'ml-matrix';
import { AnimationMixer, LoopOnce, Matrix4, MeshStandardMaterial, Vector3, type AnimationAction, type BufferGeometry, type Mesh, type Object3D } from 'three';
import type { GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';
import { evaluate } from '../../src/engine/evaluate';
import { deformPositions, LATTICE_FLOATS, type LatticeBox } from '../../src/engine/ffd';
import { objectBox } from '../../src/engine/model-box';
import type { SceneDoc, SceneObject } from '../../src/engine/schema';
import { loadDemoScene, type DemoName } from '../../src/io/demo';
import { exportGlb } from '../../src/export/glb';
import { bakeScene, bakeTimes, type Bake, type BakeOptions, type GeometryOf } from '../../src/export/gltf-bake';
import { DEFAULT_TOLERANCE, morphBasis } from '../../src/export/morph-basis';
import { installFileReader, loadModelGeometry, parseGlb } from './helpers/gltf-node';
import { mulberry32 } from './helpers/random';

installFileReader();

/** Vertex error allowed, as a fraction of the object's size (its box diagonal, scaled). */
const TOLERANCE = 1e-4;

const geometries = new Map<string, BufferGeometry>();
async function geometryOfModels(doc: SceneDoc): Promise<(object: SceneObject) => { geometry: BufferGeometry }> {
  for (const object of doc.objects) if (!geometries.has(object.model)) geometries.set(object.model, await loadModelGeometry(object.model));
  return (object) => ({ geometry: geometries.get(object.model)! });
}

interface Played {
  doc: SceneDoc;
  bake: Bake;
  options: BakeOptions;
  times: Float64Array;
  gltf: GLTF;
  bytes: number;
  /** The loaded node of each baked object, by object id, and what the engine deforms. */
  objects: { object: SceneObject; index: number; node: Object3D; meshes: Mesh[]; box: LatticeBox; rest: Float32Array; size: number }[];
  mixer: AnimationMixer | null;
  action: AnimationAction | null;
}

async function bakeAndLoad(doc: SceneDoc, options: BakeOptions, geometryOf?: GeometryOf): Promise<Played> {
  const bake = bakeScene(doc, geometryOf ?? (await geometryOfModels(doc)), options);
  const bytes = await exportGlb(bake.scene, [bake.clip]);
  const gltf = await parseGlb(bytes);
  const nodes = new Map<string, Object3D>();
  gltf.scene.traverse((node) => {
    if (typeof node.userData.swayObjectId === 'string') nodes.set(node.userData.swayObjectId, node);
  });
  const objects = bake.report.objects.map(({ id }) => {
    const index = doc.objects.findIndex((o) => o.id === id);
    const object = doc.objects[index]!;
    const node = nodes.get(id)!;
    const meshes: Mesh[] = [];
    node.traverse((o) => (o as Mesh).isMesh && meshes.push(o as Mesh));
    const box = objectBox(object);
    const diagonal = Math.hypot(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]);
    const rest = geometries.get(object.model)!.getAttribute('position').array as Float32Array;
    return { object, index, node, meshes, box, rest, size: diagonal * Math.max(...object.scale) };
  });
  const clip = gltf.animations[0];
  const mixer = clip ? new AnimationMixer(gltf.scene) : null;
  const action = clip ? mixer!.clipAction(clip).setLoop(LoopOnce, 1) : null;
  if (action) {
    action.clampWhenFinished = true; // the last frame is the clip's end: hold it rather than wrap to the first
    action.play();
  }
  return { doc, bake, options, times: bakeTimes(options), gltf, bytes: bytes.byteLength, objects, mixer, action };
}

/** The loaded glTF at sampled frame n. */
function seek(played: Played, n: number): void {
  if (played.mixer) {
    played.action!.reset();
    // exactly the key's time, which glTF stores as a float: between keys, the mixer would blend in the next frame
    played.mixer.setTime(Math.fround(played.times[n]! - played.options.start));
  }
  played.gltf.scene.updateMatrixWorld(true);
}

const engineMatrix = new Matrix4(), v = new Vector3(), w = new Vector3();
/**
 * The worst vertex distance at frame n between the played glTF (positions + Σ weight · morph
 * target, then the mesh's world matrix) and the engine, as a fraction of each object's size.
 * `tweak` may break the loaded meshes after the seek, to show that the measure notices.
 */
function vertexError(played: Played, n: number, tweak?: (object: Played['objects'][number]) => void): number {
  seek(played, n);
  const undo = tweak ? played.objects.map(saveState) : [];
  const poses = evaluate(played.doc, played.times[n]!);
  let worst = 0;
  for (const entry of played.objects) {
    tweak?.(entry);
    const pose = poses[entry.index]!;
    const deformed = new Float32Array(entry.rest.length);
    deformPositions(entry.box, pose.lattice, entry.rest, deformed);
    engineMatrix.compose(pose.position, pose.quaternion, pose.scale);
    for (const mesh of entry.meshes) {
      const position = mesh.geometry.getAttribute('position');
      const targets = mesh.geometry.morphAttributes.position ?? [];
      const weights = mesh.morphTargetInfluences ?? [];
      expect(position.count * 3).toBe(entry.rest.length);
      for (let i = 0; i < position.count; i++) {
        v.fromBufferAttribute(position, i);
        targets.forEach((target, k) => {
          v.x += weights[k]! * target.getX(i);
          v.y += weights[k]! * target.getY(i);
          v.z += weights[k]! * target.getZ(i);
        });
        v.applyMatrix4(mesh.matrixWorld);
        w.fromArray(deformed, 3 * i).applyMatrix4(engineMatrix);
        worst = Math.max(worst, v.distanceTo(w) / entry.size);
      }
    }
  }
  // The mixer writes a property only when its value changes, so a tweak would outlive the next seek to this frame.
  for (const restore of undo) restore();
  return worst;
}

function saveState({ node, meshes }: Played['objects'][number]): () => void {
  const position = node.position.clone();
  const weights = meshes.map((mesh) => mesh.morphTargetInfluences?.slice() ?? []);
  return () => {
    node.position.copy(position);
    node.updateMatrixWorld(true);
    meshes.forEach((mesh, m) => weights[m]!.forEach((x, k) => (mesh.morphTargetInfluences![k] = x)));
  };
}

/** The rank of the engine's own lattice offsets over the frames, by one SVD of the whole frames × 192 matrix. */
function offsetRank(doc: SceneDoc, index: number, times: Float64Array): number {
  const rows = Array.from(times, (t) => Array.from(evaluate(doc, t)[index]!.lattice));
  const s = new SingularValueDecomposition(new Matrix(rows), { computeLeftSingularVectors: false, computeRightSingularVectors: false, autoTranspose: true }).diagonal;
  const threshold = Math.max(DEFAULT_TOLERANCE.relative * (s[0] ?? 0), DEFAULT_TOLERANCE.absolute);
  return s.filter((value) => value > threshold).length;
}

const EXPECTED_TARGETS: Record<DemoName, Record<string, number>> = {
  ball: { floor: 0, ball: 2, fish: 16 },
  duck: { floor: 0, duck: 7 },
  hop: { floor: 0, duck: 25 },
};

describe.each(['ball', 'duck', 'hop'] as const)('glTF bake of the %s demo', (name) => {
  let played: Played;
  beforeAll(async () => {
    const doc = loadDemoScene(name);
    played = await bakeAndLoad(doc, { fps: doc.settings.fps, start: 0, end: doc.settings.duration });
  });

  it('samples every frame of the scene, the last included', () => {
    const { fps, duration } = played.doc.settings;
    expect(played.bake.report.frames).toBe(duration * fps + 1);
    expect(played.bake.report.skipped).toEqual([]);
    expect(played.gltf.animations).toHaveLength(1);
    expect(played.gltf.animations[0]!.duration).toBeCloseTo(duration, 5);
  });

  it('plays back every vertex where the engine puts it, at every frame', () => {
    let worst = 0;
    for (let n = 0; n < played.times.length; n++) worst = Math.max(worst, vertexError(played, n));
    expect(worst).toBeLessThan(TOLERANCE);
  });

  it('keys every transform as the engine has it, at every frame', () => {
    for (let n = 0; n < played.times.length; n++) {
      seek(played, n);
      const poses = evaluate(played.doc, played.times[n]!);
      for (const { node, index } of played.objects) {
        const pose = poses[index]!;
        expect(node.position.distanceTo(pose.position)).toBeLessThan(1e-5 * Math.max(1, pose.position.length()));
        // q and −q are one rotation (the bake keeps keys in one hemisphere); not angleTo, whose acos loses half the digits near 0
        const q = node.quaternion, p = pose.quaternion;
        expect(Math.min(Math.hypot(q.x - p.x, q.y - p.y, q.z - p.z, q.w - p.w), Math.hypot(q.x + p.x, q.y + p.y, q.z + p.z, q.w + p.w))).toBeLessThan(1e-6);
        expect(node.scale.distanceTo(pose.scale)).toBeLessThan(1e-5 * pose.scale.length());
      }
    }
  });

  it('has one morph target per dimension its lattice offsets span, none for a lattice that never moves', () => {
    for (const { object, index, meshes } of played.objects) {
      const rank = offsetRank(played.doc, index, played.times);
      const reported = played.bake.report.objects.find((o) => o.id === object.id)!.morphTargets;
      expect(reported, object.id).toBe(rank);
      expect(reported, object.id).toBe(EXPECTED_TARGETS[name][object.id]);
      for (const mesh of meshes) expect(mesh.geometry.morphAttributes.position?.length ?? 0, object.id).toBe(rank);
    }
    expect(played.bake.report.objects.find((o) => o.id === 'floor')).toMatchObject({ morphTargets: 0, moves: false });
  });

  it('notices a broken weight, a weight of the wrong sign and a misplaced object', () => {
    // The frame where the deforming object's first (largest) weight is largest.
    const deforming = played.objects.filter((o) => (o.meshes[0]!.morphTargetInfluences?.length ?? 0) > 0);
    expect(deforming.length).toBeGreaterThan(0);
    const values = played.gltf.animations[0]!.tracks.find((t) => t.name.endsWith('.morphTargetInfluences'))!.values;
    expect(values.some((x) => x < 0), 'negative weights survive the round trip').toBe(true);
    let frame = 0, largest = 0;
    for (let n = 0; n < played.times.length; n++) {
      seek(played, n);
      const weight = Math.abs(deforming[0]!.meshes[0]!.morphTargetInfluences![0]!);
      if (weight > largest) [frame, largest] = [n, weight];
    }
    const isFirst = (entry: Played['objects'][number]) => entry === deforming[0];
    const broken = vertexError(played, frame, (e) => isFirst(e) && (e.meshes[0]!.morphTargetInfluences![0]! *= 1.05));
    const flipped = vertexError(played, frame, (e) => isFirst(e) && e.meshes[0]!.morphTargetInfluences!.forEach((x, k, all) => (all[k] = -x)));
    const moved = vertexError(played, frame, (e) => {
      if (!isFirst(e)) return;
      e.node.position.x += 2 * TOLERANCE * e.size;
      e.node.updateMatrixWorld(true);
    });
    expect(vertexError(played, frame)).toBeLessThan(TOLERANCE);
    for (const error of [broken, flipped, moved]) expect(error).toBeGreaterThan(TOLERANCE);
  });
});

describe('glTF bake options and report', () => {
  it('bakes from `start` to `end` at any frame rate, the clip starting at 0 and ending at `end`', async () => {
    const doc = loadDemoScene('ball');
    const options = { fps: 24, start: 0.5, end: 2.51 };
    const played = await bakeAndLoad(doc, options);
    expect(Array.from(played.times.slice(-2))).toEqual([0.5 + 48 / 24, 2.51]);
    expect(played.gltf.animations[0]!.duration).toBeCloseTo(2.01, 5);
    let worst = 0;
    for (let n = 0; n < played.times.length; n++) worst = Math.max(worst, vertexError(played, n));
    expect(worst).toBeLessThan(TOLERANCE);
  });

  it('keeps a model’s own materials: two of them make two glTF primitives sharing the morph targets', async () => {
    const doc = loadDemoScene('hop');
    const geometryOf = await geometryOfModels(doc);
    const own = geometries.get('duck')!.clone();
    const half = Math.floor(own.index!.count / 6) * 3;
    own.addGroup(0, half, 0);
    own.addGroup(half, own.index!.count - half, 1);
    const materials = [new MeshStandardMaterial({ color: '#ff0000' }), new MeshStandardMaterial({ color: '#00ff00', vertexColors: true })];
    const played = await bakeAndLoad(doc, { fps: 10, start: 0, end: doc.settings.duration }, (o) => (o.id === 'duck' ? { geometry: own, materials } : geometryOf(o)));
    const meshes = played.objects.find((o) => o.object.id === 'duck')!.meshes;
    expect(meshes.map((m) => (m.material as MeshStandardMaterial).color.getHexString())).toEqual(['ff0000', '00ff00']);
    for (const mesh of meshes) expect(mesh.geometry.morphAttributes.position).toHaveLength(25);
    let worst = 0;
    for (let n = 0; n < played.times.length; n++) worst = Math.max(worst, vertexError(played, n));
    expect(worst).toBeLessThan(TOLERANCE);
  });

  it('leaves out hidden objects and objects without geometry, and says so', async () => {
    const demo = loadDemoScene('duck');
    const doc = { ...demo, objects: demo.objects.map((o) => (o.id === 'floor' ? { ...o, hidden: true } : o)) };
    const geometryOf = await geometryOfModels(doc);
    const bake = bakeScene(doc, geometryOf, { fps: 10, start: 0, end: doc.settings.duration });
    expect(bake.report.skipped).toEqual([{ id: 'floor', name: 'Floor', reason: 'hidden' }]);
    expect(bake.scene.children.map((c) => c.userData.swayObjectId)).toEqual(['duck']);
    expect(bake.report.notes.join(' ')).toMatch(/trail/);
    const none = bakeScene(demo, (o) => (o.id === 'duck' ? null : geometryOf(o)), { fps: 10, start: 0, end: 1 });
    expect(none.report.skipped).toEqual([{ id: 'duck', name: 'Duck', reason: 'no geometry' }]);
    expect(none.clip.tracks).toEqual([]); // the floor never moves: nothing to key
    const glb = await parseGlb(await exportGlb(none.scene, [none.clip]));
    expect(glb.animations).toEqual([]);
  });
});

describe('morphBasis', () => {
  /** frames × 192 offsets that are random combinations of `rank` random lattice shapes. */
  function offsetsOfRank(seed: number, frames: number, rank: number): Float64Array {
    const random = mulberry32(seed);
    const shapes = Array.from({ length: rank }, () => Float64Array.from({ length: LATTICE_FLOATS }, () => random() - 0.5));
    const offsets = new Float64Array(frames * LATTICE_FLOATS);
    for (let f = 0; f < frames; f++) {
      for (const shape of shapes) {
        const c = Math.sin(f * (1 + random())) * 0.3;
        for (let i = 0; i < LATTICE_FLOATS; i++) offsets[f * LATTICE_FLOATS + i] = offsets[f * LATTICE_FLOATS + i]! + c * shape[i]!;
      }
    }
    return offsets;
  }

  it.each([[1, 700, 7], [2, 40, 3], [3, 300, 192], [4, 5, 1]])('seed %i: %i frames of rank %i, across chunks, exactly', (seed, frames, rank) => {
    const offsets = offsetsOfRank(seed, frames, rank);
    const basis = morphBasis(offsets, frames);
    expect(basis.rank).toBe(Math.min(rank, frames));
    for (let a = 0; a < basis.rank; a++) {
      for (let b = 0; b < basis.rank; b++) {
        let dot = 0;
        for (let c = 0; c < LATTICE_FLOATS; c++) dot += basis.basis[a * LATTICE_FLOATS + c]! * basis.basis[b * LATTICE_FLOATS + c]!;
        expect(Math.abs(dot - (a === b ? 1 : 0))).toBeLessThan(1e-10);
      }
    }
    let worst = 0;
    for (let f = 0; f < frames; f++) {
      for (let c = 0; c < LATTICE_FLOATS; c++) {
        let value = 0;
        for (let k = 0; k < basis.rank; k++) value += basis.weights[f * basis.rank + k]! * basis.basis[k * LATTICE_FLOATS + c]!;
        worst = Math.max(worst, Math.abs(value - offsets[f * LATTICE_FLOATS + c]!));
      }
    }
    expect(worst).toBeLessThan(1e-12);
  });

  it('gives no targets for a lattice that never moves, and one for a lattice held still out of rest', () => {
    expect(morphBasis(new Float64Array(50 * LATTICE_FLOATS), 50).rank).toBe(0);
    const held = new Float64Array(50 * LATTICE_FLOATS);
    for (let f = 0; f < 50; f++) held[f * LATTICE_FLOATS + 7] = 0.25;
    expect(morphBasis(held, 50).rank).toBe(1);
  });
});
