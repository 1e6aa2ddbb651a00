// Browser harness for the export tests: reads back what Sway exported, with other people's
// readers. A video is demuxed and decoded by mediabunny (WebCodecs); a GLB is loaded by three's
// GLTFLoader and played by an AnimationMixer. The test hands it the downloaded bytes. It also
// lists a scene's contact markers, for the player's contact events.
import { ALL_FORMATS, BufferSource, CanvasSink, Input } from 'mediabunny';
import { AnimationMixer, Box3, Vector3, type Mesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { contactMarkers } from '../../src/engine/collision/sweep';
import { parseScene } from '../../src/io/restore';

export interface VideoInfo {
  duration: number;
  frames: number;
  width: number;
  height: number;
  codec: string | null;
  /** Mean frame timestamps step, seconds. */
  frameStep: number;
}

export interface FrameBlob {
  count: number;
  x: number;
  y: number;
}

export interface GlbInfo {
  meshes: { name: string; morphTargets: number }[];
  animations: { name: string; duration: number; tracks: number }[];
  /** Each mesh's world bounding-box centre at the given times, after the mixer plays there. */
  centres: Record<string, [number, number, number][]>;
}

async function videoInfo(bytes: Uint8Array): Promise<VideoInfo> {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = (await input.getPrimaryVideoTrack())!;
  const stats = await track.computePacketStats();
  return {
    duration: await track.computeDuration(),
    frames: stats.packetCount,
    width: track.displayWidth,
    height: track.displayHeight,
    codec: track.codec,
    frameStep: 1 / stats.averagePacketRate,
  };
}

/** The red object's pixel count and centroid in the decoded frame shown at `t` (the Sway test's "red" class). */
async function redInFrame(bytes: Uint8Array, t: number): Promise<FrameBlob> {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = (await input.getPrimaryVideoTrack())!;
  const wrapped = (await new CanvasSink(track).getCanvas(t))!;
  const canvas = wrapped.canvas as HTMLCanvasElement;
  const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
  let count = 0, sx = 0, sy = 0;
  for (let y = 0; y < canvas.height; y++)
    for (let x = 0; x < canvas.width; x++) {
      const i = 4 * (y * canvas.width + x);
      const r = data[i]!, g = data[i + 1]!, b = data[i + 2]!;
      if (r > 110 && r > 2 * g && r > 2 * b) (count++, (sx += x), (sy += y));
    }
  return { count, x: sx / count, y: sy / count };
}

/** A transparent video's frame at `t`: the alpha of its top-left corner (the background) and of the red object's pixels. */
async function alphaInFrame(bytes: Uint8Array, t: number): Promise<{ corner: number; red: number; redPixels: number }> {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = (await input.getPrimaryVideoTrack())!;
  const canvas = (await new CanvasSink(track, { alpha: true }).getCanvas(t))!.canvas as HTMLCanvasElement;
  const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
  let red = 0, redPixels = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (data[i]! > 110 && data[i]! > 2 * data[i + 1]! && data[i]! > 2 * data[i + 2]! && data[i + 3]! > 0) (redPixels++, (red += data[i + 3]!));
  }
  return { corner: data[3]!, red: red / redPixels, redPixels };
}

async function glbInfo(bytes: Uint8Array, times: number[]): Promise<GlbInfo> {
  const gltf = await new GLTFLoader().parseAsync(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer, '');
  const meshes: Mesh[] = [];
  gltf.scene.traverse((node) => (node as Mesh).isMesh && meshes.push(node as Mesh));
  const mixer = new AnimationMixer(gltf.scene);
  for (const clip of gltf.animations) mixer.clipAction(clip).play();
  const centres: GlbInfo['centres'] = {};
  for (const t of times) {
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    for (const mesh of meshes) {
      const centre = new Box3().setFromObject(mesh, true).getCenter(new Vector3());
      (centres[mesh.name] ??= []).push([centre.x, centre.y, centre.z]);
    }
  }
  return {
    meshes: meshes.map((m) => ({ name: m.name, morphTargets: m.geometry.morphAttributes.position?.length ?? 0 })),
    animations: gltf.animations.map((a) => ({ name: a.name, duration: a.duration, tracks: a.tracks.length })),
    centres,
  };
}

/** The timeline's contact markers of a scene, as "A–B @ start" lines in order (what a player's contact events should say). */
function contacts(sceneJson: string): string[] {
  const parsed = parseScene(sceneJson);
  if (!parsed.ok) throw new Error(parsed.errors.join('; '));
  const names = new Map(parsed.doc.objects.map((o) => [o.id, o.name]));
  return contactMarkers(parsed.doc).map((m) => `${names.get(m.a)}–${names.get(m.b)} @ ${m.start.toFixed(3)}`);
}

const check = { videoInfo, redInFrame, alphaInFrame, glbInfo, contacts };
(window as unknown as { __exportCheck: typeof check }).__exportCheck = check;
document.getElementById('result')!.textContent = 'ready';
