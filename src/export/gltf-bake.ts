// The glTF bake (issue 22): the scene's animation as a three.js scene and one clip that glTF can
// carry. Each visible object becomes a mesh whose transform is keyed at every frame and whose
// lattice deformation becomes morph targets (morph-basis.ts: one per dimension of the space its
// sampled lattice offsets span, so nothing is lost) with per-frame weights. Frames are sampled at
// t = start + n / fps, the end included; the clip's time 0 is `start`.
import {
  AnimationClip, Float32BufferAttribute, Mesh, MeshStandardMaterial, NumberKeyframeTrack, QuaternionKeyframeTrack, Scene,
  VectorKeyframeTrack, type BufferGeometry, type KeyframeTrack, type Material,
} from 'three';
import { evaluate } from '../engine/evaluate';
import { LATTICE_FLOATS } from '../engine/ffd';
import { objectBox } from '../engine/model-box';
import type { SceneDoc, SceneObject } from '../engine/schema';
import { basisDisplacements, morphBasis } from './morph-basis';

/** What an object is drawn with: its model-space geometry, and for a brought model its own materials. */
export interface BakeSource {
  geometry: BufferGeometry;
  materials?: Material[];
}
/** null: the object's model is not at hand (it is skipped, and the report says so). */
export type GeometryOf = (object: SceneObject) => BakeSource | null;

export interface BakeOptions {
  fps: number;
  /** Scene seconds. */
  start: number;
  end: number;
}

export interface BakedObject {
  id: string;
  name: string;
  /** The rank of its sampled lattice offsets; 0 for a lattice that never moves. */
  morphTargets: number;
  /** Whether its transform is keyed (an object that never moves keeps its one transform). */
  moves: boolean;
}

export interface BakeReport {
  fps: number;
  start: number;
  end: number;
  /** Sampled frames, the first and the last included. */
  frames: number;
  objects: BakedObject[];
  skipped: { id: string; name: string; reason: 'hidden' | 'no geometry' }[];
  notes: string[];
}

export interface Bake {
  scene: Scene;
  clip: AnimationClip;
  report: BakeReport;
}

export const CLIP_NAME = 'Sway';

/** The scene times sampled: start + n / fps for n = 0, 1, …, and `end` itself as the last (a shorter step if it falls between frames). */
export function bakeTimes({ fps, start, end }: BakeOptions): Float64Array {
  if (!(fps > 0) || !Number.isFinite(fps)) throw new Error(`expected a positive frame rate, got ${fps}`);
  if (!Number.isFinite(start) || !Number.isFinite(end) || end < start) throw new Error(`expected start ≤ end, got ${start} … ${end}`);
  const steps = Math.max(0, Math.ceil((end - start) * fps - 1e-9));
  return Float64Array.from({ length: steps + 1 }, (_, n) => Math.min(start + n / fps, end));
}

interface Samples {
  object: SceneObject;
  index: number;
  source: BakeSource;
  position: Float64Array;
  quaternion: Float64Array;
  scale: Float64Array;
  lattice: Float64Array;
}

export function bakeScene(doc: SceneDoc, geometryOf: GeometryOf, options: BakeOptions): Bake {
  const times = bakeTimes(options);
  const frames = times.length;
  const skipped: BakeReport['skipped'] = [];
  const sampled: Samples[] = [];
  doc.objects.forEach((object, index) => {
    if (object.hidden) return void skipped.push({ id: object.id, name: object.name, reason: 'hidden' });
    const source = geometryOf(object);
    if (!source) return void skipped.push({ id: object.id, name: object.name, reason: 'no geometry' });
    sampled.push({
      object, index, source,
      position: new Float64Array(frames * 3),
      quaternion: new Float64Array(frames * 4),
      scale: new Float64Array(frames * 3),
      lattice: new Float64Array(frames * LATTICE_FLOATS),
    });
  });

  let trail = false;
  for (let n = 0; n < frames; n++) {
    const poses = evaluate(doc, times[n]!); // reused buffers: copied out here
    for (const s of sampled) {
      const pose = poses[s.index]!;
      pose.position.toArray(s.position, 3 * n);
      pose.quaternion.toArray(s.quaternion, 4 * n);
      pose.scale.toArray(s.scale, 3 * n);
      s.lattice.set(pose.lattice, LATTICE_FLOATS * n);
      if (pose.trail.length > 0) trail = true;
    }
  }

  const keyTimes = Float32Array.from(times, (t) => t - options.start);
  const scene = new Scene();
  scene.name = doc.name;
  const tracks: KeyframeTrack[] = [];
  const objects: BakedObject[] = sampled.map((s) => {
    makeContinuous(s.quaternion);
    const { mesh, rank, weights } = bakedMesh(s, frames);
    scene.add(mesh);
    // Tracks name the mesh by uuid: object names need not be unique, and PropertyBinding finds uuids too.
    const moving = [
      varies(s.position, 3) && new VectorKeyframeTrack(`${mesh.uuid}.position`, keyTimes, s.position),
      varies(s.quaternion, 4) && new QuaternionKeyframeTrack(`${mesh.uuid}.quaternion`, keyTimes, s.quaternion),
      varies(s.scale, 3) && new VectorKeyframeTrack(`${mesh.uuid}.scale`, keyTimes, s.scale),
    ].filter((track): track is VectorKeyframeTrack | QuaternionKeyframeTrack => track !== false);
    tracks.push(...moving);
    // Interleaved: frame n's weights are values[n·rank … n·rank + rank − 1] (glTF's layout for weights).
    if (rank > 0 && varies(weights, rank)) tracks.push(new NumberKeyframeTrack(`${mesh.uuid}.morphTargetInfluences`, keyTimes, weights));
    return { id: s.object.id, name: s.object.name, morphTargets: rank, moves: moving.length > 0 };
  });

  const notes: string[] = [];
  if (trail) notes.push('The staging motion trail is a shader effect of Sway’s and is left out of the glTF.');
  if (objects.some((o) => o.morphTargets > 0)) {
    notes.push('Deformation is carried by morph targets on positions; normals stay the model’s (a viewer may shade deformed parts a little differently).');
  }
  if (skipped.some((s) => s.reason === 'no geometry')) notes.push('Objects whose model this browser does not have are left out.');
  const clip = new AnimationClip(CLIP_NAME, times[frames - 1]! - options.start, tracks);
  return { scene, clip, report: { fps: options.fps, start: options.start, end: options.end, frames, objects, skipped, notes } };
}

