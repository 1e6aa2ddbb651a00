// Turns zod issues into one-line messages that name the JSON path, e.g.
// `tracks[2].clips[0].duration: expected a positive number, got -3`.
import type { z } from 'zod/mini';

export type JsonPath = ReadonlyArray<PropertyKey>;

export function formatPath(path: JsonPath): string {
  let out = '';
  for (const key of path) {
    if (typeof key === 'number') out += `[${key}]`;
    else out += out === '' ? String(key) : `.${String(key)}`;
  }
  return out || '(document)';
}

export function describeValue(value: unknown): string {
  if (value === undefined) return 'nothing';
  if (value === null) return 'null';
  if (typeof value === 'number') return String(value);
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
  if (typeof value === 'boolean') return String(value);
  if (Array.isArray(value)) return `a list of ${value.length}`;
  if (typeof value === 'object') return 'an object';
  return typeof value;
}

const TYPE_NAMES: Record<string, string> = {
  number: 'a number',
  int: 'a whole number',
  string: 'text',
  boolean: 'true or false',
  object: 'an object',
  array: 'a list',
  tuple: 'a list',
  record: 'an object',
};

type Issue = z.core.$ZodIssue & { input?: unknown };

function bound(issue: { minimum?: unknown; maximum?: unknown; inclusive?: boolean; origin?: string }, small: boolean): string {
  const limit = Number(small ? issue.minimum : issue.maximum);
  if (issue.origin === 'array') return small ? `at least ${limit} items` : `at most ${limit} items`;
  if (issue.origin === 'string') return small ? (limit === 1 ? 'non-empty text' : `at least ${limit} characters`) : `at most ${limit} characters`;
  if (small && limit === 0 && !issue.inclusive) return 'a positive number';
  return `a number ${small ? (issue.inclusive ? '≥' : '>') : issue.inclusive ? '≤' : '<'} ${limit}`;
}

function got(issue: Issue): string {
  if (Array.isArray(issue.input) && (issue.code === 'too_small' || issue.code === 'too_big')) {
    return `got ${issue.input.length}`;
  }
  return `got ${describeValue(issue.input)}`;
}

/** What is wrong, without where: `expected a positive number, got -3`. */
export function issueText(issue: Issue): string {
  switch (issue.code) {
    case 'invalid_type': {
      const received = (issue as { received?: string }).received;
      const value = received === 'NaN' || received === 'Infinity' || received === '-Infinity' ? received : describeValue(issue.input);
      return `expected ${TYPE_NAMES[issue.expected] ?? issue.expected}, got ${value}`;
    }
    case 'too_small':
      return `expected ${bound(issue, true)}, ${got(issue)}`;
    case 'too_big':
      return `expected ${bound(issue, false)}, ${got(issue)}`;
    case 'invalid_value':
      return `expected ${issue.values.map((v) => JSON.stringify(v)).join(' or ')}, ${got(issue)}`;
    case 'invalid_union': {
      const options = (issue as { options?: unknown[] }).options;
      if (options) return `expected ${options.map((v) => JSON.stringify(v)).join(' or ')}, ${got(issue)}`;
      return issue.message;
    }
    case 'invalid_key':
      // A record's key (a parameter's name) that its schema refuses.
      return `a name that is not allowed: ${issue.issues.map((inner) => issueText(inner as Issue)).join('; ')}`;
    case 'invalid_format':
      return `${issue.message}, ${got(issue)}`;
    case 'not_multiple_of':
      return `expected a whole number, ${got(issue)}`;
    // Refinements, each with its own message (zod/mini carries no locale, so nothing else reaches here in words).
    default:
      return issue.message;
  }
}

export function formatIssue(issue: Issue, prefix: JsonPath = []): string {
  return `${formatPath([...prefix, ...issue.path])}: ${issueText(issue)}`;
}

/** One problem line for an element that failed: its first issue, and how many more there were. */
export function formatProblem(error: { issues: readonly Issue[] }, where: JsonPath): string {
  const [first, ...rest] = error.issues;
  const more = rest.length ? ` (and ${rest.length} more problem${rest.length === 1 ? '' : 's'})` : '';
  return `${formatIssue(first!, where)}${more}`;
}

/** How a dropped element is named: its kind, and its id when it has one (`clip "c-3"`). */
export function elementLabel(kind: string, raw: unknown): string {
  const id = (raw as { id?: unknown } | null)?.id;
  return typeof raw === 'object' && raw !== null && typeof id === 'string' ? `${kind} "${id.slice(0, 64)}"` : kind;
}
