// The shape of the stylization registry (paper §5.1): an Action module per Action node and an
// Effect module per preset. Everything else — the document's enums, restore's validation, the
// library and the inspector's fields — is derived from the modules registered in index.ts.
import type { Quaternion, Vector3 } from 'three';
import type { z } from 'zod/mini';
import type { PackedCurve } from '../curve';
import type { LatticeBox } from '../ffd';
import type { LatticeAccumulator } from '../lattice-accumulator';
import type { BakedPath } from '../path';
import type { Clip, CurvePoint, Track } from '../schema';
import type { Pose } from '../pose';

/**
 * When an Action runs within a frame. Transforms come first and record the motion context that
 * the lattice writers read (follow through reads the speed, arc the path); shader Actions (the
 * motion trail) write the pose's render state last, after the lattice.
 */
export type Phase = 'position' | 'orientation' | 'lattice' | 'shader';
export const PHASE_ORDER: Readonly<Record<Phase, number>> = { position: 0, orientation: 1, lattice: 2, shader: 3 };

/**
 * What a track contributes outside its clips. Before its first clip a track contributes nothing
 * (rest for deformers, no override for transforms); between and after clips it holds the last
 * clip's end state, or goes back to rest.
 */
export interface HoldPolicy {
  after: 'hold' | 'rest';
}
export const HOLD_END: HoldPolicy = { after: 'hold' };

/** Where the object is and how it moves at t: written in the transform phases, read by later ones. */
export interface MotionContext {
  /** World position after the motion path (the base position when there is none). */
  position: Vector3;
  /** World velocity in units per second, from the curve's and the path's derivatives at t. */
  velocity: Vector3;
  /** Unit tangent of the path at the object's progress (zero without a motion path). */
  tangent: Vector3;
  /** The motion path placing the object, and its progress on it. */
  path: BakedPath | null;
  progress: number;
  /** The placing clip's precedence among the object's motion path tracks (motion-path.ts), −∞ before any. */
  placedBy: number;
  /**
   * The Animation curve of the motion path clip placing the object and its local time (flipped
   * for Reverse), for Actions that take the motion path's time (paper Figure 6: staging).
   */
  curve: PackedCurve | null;
  local: number;
}

/** One object's state within an evaluation; preallocated, reset at the start of every frame. */
export interface ObjectFrame {
  pose: Pose;
  box: LatticeBox;
  /** The object's own rotation and scale (before any clip). */
  baseQuaternion: Quaternion;
  baseScale: Vector3;
  motion: MotionContext;
  /** paper §4.2.2 Is Rotate To Path: the rotation aligning the object's axis to the path. */
  align: Quaternion;
  /** Rotate clips, composed in track order, applied in the object's own frame. */
  spin: Quaternion;
  lattice: LatticeAccumulator;
}

/**
 * The clip a track is at, at time t. Numbers reach the Actions through this object rather than as
 * arguments: a double passed to a call the engine cannot inline is boxed, one allocation per call.
 */
export interface TrackSample {
  /** The Animation node's output at `local`: the progress the Action applies. */
  progress: number;
  /** d progress / dt, for Actions that declare `usesProgressRate` (else 0). */
  progressRate: number;
  /** Index of the clip in its track (sorted by start). */
  clip: number;
  /** Local time in [0, 1], flipped for Reverse clips (paper §4.2.1). */
  local: number;
  /** d local / dt: ±1 / duration inside the clip, 0 while a clip's end is held. */
  localRate: number;
  /** The clip's start and end, in scene seconds. */
  start: number;
  end: number;
  /** The Animation node's curve for this clip (after its Effect's rewrites). */
  curve: PackedCurve;
}

/** What an Action's compile-time `prepare` knows about the object it will drive. */
export interface PrepareTarget {
  box: LatticeBox;
  /** The object's base rotation (its own axes in the world). */
  rotation: Quaternion;
  /**
   * For a track on a group: where this member rests relative to the group's centre (the mean of
   * its members' positions), so an Action that places the group moves it as a whole. Null for a
   * track on one object.
   */
  groupOffset: Vector3 | null;
  path(id: string): BakedPath | null;
}

/** An inspector field of a parameter; its range comes from the parameter's schema. */
export type FieldSpec = {
  key: string;
  label: string;
  /** Shown only when this holds for the clip's parameters (e.g. a freeform point). */
  when?: (params: Readonly<Record<string, unknown>>) => boolean;
} & (
  | { kind: 'select'; options: readonly { value: string; label: string }[] }
  | { kind: 'vec3'; unit?: string }
  | { kind: 'slider'; step: number; unit?: string }
  | { kind: 'checkbox' }
  /** A '#rrggbb' colour. */
  | { kind: 'color' }
  /** One of the scene's motion paths. */
  | { kind: 'path' }
);