/** The object's mesh at frame 0, with its lattice's morph targets; `weights` frames × rank. */
function bakedMesh(s: Samples, frames: number): { mesh: Mesh; rank: number; weights: Float64Array } {
  const geometry = s.source.geometry.clone();
  geometry.morphAttributes = {};
  const position = geometry.getAttribute('position');
  const rest = new Float64Array(position.count * 3);
  for (let v = 0; v < position.count; v++) {
    rest[3 * v] = position.getX(v);
    rest[3 * v + 1] = position.getY(v);
    rest[3 * v + 2] = position.getZ(v);
  }
  const { rank, basis, weights } = morphBasis(s.lattice, frames);
  if (rank > 0) {
    geometry.morphAttributes.position = basisDisplacements(objectBox(s.object), rest, basis, rank).map((d, k) => {
      const attribute = new Float32BufferAttribute(d, 3);
      attribute.name = `lattice ${k}`;
      return attribute;
    });
    geometry.morphTargetsRelative = true;
  }
  const materials = materialsOf(s.object, s.source, geometry);
  // glTF applies COLOR_0 whatever the material says, and GLTFExporter writes it whenever present.
  if (!materials.some((m) => (m as MeshStandardMaterial).vertexColors)) geometry.deleteAttribute('color');
  const mesh = new Mesh(geometry, materials.length === 1 ? materials[0]! : materials);
  mesh.name = s.object.name || s.object.id;
  mesh.userData = { swayObjectId: s.object.id };
  mesh.position.fromArray(s.position, 0);
  mesh.quaternion.fromArray(s.quaternion, 0);
  mesh.scale.fromArray(s.scale, 0);
  if (rank > 0) {
    mesh.updateMorphTargets();
    for (let k = 0; k < rank; k++) mesh.morphTargetInfluences![k] = weights[k]!;
  }
  return { mesh, rank, weights };
}

/** A brought model's own materials, or the viewport's look of a bundled model (render/object-look.ts) without its FFD patch. */
function materialsOf(object: SceneObject, source: BakeSource, geometry: BufferGeometry): Material[] {
  if (source.materials?.length) return source.materials.map((m) => m.clone());
  return [new MeshStandardMaterial({ color: object.color, vertexColors: geometry.hasAttribute('color'), roughness: 0.45, metalness: 0.05 })];
}

/** Whether any frame's `stride` values differ from the first frame's. */
function varies(values: Float64Array, stride: number): boolean {
  for (let i = stride; i < values.length; i++) if (values[i] !== values[i % stride]) return true;
  return false;
}

/** Flips quaternions to the first one's hemisphere frame by frame (q and −q are one rotation), so linear keys turn the short way in any viewer. */
function makeContinuous(q: Float64Array): void {
  for (let i = 4; i < q.length; i += 4) {
    if (q[i]! * q[i - 4]! + q[i + 1]! * q[i - 3]! + q[i + 2]! * q[i - 2]! + q[i + 3]! * q[i - 1]! < 0) {
      for (let c = 0; c < 4; c++) q[i + c] = -q[i + c]!;
    }
  }
}
