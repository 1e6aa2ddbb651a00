// The scene document: one plain-JSON value that holds everything a user authors.
// These zod schemas are both the TypeScript types and the validator used by io/restore.
import { z } from 'zod/mini';
import modelCatalog from './model-catalog.json';
import { shapeSchema } from './path-shapes';
import { id, vec3 } from './schema-parts';
import { ACTION_TYPES, STYLIZATIONS } from './registry';
import { HANDLE_TYPES } from './graph-handles';

export const SCENE_FORMAT = 'sway-scene';
export const SCENE_VERSION = 2;

/** Hard limits that keep a hostile document from exhausting memory or the frame budget. */
export const LIMITS = {
  objects: 500,
  groups: 200,
  paths: 500,
  pathPoints: 2000,
  graphs: 500,
  graphNodes: 64,
  tracks: 2000,
  clipsPerTrack: 2000,
  /** Clips in the whole scene: what the app serves responsively, and what Save's compact text keeps under the byte limit. */
  clips: 16_000,
  curvePoints: 64,
  nameLength: 120,
  durationSeconds: 3600,
  /** The shortest clip: shorter ones (1e-320 s, from a hand-edited file) would divide time by almost nothing. */
  minClipSeconds: 0.001,
} as const;

export const MODEL_NAMES = Object.keys(modelCatalog) as [string, ...string[]];

