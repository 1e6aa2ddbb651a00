// Validation messages are Sway's own words (zod/mini carries no locale): each issue a document can
// raise reads as "where: expected …, got …", never zod's generic "Invalid input".
import { describe, expect, it } from 'vitest';
import { z } from 'zod/mini';
import { formatIssue } from '../../src/io/issue-messages';

const firstMessage = (schema: z.ZodMiniType, value: unknown) => {
  const result = schema.safeParse(value, { reportInput: true });
  if (result.success) throw new Error('expected the value to be refused');
  return formatIssue(result.error.issues[0]!, ['params']);
};

describe('issue messages', () => {
  it('name the path, what was expected and what was there', () => {
    expect(firstMessage(z.object({ a: z.number() }), { a: 'x' })).toBe('params.a: expected a number, got "x"');
    expect(firstMessage(z.object({ a: z.number().check(z.positive()) }), { a: -3 })).toBe('params.a: expected a positive number, got -3');
    expect(firstMessage(z.object({ a: z.int() }), { a: 1.5 })).toBe('params.a: expected a whole number, got 1.5');
    expect(firstMessage(z.object({ a: z.array(z.number()).check(z.maxLength(2)) }), { a: [1, 2, 3] })).toBe('params.a: expected at most 2 items, got 3');
    expect(firstMessage(z.object({ a: z.enum(['x', 'y']) }), { a: 'z' })).toBe('params.a: expected "x" or "y", got "z"');
  });

  it('say why a record key is refused', () => {
    const params = z.record(z.string().check(z.maxLength(4)), z.number());
    expect(firstMessage(params, { abcdefg: 1 })).toBe('params.abcdefg: a name that is not allowed: expected at most 4 characters, got "abcdefg"');
  });

  it('keep a refinement’s own message', () => {
    const even = z.number().check(z.refine((v) => v % 2 === 0, 'expected an even number'));
    expect(firstMessage(z.object({ t: even }), { t: 3 })).toBe('params.t: expected an even number');
  });
});
