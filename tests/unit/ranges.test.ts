// The inspector's field ranges are read from the schemas that validate documents (ui/fields/ranges.ts).
import { describe, expect, it } from 'vitest';
import { z } from 'zod/mini';
import { clipParamsSchema } from '../../src/engine/registry';
import { settingsSchema } from '../../src/engine/schema';
import { durationRange, isWholeNumber, paramRange, rangeOf, SPEED_RANGE, START_RANGE } from '../../src/ui/fields/ranges';

describe('field ranges from the schemas', () => {
  it('reads a parameter’s bounds through its default', () => {
    expect(paramRange(clipParamsSchema('bend', 'bend'), 'bendFactor')).toEqual({ min: -10, max: 10 });
    expect(paramRange(clipParamsSchema('squashStretch', 'scale'), 'stretchFactor')).toEqual({ min: 0.1, max: 5 });
    // A vector's components share one range.
    expect(paramRange(clipParamsSchema('scale', 'scale'), 'endScale')).toEqual({ min: 0.01, max: 100 });
    expect(paramRange(clipParamsSchema('bend', 'bend'), 'noSuchParameter')).toEqual({ min: -Infinity, max: Infinity });
  });

  it('reads the clip’s timing and easing bounds', () => {
    expect(SPEED_RANGE).toEqual({ min: 0, max: 10 });
    expect(START_RANGE).toEqual({ min: 0, max: 3600 });
    expect(durationRange(30)).toEqual({ min: 0.034, max: 3600 });
  });

  it('folds whole numbers and exclusive bounds', () => {
    const fps = settingsSchema.shape.fps;
    expect(rangeOf(fps)).toEqual({ min: 1, max: 240 });
    expect(rangeOf(z.int())).toEqual({ min: Number.MIN_SAFE_INTEGER, max: Number.MAX_SAFE_INTEGER });
    expect(isWholeNumber(z.int())).toBe(true);
    expect(isWholeNumber(z.number())).toBe(false);
    expect(rangeOf(z.number().check(z.positive(), z.maximum(5)))).toEqual({ min: 0, max: 5 });
    expect(rangeOf(z.string())).toEqual({ min: -Infinity, max: Infinity });
  });
});