export { MAX_COORDINATE, AXES, CENTERS } from './schema-parts';
export type { Vec3, Axis, Center } from './schema-parts';
export { ACTION_TYPES, STYLIZATIONS, type ActionType, type Stylization } from './registry';
const finite = z.number();
const name = z.string().check(z.maxLength(LIMITS.nameLength));
const color = z.string().check(z.regex(/^#[0-9a-fA-F]{6}$/, 'expected a colour like "#ff8800"'));

/** `physical`: a motion path's hops timed by gravity (physical-timing.ts); on other clips, as slowInSlowOut. */
export const EASINGS = ['slowInSlowOut', 'slowIn', 'slowOut', 'none', 'physical'] as const;
export const DIRECTIONS = ['forward', 'reverse'] as const;
export type EasingMode = (typeof EASINGS)[number];

/** paper §4.2.1 and §4.2.3: parameters every clip has. */
export const easingSchema = z.object({
  mode: z._default(z.enum(EASINGS), 'slowInSlowOut'),
  startSpeed: z._default(z.number().check(z.minimum(0), z.maximum(10)), 1),
  endSpeed: z._default(z.number().check(z.minimum(0), z.maximum(10)), 1),
});

/** A clip's parameters: validated by io/restore against the Action its track's cluster runs. */
export type ClipParams = Record<string, unknown>;
export type Easing = z.infer<typeof easingSchema>;

export const clipSchema = z.object({
  id,
  start: z.number().check(z.minimum(0), z.maximum(LIMITS.durationSeconds)),
  duration: z.number().check(z.minimum(LIMITS.minClipSeconds), z.maximum(LIMITS.durationSeconds)),
  direction: z._default(z.enum(DIRECTIONS), 'forward'),
  easing: z._default(easingSchema, { mode: 'slowInSlowOut', startSpeed: 1, endSpeed: 1 }),
  // Validated by io/restore against the Action the track's cluster runs, which it resolves first.
  params: z._default(z.record(z.string(), z.unknown()), {}),
});
export type Clip = Omit<z.infer<typeof clipSchema>, 'params'> & { params: ClipParams };

export const trackSchema = z.object({
  id,
  target: z.object({ kind: z.enum(['object', 'group']), id }),
  stylization: z.enum(STYLIZATIONS),
  /** The node graph whose cluster runs this track's clips; null means the preset's own cluster. */
  graphId: z._default(z.nullable(id), null),
  muted: z._default(z.boolean(), false),
  clips: z.array(clipSchema).check(z.maxLength(LIMITS.clipsPerTrack)),
});
export type Track = Omit<z.infer<typeof trackSchema>, 'clips'> & { clips: Clip[] };

/** The `model` of an object whose model the user brought; its `custom` field says which. */
export const CUSTOM_MODEL = 'custom';

/** A .glb/.gltf the user added, kept in the browser (IndexedDB) under the SHA-256 of its bytes. */
export const customModelSchema = z.object({
  hash: z.string().check(z.regex(/^[0-9a-f]{64}$/, 'expected a SHA-256 in hex')),
  file: name,
  /** Model-space box of the normalised model: its lattice's box, and the placeholder's when it is missing. */
  min: vec3,
  max: vec3,
});
export type CustomModel = z.infer<typeof customModelSchema>;

export const objectSchema = z.object({
  id,
  name,
  model: z.enum([...MODEL_NAMES, CUSTOM_MODEL]),
  custom: z.optional(customModelSchema),
  position: z._default(vec3, [0, 0, 0]),
  /** Euler angles in degrees, XYZ order. */
  rotation: z._default(vec3, [0, 0, 0]),
  scale: z._default(z.tuple([z.number().check(z.positive(), z.maximum(1000)), z.number().check(z.positive(), z.maximum(1000)), z.number().check(z.positive(), z.maximum(1000))]), [1, 1, 1]),
  color: z._default(color, '#ffffff'),
  /** Hidden objects are not drawn; they still animate. (Added with a default: older documents read as shown.) */
  hidden: z._default(z.boolean(), false),
  /** Whether it takes part in collisions and gets event markers (paper §4.1). Added with a default: older documents read as colliders. */
  collider: z._default(z.boolean(), true),
}).check(z.superRefine((object, context) => {
  if (object.model === CUSTOM_MODEL && !object.custom) {
    context.addIssue({ code: 'custom', path: ['custom'], message: 'a custom model needs its hash, file name and box', input: undefined });
  } else if (object.custom) {
    for (let axis = 0; axis < 3; axis++) {
      if (!(object.custom.max[axis]! > object.custom.min[axis]!)) {
        context.addIssue({ code: 'custom', path: ['custom', 'max', axis], message: 'expected the box to be larger than its min', input: object.custom.max[axis] });
      }
    }
  }
}));
export type SceneObject = z.infer<typeof objectSchema>;

export const groupSchema = z.object({ id, name, members: z.array(id).check(z.maxLength(LIMITS.objects)) });
export type Group = z.infer<typeof groupSchema>;

export const pathSchema = z.object({
  id,
  name,
  points: z.array(vec3).check(z.minLength(2), z.maxLength(LIMITS.pathPoints)),
  /** paper §4.1: 0 makes straight segments between vertices. */
  smoothness: z._default(z.number().check(z.minimum(0), z.maximum(1)), 0.5),
  closed: z._default(z.boolean(), false),
  /**
   * Indices of the vertices that are corners (sharp whatever the Smoothness: a bounce's contacts);
   * the others are smooth. Absent or empty: every vertex is smooth.
   */
  corners: z.optional(z.array(z.int().check(z.minimum(0), z.maximum(LIMITS.pathPoints - 1))).check(z.maxLength(LIMITS.pathPoints))),
  /**
   * paper §4.1: a parametric shape whose parameters generate `points` (io/restore regenerates
   * them); absent for a freeform path. Version-1 documents without it read as freeform.
   */
  shape: z.optional(shapeSchema),
}).check(z.superRefine((path, context) => {
  path.corners?.forEach((corner, i) => {
    if (corner >= path.points.length) context.addIssue({ code: 'custom', path: ['corners', i], message: `expected a vertex index below ${path.points.length} (the path has ${path.points.length} vertices)`, input: corner });
  });
}));
export type MotionPath = z.infer<typeof pathSchema>;

/** paper §5.1.1: a point of the Bézier/Hermite animation curve, with Unity AnimationCurve tangent semantics. */
export const curvePointSchema = z.object({
  time: z.number().check(z.minimum(0), z.maximum(1)),
  value: z.number().check(z.minimum(-1000), z.maximum(1000)),
  inTangent: z._default(z.number().check(z.minimum(-1e4), z.maximum(1e4)), 0),
  outTangent: z._default(z.number().check(z.minimum(-1e4), z.maximum(1e4)), 0),
});
export type CurvePoint = z.infer<typeof curvePointSchema>;

const nodePosition = z._default(z.object({ x: finite, y: finite }), { x: 0, y: 0 });
export const graphNodeSchema = z.discriminatedUnion('kind', [
  z.object({ id, kind: z.literal('animation'), position: nodePosition, curve: z.array(curvePointSchema).check(z.minLength(2), z.maxLength(LIMITS.curvePoints)) }),
  z.object({ id, kind: z.literal('action'), position: nodePosition, action: z.enum(ACTION_TYPES) }),
  /** Its Stylization Type: a preset's, or Custom (paper §5.3). */
  z.object({ id, kind: z.literal('effect'), position: nodePosition, stylization: z.enum(STYLIZATIONS) }),
]);
export type GraphNodeKind = GraphNode['kind'];

/** An edge from a node's output handle to another's input handle of the same type (graph-handles.ts). */
export const graphEdgeSchema = z.object({ id, source: id, target: id, sourceHandle: z.enum(HANDLE_TYPES), targetHandle: z.enum(HANDLE_TYPES) });
export type GraphEdge = z.infer<typeof graphEdgeSchema>;
export type GraphNode = z.infer<typeof graphNodeSchema>;

export const graphSchema = z.object({
  id,
  name,
  nodes: z.array(graphNodeSchema).check(z.maxLength(LIMITS.graphNodes)),
  edges: z.array(graphEdgeSchema).check(z.maxLength(LIMITS.graphNodes * 4)),
});
export type NodeGraph = z.infer<typeof graphSchema>;

/** Where the scene is seen from when it opens, in the editor, an export or the player. */
export const cameraSchema = z.object({
  position: vec3,
  target: vec3,
  /** Vertical field of view, degrees. */
  fov: z.number().check(z.minimum(10), z.maximum(120)),
});
export type SavedCamera = z.infer<typeof cameraSchema>;

export const sameCamera = (a: SavedCamera, b: SavedCamera) =>
  a.fov === b.fov && a.position.every((v, i) => v === b.position[i]) && a.target.every((v, i) => v === b.target[i]);

export const settingsSchema = z.object({
  fps: z._default(z.int().check(z.minimum(1), z.maximum(240)), 30),
  duration: z._default(z.number().check(z.positive(), z.maximum(LIMITS.durationSeconds)), 4),
  camera: z.optional(cameraSchema),
});

export const sceneSchema = z.object({
  format: z.literal(SCENE_FORMAT),
  version: z.literal(SCENE_VERSION),
  name: z._default(name, 'Untitled'),
  settings: z._default(settingsSchema, { fps: 30, duration: 4 }),
  objects: z.array(objectSchema).check(z.maxLength(LIMITS.objects)),
  groups: z._default(z.array(groupSchema).check(z.maxLength(LIMITS.groups)), []),
  paths: z._default(z.array(pathSchema).check(z.maxLength(LIMITS.paths)), []),
  graphs: z._default(z.array(graphSchema).check(z.maxLength(LIMITS.graphs)), []),
  tracks: z._default(z.array(trackSchema).check(z.maxLength(LIMITS.tracks)), []),
});

export type SceneSettings = z.infer<typeof settingsSchema>;
export type SceneDoc = Omit<z.infer<typeof sceneSchema>, 'tracks'> & { tracks: Track[] };