/** paper §5.1.3: an Action node. */
export interface ActionModule<Schema extends z.ZodMiniObject = z.ZodMiniObject, Prepared = unknown> {
  readonly type: string;
  /** The node's name in the graph, e.g. "Bend Deformation". */
  readonly label: string;
  readonly phase: Phase;
  readonly hold: HoldPolicy;
  /** Whether `apply` reads `sample.progressRate` (the motion path, for the velocity). */
  readonly usesProgressRate?: boolean;
  /** Its parameters with their defaults and ranges; clips of a cluster running it are validated by this. */
  readonly params: Schema;
  readonly fields: readonly FieldSpec[];
  /** Shown under its fields in the inspector. */
  readonly help?: string;
  /** Compile time, once per clip and target object. */
  prepare(params: z.infer<Schema>, target: PrepareTarget): Prepared;
  /** Per frame: applies the clip at `sample.progress` to one object. Allocation-free. */
  apply(prepared: Prepared, sample: TrackSample, frame: ObjectFrame): void;
}

/** What an Effect's curve rule reads (phase 0, at compile time). */
export interface CurveInput {
  /** The Animation node's points. */
  points: readonly CurvePoint[];
  clip: Clip;
  /** The clips of its track, sorted by start, and the clip's index among them. */
  siblings: readonly Clip[];
  index: number;
  /** The baked path of a path id (null when there is none), for curves timed by their path. */
  pathOf(id: unknown): BakedPath | null;
}

/** A clip's Animation curve during phase 0, open to rewriting by other tracks' Effects. */
export interface CurveSite {
  track: Track;
  action: string;
  clip: Clip;
  /** The curve's points, sorted by time; a rewrite replaces them. */
  points: CurvePoint[];
}

/** paper §5.1.2: an Effect node, i.e. a preset stylization of the library. */
export interface EffectModule<Schema extends z.ZodMiniObject = z.ZodMiniObject> {
  readonly type: string;
  readonly label: string;
  /** One line for the library panel. */
  readonly description: string;
  /** An SVG path in a 20 × 20 box, drawn as a line icon. */
  readonly icon: string;
  /** Its clips' colour on the timeline. */
  readonly color: string;
  /** A clip's name on the timeline when it depends on its parameters (the label otherwise). */
  clipName?(params: Readonly<Record<string, unknown>>): string;
  /** The Action node its preset cluster connects. */
  readonly action: string;
  /** Parameters of its own, beside its Action's (none for the basic manipulations). */
  readonly params: Schema;
  /** Defaults of a new clip that differ from the schemas' (e.g. anticipation bends backwards). */
  readonly defaults?: Readonly<Record<string, unknown>>;
  /**
   * Actions the inspector offers to switch its cluster to (paper §5.2 anticipation: Bend, Scale
   * or Rotate); the switch gives the track a graph of its own with that Action node.
   */
  readonly actions?: readonly string[];
  readonly fields: readonly FieldSpec[];
  /** paper §5.2: the preset's rule for its Animation curve (Slow-in and slow-out sets the end tangents). */
  curve(input: CurveInput): readonly CurvePoint[];
  /**
   * paper §5.1.2: an Effect node may compute its Action's parameters from the clip's ("calls on
   * the connected nodes"). When it does, a clip running its own Action stores only the Effect's
   * parameters and the inspector shows only the Effect's fields.
   */
  actionParams?(params: z.infer<Schema>): Record<string, unknown>;
  /**
   * Phase 0, after every clip's own curve is built: rewrites curves of other tracks (squash and
   * stretch adds pauses to the motion paths it overlaps, §5.2). `mine` are this Effect's sites.
   */
  rewriteCurves?(mine: readonly CurveSite[], all: readonly CurveSite[]): void;
  /** Shown under its fields in the inspector. */
  readonly help?: string;
  /** Its clips do nothing without a motion path clip of the same target over them (arc, staging). */
  readonly needsMotionPath?: boolean;
  /** paper §5.3: the Custom Stylization Type (its curve is the node's as drawn; not a library preset). */
  readonly custom?: boolean;
  /** Whether `curve` builds on the Animation node's points (Easing on the ends); the graph edits them only then. */
  readonly curveFromNode?: boolean;
}

/**
 * Every Action module gets the same object shape (optional fields filled in, one key order), so
 * the frame loop's `track.action.apply` is a monomorphic load rather than a megamorphic one.
 */
export function defineAction<Schema extends z.ZodMiniObject, Prepared>(module: ActionModule<Schema, Prepared>): ActionModule<Schema, Prepared> {
  return {
    type: module.type,
    label: module.label,
    phase: module.phase,
    hold: module.hold,
    usesProgressRate: module.usesProgressRate ?? false,
    params: module.params,
    fields: module.fields,
    help: module.help ?? '',
    prepare: module.prepare,
    apply: module.apply,
  };
}

export function defineEffect<Schema extends z.ZodMiniObject>(module: EffectModule<Schema>): EffectModule<Schema> {
  return module;
}
