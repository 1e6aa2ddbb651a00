// Numeric ranges of the inspector's fields, read from the zod schemas that validate documents so
// the two never disagree. Timing ranges come from the clip schema (a clip lasts at least a frame).
import { z } from 'zod/mini';
import { clipSchema, easingSchema } from '../../engine/schema';

export interface Range {
  min: number;
  max: number;
}

const UNBOUNDED: Range = { min: -Infinity, max: Infinity };

/** The number schema inside defaults and optionals (a tuple's first item, for a vector), or null. */
export function numberSchemaOf(schema: z.ZodMiniType): z.ZodMiniNumber | null {
  let inner: z.ZodMiniType = schema;
  while (inner instanceof z.ZodMiniDefault || inner instanceof z.ZodMiniOptional) inner = inner.def.innerType as z.ZodMiniType;
  if (inner instanceof z.ZodMiniTuple) inner = inner.def.items[0] as z.ZodMiniType;
  return inner instanceof z.ZodMiniNumber ? inner : null;
}

/** The range of a number schema, or of a tuple's first item, looking through defaults: its checks folded. */
export function rangeOf(schema: z.ZodMiniType): Range {
  const number = numberSchemaOf(schema);
  if (!number) return UNBOUNDED;
  let min = -Infinity;
  let max = Infinity;
  // A format (z.int()) is its own first check, as zod runs it.
  const checks = number._zod.traits.has('$ZodCheck') ? [number, ...(number._zod.def.checks ?? [])] : (number._zod.def.checks ?? []);
  for (const check of checks) {
    const def = check._zod.def as { check: string; value?: unknown; format?: string };
    if (def.check === 'greater_than' && typeof def.value === 'number') min = Math.max(min, def.value);
    else if (def.check === 'less_than' && typeof def.value === 'number') max = Math.min(max, def.value);
    else if (def.check === 'number_format' && def.format === 'safeint') {
      min = Math.max(min, Number.MIN_SAFE_INTEGER);
      max = Math.min(max, Number.MAX_SAFE_INTEGER);
    }
  }
  return { min, max };
}

/** Whether a number schema takes whole numbers only (z.int()). */
export const isWholeNumber = (schema: z.ZodMiniNumber) => (schema._zod.def as { format?: string }).format === 'safeint';

/** The range of a clip parameter in its cluster's schema (each component, for a vector). */
export function paramRange(schema: z.ZodMiniObject, key: string): Range {
  const field = (schema.shape as Record<string, z.ZodMiniType>)[key];
  return field ? rangeOf(field) : UNBOUNDED;
}

export const SPEED_RANGE = rangeOf(easingSchema.shape.startSpeed);
export const START_RANGE = rangeOf(clipSchema.shape.start);

/** Duration: one frame (rounded up to a millisecond, so the message's number is itself valid) up to the schema's maximum. */
export function durationRange(fps: number): Range {
  return { min: Math.ceil(1000 / fps) / 1000, max: rangeOf(clipSchema.shape.duration).max };
}

/** How numbers appear in fields: at most three decimals, no "-0". */
export function formatNumber(value: number): string {
  const rounded = Number(value.toFixed(3));
  return String(Object.is(rounded, -0) ? 0 : rounded);
}

export function rangeMessage({ min, max }: Range): string {
  if (Number.isFinite(min) && Number.isFinite(max)) return `Enter a number from ${formatNumber(min)} to ${formatNumber(max)}`;
  if (Number.isFinite(min)) return `Enter a number of at least ${formatNumber(min)}`;
  if (Number.isFinite(max)) return `Enter a number of at most ${formatNumber(max)}`;
  return 'Enter a number';
}

/** The typed number, or null when the text is not a finite number. */
export function parseNumber(text: string): number | null {
  const trimmed = text.trim().replace(/^\u2212/, '-');
  if (trimmed === '') return null;
  const value = Number(trimmed);
  return Number.isFinite(value) ? value : null;
}
