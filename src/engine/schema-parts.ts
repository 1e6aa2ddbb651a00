// The building blocks of the document schema, shared by schema.ts and the Action and Effect
// modules of the registry (which declare their own parameter schemas from them).
import { z } from 'zod/mini';

/** Scene coordinates: finite and bounded, so splines and lattices stay finite too. */
export const MAX_COORDINATE = 1e5;
export const coordinate = z.number().check(z.minimum(-MAX_COORDINATE), z.maximum(MAX_COORDINATE));
export const vec3 = z.tuple([coordinate, coordinate, coordinate]);
export const id = z.string().check(z.minLength(1), z.maxLength(64));

export const AXES = ['+X', '-X', '+Y', '-Y', '+Z', '-Z'] as const;
export const CENTERS = ['topCenter', 'center', 'bottomCenter', 'freeform'] as const;

export type Vec3 = z.infer<typeof vec3>;
export type Axis = (typeof AXES)[number];
export type Center = (typeof CENTERS)[number];

/** A vector whose three components share one range, e.g. a scale factor per axis. */
export function rangedVec3(min: number, max: number) {
  const component = z.number().check(z.minimum(min), z.maximum(max));
  return z.tuple([component, component, component]);
}

/** A colour as the colour picker gives it. */
export const hexColor = z.string().check(z.regex(/^#[0-9a-fA-F]{6}$/, 'expected a colour like "#ff8800"'));
