// A scene drawn without the editor: the document's objects in their FFD materials, their staging
// trails and the stage's lights, rendered at any size and any time. The exports draw their frames
// with it (frame n at t = n / fps), and the player mounts it in a page. The viewport builds the
// same meshes from the same parts (object-look, models, stage), so the same t gives the same picture.
import { Color, Mesh, Scene, WebGLRenderer, type BufferGeometry, type PerspectiveCamera } from 'three';
import { modelBox } from '../engine/compile';
import { evaluate } from '../engine/evaluate';
import { objectBox } from '../engine/model-box';
import type { SceneDoc, SceneObject } from '../engine/schema';
import type { ImportedModel } from '../io/model-import';
import { bundledGeometry } from './built-models';
import { MeshRegistry } from './mesh-registry';
import { placeholderGeometry } from './models';
import { bundledLook, customLook, disposeLook, type ObjectLook } from './object-look';
import { cameraFor, configureRenderer, frame, createStageLights, defaultCameraView, stageBackground, type CameraView } from './stage';
import { createTrailMaterial } from './trail-material';

/** What fills the picture behind the objects. */
export type Background = { kind: 'stage' } | { kind: 'color'; color: string } | { kind: 'transparent' };

export interface SceneRendererOptions {
  width: number;
  height: number;
  /** Draw into this canvas (the player's); by default the renderer makes its own. */
  canvas?: HTMLCanvasElement;
  background?: Background;
  camera?: CameraView;
  pixelRatio?: number;
  /** A brought model's parsed file by content hash; without it (or when it has none) a grey box stands in. */
  customModel?: (hash: string) => Promise<ImportedModel | undefined>;
}

interface Built {
  mesh: Mesh;
  look: ObjectLook;
  ownsGeometry: boolean;
}

export class SceneRenderer {
  readonly canvas: HTMLCanvasElement;
  readonly scene = new Scene();
  private readonly renderer: WebGLRenderer;
  private readonly registry = new MeshRegistry();
  private readonly built: Built[] = [];
  private readonly camera: PerspectiveCamera;
  private view: CameraView;
  private width: number;
  private height: number;

  private constructor(
    private doc: SceneDoc,
    options: SceneRendererOptions,
  ) {
    this.width = options.width;
    this.height = options.height;
    this.renderer = new WebGLRenderer({ canvas: options.canvas, antialias: true, alpha: true, preserveDrawingBuffer: true, powerPreference: 'high-performance' });
    configureRenderer(this.renderer);
    this.renderer.setPixelRatio(options.pixelRatio ?? 1);
    this.renderer.setSize(this.width, this.height, false);
    this.canvas = this.renderer.domElement;
    this.view = options.camera ?? defaultCameraView();
    this.camera = cameraFor(this.view, this.width, this.height);
    this.setBackground(options.background ?? { kind: 'stage' });
    this.scene.add(createStageLights());
  }

  /** Builds the scene's meshes (loading their models), ready to draw any frame. */
  static async create(doc: SceneDoc, options: SceneRendererOptions): Promise<SceneRenderer> {
    const renderer = new SceneRenderer(doc, options);
    try {
      await Promise.all(doc.objects.map((object) => renderer.addObject(object, options)));
    } catch (error) {
      renderer.dispose();
      throw error;
    }
    return renderer;
  }

  /** Draws the scene at time `t` (seconds): the engine's poses, written into the meshes, then rendered. */
  renderAt(t: number): void {
    this.registry.applyPoses(evaluate(this.doc, t), t);
    this.renderer.render(this.scene, this.camera);
  }

  /** Plays another version of the same scene (the objects must be the same). */
  setDocument(doc: SceneDoc): void {
    this.doc = doc;
  }

  setSize(width: number, height: number): void {
    this.width = width;
    this.height = height;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  setCamera(view: CameraView): void {
    this.view = view;
    frame(this.camera, view, this.width, this.height);
  }

  /** The camera drawing the frames (the player's orbit moves it). */
  get activeCamera(): PerspectiveCamera {
    return this.camera;
  }

  setBackground(background: Background): void {
    if (background.kind === 'transparent') {
      this.scene.background = null;
      this.renderer.setClearColor(0x000000, 0);
    } else {
      this.scene.background = background.kind === 'color' ? new Color(background.color) : stageBackground();
      this.renderer.setClearColor(0x000000, 1);
    }
  }

  dispose(): void {
    for (const { look, mesh, ownsGeometry } of this.built) {
      disposeLook(look);
      for (const child of mesh.children) ((child as Mesh).material as { dispose(): void }).dispose();
      if (ownsGeometry) mesh.geometry.dispose();
    }
    this.built.length = 0;
    this.renderer.dispose();
    // Browsers keep only a few WebGL contexts alive: give this one back now, not at collection.
    this.renderer.forceContextLoss();
  }

  private async addObject(object: SceneObject, { customModel }: SceneRendererOptions): Promise<void> {
    let geometry: BufferGeometry;
    let look: ObjectLook;
    let ownsGeometry = false;
    if (object.model === 'custom' && object.custom) {
      const box = objectBox(object);
      const model = (await customModel?.(object.custom.hash).catch(() => undefined)) ?? null;
      look = customLook(box, model);
      geometry = model ? model.geometry : placeholderGeometry(box);
      ownsGeometry = !model;
    } else {
      geometry = bundledGeometry(object.model);
      look = bundledLook(modelBox(object.model), object.color);
    }
    const mesh = new Mesh(geometry, look.surfaces.length === 1 ? look.surfaces[0] : look.surfaces);
    mesh.name = object.name;
    mesh.customDepthMaterial = look.depth;
    mesh.castShadow = object.model !== 'floor';
    mesh.receiveShadow = true;
    mesh.visible = !object.hidden;
    if (object.model !== 'floor') {
      const trail = createTrailMaterial(look.uniforms);
      const trailMesh = new Mesh(geometry, trail.material);
      Object.assign(trailMesh, { visible: false, frustumCulled: false, renderOrder: 1 });
      mesh.add(trailMesh);
      this.registry.attachTrail(object.id, trailMesh, trail.uniforms);
    }
    this.registry.attach(object.id, mesh, look.uniforms);
    this.scene.add(mesh);
    this.built.push({ mesh, look, ownsGeometry });
  }
}
