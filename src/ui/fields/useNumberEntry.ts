// Typed number entry: the text is free while typing and commits on Enter or blur. Text that is
// not a finite number in range applies nothing and leaves an error until Escape or a valid value.
import { useState, type ChangeEvent, type KeyboardEvent } from 'react';
import { formatNumber, parseNumber, rangeMessage, type Range } from './ranges';

/** Commits a value; a returned string is a refusal shown as the field's error. */
export type CommitNumber = (value: number) => string | null | void;

export interface NumberEntry {
  error: string | null;
  inputProps: {
    type: 'text';
    inputMode: 'decimal';
    value: string;
    'aria-invalid': true | undefined;
    onChange(event: ChangeEvent<HTMLInputElement>): void;
    onBlur(): void;
    onKeyDown(event: KeyboardEvent<HTMLInputElement>): void;
  };
}

export function useNumberEntry(value: number, range: Range, onCommit: CommitNumber): NumberEntry {
  const [draft, setDraft] = useState<string | null>(null);
  const [error, setError] = useState<string | null>(null);

  const reset = () => {
    setDraft(null);
    setError(null);
  };
  const commit = () => {
    if (draft === null) return;
    const parsed = parseNumber(draft);
    if (parsed === null || parsed < range.min || parsed > range.max) {
      setError(rangeMessage(range));
      return;
    }
    // The same value needs no edit (and no empty undo step).
    const refusal = parsed === value ? null : onCommit(parsed);
    if (typeof refusal === 'string') setError(refusal);
    else reset();
  };

  return {
    error,
    inputProps: {
      type: 'text',
      inputMode: 'decimal',
      value: draft ?? formatNumber(value),
      'aria-invalid': error ? true : undefined,
      onChange: (event) => setDraft(event.currentTarget.value),
      onBlur: commit,
      onKeyDown: (event) => {
        if (event.key === 'Enter') commit();
        else if (event.key === 'Escape') reset();
      },
    },
  };
}
