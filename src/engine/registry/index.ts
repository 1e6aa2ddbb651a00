// The registry: every Action node and every Effect (preset) Sway knows. To add a stylization,
// write its module (see docs/adding-a-stylization.md) and add one line to EFFECTS (and, for a new
// Action node, one to ACTIONS). The document's enums, restore's validation, the library, the
// inspector's fields and the evaluation phases are all read from here.
import { z } from 'zod/mini';
import { arcAction } from './actions/arc';
import { bendAction } from './actions/bend';
import { motionPathAction } from './actions/motion-path';
import { rotateAction } from './actions/rotate';
import { scaleAction } from './actions/scale';
import { trailAction } from './actions/trail';
import { anticipationEffect } from './effects/anticipation';
import { arcEffect } from './effects/arc';
import { bendEffect } from './effects/bend';
import { customEffect } from './effects/custom';
import { followThroughEffect } from './effects/follow-through';
import { motionPathEffect } from './effects/motion-path';
import { rotateEffect } from './effects/rotate';
import { scaleEffect } from './effects/scale';
import { squashStretchEffect } from './effects/squash-stretch';
import { stagingEffect } from './effects/staging';
import type { ActionModule, EffectModule, FieldSpec } from './types';

/** paper §5.1.3: the Action nodes. */
export const ACTIONS = {
  motionPath: motionPathAction,
  rotate: rotateAction,
  scale: scaleAction,
  bend: bendAction,
  arc: arcAction,
  trail: trailAction,
} as const;

/** paper §4.2: the preset library, in the order the library shows it. */
export const EFFECTS = {
  motionPath: motionPathEffect,
  scale: scaleEffect,
  rotate: rotateEffect,
  bend: bendEffect,
  squashStretch: squashStretchEffect,
  followThrough: followThroughEffect,
  arc: arcEffect,
  staging: stagingEffect,
  anticipation: anticipationEffect,
  // paper §5.3: the Effect node's Custom type; not in the library's presets (PRESETS leaves it out).
  custom: customEffect,
} as const;

export type ActionType = keyof typeof ACTIONS;
export type Stylization = keyof typeof EFFECTS;
export const ACTION_TYPES = Object.keys(ACTIONS) as [ActionType, ...ActionType[]];
export const STYLIZATIONS = Object.keys(EFFECTS) as [Stylization, ...Stylization[]];

/** The parameters of an Action's clips, as its schema gives them. */
export type ActionParams<A extends ActionType> = z.infer<(typeof ACTIONS)[A]['params']>;

// Checked when the module loads, like the migration list: a mistyped registration fails at once.
for (const [key, module] of Object.entries(ACTIONS)) {
  if (module.type !== key) throw new Error(`registry: action "${key}" is registered under another name than its type "${module.type}"`);
}
for (const [key, module] of Object.entries(EFFECTS) as [string, EffectModule][]) {
  if (module.type !== key) throw new Error(`registry: effect "${key}" is registered under another name than its type "${module.type}"`);
  for (const action of [module.action, ...(module.actions ?? [])]) {
    if (!(action in ACTIONS)) throw new Error(`registry: effect "${key}" drives an unregistered action "${action}"`);
  }
}

export const isActionType = (value: unknown): value is ActionType => typeof value === 'string' && Object.hasOwn(ACTIONS, value);
export const isStylization = (value: unknown): value is Stylization => typeof value === 'string' && Object.hasOwn(EFFECTS, value);

/**
 * Whether a clip of `effect` running `action` does nothing without a motion path clip of its
 * target over it: its Effect says so, or it runs an Action that a preset needing a path drives
 * (a custom cluster on the Arc Deformation node needs one as arc does).
 */
export function needsMotionPath(effect: Stylization, action: ActionType): boolean {
  return effectModule(effect).needsMotionPath === true || Object.values(EFFECTS).some((e: EffectModule) => e.action === action && e.needsMotionPath === true);
}

/** Whether the Effect's curve rule builds on the Animation node's points (else the node's curve is not used). */
export function usesNodeCurve(effect: Stylization): boolean {
  const module = effectModule(effect);
  return module.custom === true || module.curveFromNode === true;
}

export function actionModule(type: ActionType): ActionModule {
  return ACTIONS[type] as unknown as ActionModule;
}

export function effectModule(type: Stylization): EffectModule {
  return EFFECTS[type] as unknown as EffectModule;
}

const paramSchemas = new Map<string, z.ZodMiniObject>();

/**
 * The schema a clip's parameters are validated against: the parameters of the Action its cluster
 * actually runs, and its Effect's own. Keyed by the Action, so a graph that swaps Bend for Rotate
 * keeps its clips, now with Rotate's parameters.
 */
export function clipParamsSchema(effect: Stylization, action: ActionType): z.ZodMiniObject {
  const key = `${effect}/${action}`;
  let schema = paramSchemas.get(key);
  if (!schema) {
    const module = effectModule(effect);
    schema = effectDrivesAction(effect, action) ? module.params : z.object({ ...actionModule(action).params.shape, ...module.params.shape });
    paramSchemas.set(key, schema);
  }
  return schema;
}

/** Whether the Effect computes its Action's parameters itself (EffectModule.actionParams). */
export function effectDrivesAction(effect: Stylization, action: ActionType): boolean {
  const module = effectModule(effect);
  return module.actionParams !== undefined && module.action === action;
}

/** The parameters the Action is prepared with, for a clip of `effect` running `action`. */
export function actionParamsOf(effect: Stylization, action: ActionType, params: Record<string, unknown>): Record<string, unknown> {
  return effectDrivesAction(effect, action) ? effectModule(effect).actionParams!(params) : params;
}

/** The inspector's fields for a clip of `effect` running `action`: the Action's, then the Effect's. */
export function clipFields(effect: Stylization, action: ActionType): readonly FieldSpec[] {
  const own = effectModule(effect).fields;
  return effectDrivesAction(effect, action) ? own : [...actionModule(action).fields, ...own];
}

/** Help text for the inspector: the Effect's, else its Action's. */
export function clipHelp(effect: Stylization, action: ActionType): string {
  return effectModule(effect).help || (effectDrivesAction(effect, action) ? '' : actionModule(action).help) || '';
}

/** Default parameters of a new clip: every parameter that has a default (a path is chosen when it is added). */
export function defaultClipParams(effect: Stylization, action: ActionType = effectModule(effect).action as ActionType): Record<string, unknown> {
  const defaults: Record<string, unknown> = {};
  const schema = clipParamsSchema(effect, action);
  for (const [key, field] of Object.entries(schema.shape)) {
    if (field instanceof z.ZodMiniDefault) defaults[key] = field.parse(undefined);
  }
  // The Effect's own defaults, where they fit the schema (they are written for its preset Action).
  for (const [key, value] of Object.entries(effectModule(effect).defaults ?? {})) {
    const field = schema.shape[key] as z.ZodMiniType | undefined;
    if (field?.safeParse(value).success) defaults[key] = value;
  }
  return defaults;
}
