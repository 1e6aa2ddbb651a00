// The stage every render of a scene shares: background, lights, the renderer's colour and shadow
// settings and the default camera. The editor's viewport, the exports and the player all build
// from these, so a frame of each at the same time is the same picture (DESIGN.md, render/).
import {
  ACESFilmicToneMapping,
  Color,
  DirectionalLight,
  Group,
  HemisphereLight,
  PCFShadowMap,
  PerspectiveCamera,
  SRGBColorSpace,
  Vector3,
  type WebGLRenderer,
} from 'three';

export const STAGE_BACKGROUND = '#eef1f5';

/** Where the camera stands and looks when a scene opens (the viewport's orbit starts here). */
export const DEFAULT_CAMERA = {
  position: [0, 2.8, 7.8] as [number, number, number],
  target: [0, 1.2, 0] as [number, number, number],
  fov: 45,
  near: 0.1,
  far: 200,
};

/** A camera's framing: enough to draw the same view at another size. */
export interface CameraView {
  position: Vector3;
  target: Vector3;
  fov: number;
}

export function defaultCameraView(): CameraView {
  return { position: new Vector3(...DEFAULT_CAMERA.position), target: new Vector3(...DEFAULT_CAMERA.target), fov: DEFAULT_CAMERA.fov };
}

/** A camera that frames `view` at the aspect of a `width` × `height` picture. */
export function cameraFor(view: CameraView, width: number, height: number): PerspectiveCamera {
  const camera = new PerspectiveCamera(view.fov, width / height, DEFAULT_CAMERA.near, DEFAULT_CAMERA.far);
  frame(camera, view, width, height);
  return camera;
}

/** Points `camera` as `view` does, at the aspect of a `width` × `height` picture. */
export function frame(camera: PerspectiveCamera, view: CameraView, width: number, height: number): void {
  camera.fov = view.fov;
  camera.aspect = width / height;
  camera.position.copy(view.position);
  camera.lookAt(view.target);
  camera.updateProjectionMatrix();
  camera.updateMatrixWorld();
}

/** A document's saved camera (settings.camera), or the default one. */
export function cameraViewOf(saved: { position: readonly number[]; target: readonly number[]; fov: number } | undefined): CameraView {
  if (!saved) return defaultCameraView();
  return { position: new Vector3().fromArray(saved.position), target: new Vector3().fromArray(saved.target), fov: saved.fov };
}

/** The sky-and-ground fill and the key light that casts the shadows. */
export function createStageLights(): Group {
  const lights = new Group();
  lights.name = 'Stage lights';
  lights.add(new HemisphereLight('#ffffff', '#8d8a80', 1.1));
  const key = new DirectionalLight('#ffffff', 2.2);
  key.position.set(4, 8, 5);
  key.castShadow = true;
  key.shadow.mapSize.set(1024, 1024);
  Object.assign(key.shadow.camera, { left: -8, right: 8, top: 8, bottom: -8 });
  key.shadow.camera.updateProjectionMatrix();
  lights.add(key);
  return lights;
}

export function stageBackground(): Color {
  return new Color(STAGE_BACKGROUND);
}

/** The renderer settings the viewport's react-three-fiber canvas has (its defaults plus shadows="percentage"). */
export function configureRenderer(renderer: WebGLRenderer): void {
  renderer.toneMapping = ACESFilmicToneMapping;
  renderer.outputColorSpace = SRGBColorSpace;
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = PCFShadowMap;
}
