// Where JSON text goes wrong, for the message a user reads: JSON.parse reads fast but its errors
// often give no position ("Unexpected token 'N', ..."), so after it fails, jsonc-parser (VS Code's
// scanner) reads the text again, strictly, to find the first error's offset. jsonc-parser recurses,
// so text that nests too deep for it is read only up to where it does.
import { parse, printParseErrorCode, type ParseError } from 'jsonc-parser';
import { excessNestingOffset, MAX_JSON_TEXT_DEPTH } from './json-depth';

const REASONS: Record<string, string> = {
  InvalidNumberFormat: 'a malformed number',
  PropertyNameExpected: 'a property name in double quotes was expected',
  ValueExpected: 'a value was expected',
  ColonExpected: 'a colon was expected',
  CommaExpected: 'a comma was expected',
  CloseBraceExpected: 'a closing } was expected',
  CloseBracketExpected: 'a closing ] was expected',
  EndOfFileExpected: 'there is more text after the end of the document',
  InvalidCommentToken: 'comments are not allowed',
  UnexpectedEndOfComment: 'comments are not allowed',
  UnexpectedEndOfString: 'a string does not end',
  UnexpectedEndOfNumber: 'a number does not end',
  InvalidUnicode: 'a malformed \\u escape',
  InvalidEscapeCharacter: 'a malformed escape in a string',
  InvalidCharacter: 'a control character inside a string',
};

/** Line and column (from 1) of `offset` in `text`. */
export function lineAndColumn(text: string, offset: number): { line: number; column: number } {
  let line = 1, lineStart = 0;
  for (let i = text.indexOf('\n'); i !== -1 && i < offset; i = text.indexOf('\n', i + 1)) {
    line++;
    lineStart = i + 1;
  }
  return { line, column: offset - lineStart + 1 };
}

/** Why `text` (which JSON.parse refused with `fallback`) is not JSON, and where: "unexpected NaN at line 3, column 12 …". */
export function describeJsonError(text: string, fallback: string): string {
  const tooDeep = excessNestingOffset(text);
  const first = firstParseError(tooDeep === -1 ? text : text.slice(0, tooDeep));
  // Cut short, the text also ends where it was cut: only an error before the cut is its own.
  if (tooDeep !== -1 && (!first || first.offset >= tooDeep)) return `nested more than ${MAX_JSON_TEXT_DEPTH} levels deep ${where(text, tooDeep)}`;
  if (!first) return fallback;
  const code = printParseErrorCode(first.error);
  if (code === 'InvalidSymbol') {
    const token = /^[^\s,:[\]{}"]{1,24}/.exec(text.slice(first.offset))?.[0] ?? text.charAt(first.offset);
    const hint = /^-?(NaN|Infinity)$/.test(token) ? ' (JSON has no NaN or Infinity: write a number)' : '';
    return `unexpected ${JSON.stringify(token)} ${where(text, first.offset)}${hint}`;
  }
  return `${REASONS[code] ?? code} ${where(text, first.offset)}`;
}

function firstParseError(text: string): ParseError | undefined {
  const errors: ParseError[] = [];
  try {
    parse(text, errors, { disallowComments: true, allowTrailingComma: false, allowEmptyContent: false });
  } catch {
    // Belt and braces (the depth is already bounded): no position rather than the catch-all message.
    return undefined;
  }
  return errors[0];
}

function where(text: string, offset: number): string {
  const { line, column } = lineAndColumn(text, offset);
  return `at line ${line}, column ${column}`;
}
