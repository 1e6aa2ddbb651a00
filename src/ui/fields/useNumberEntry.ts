// Typed number entry: the text is free while typing and commits on Enter or blur. Text that is
// not a finite number in range applies nothing and leaves an error until Escape or a valid value;
// leaving the field puts the last good value back in it, the error staying to say why.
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

/** What a field shows when the clips it edits disagree (After Effects and Blender show a dash). */
export const MIXED = '—';

/** `mixed`: the edited clips differ here; the field shows MIXED and any valid number applies. */
export function useNumberEntry(value: number, range: Range, onCommit: CommitNumber, mixed = false): NumberEntry {
  const [draft, setDraft] = useState<string | null>(null);
  const [error, setError] = useState<string | null>(null);

  const reset = () => {
    setDraft(null);
    setError(null);
  };
  const commit = (leaving: boolean) => {
    if (draft === null) return;
    const parsed = parseNumber(draft);
    const refusal = parsed === null || parsed < range.min || parsed > range.max
      ? rangeMessage(range)
      // The same value needs no edit (and no empty undo step).
      : parsed === value && !mixed ? null : onCommit(parsed);
    if (typeof refusal !== 'string') return reset();
    setError(refusal);
    if (leaving) setDraft(null);
  };

  return {
    error,
    inputProps: {
      type: 'text',
      inputMode: 'decimal',
      value: draft ?? (mixed ? MIXED : formatNumber(value)),
      'aria-invalid': error ? true : undefined,
      onChange: (event) => setDraft(event.currentTarget.value),
      onBlur: () => commit(true),
      onKeyDown: (event) => {
        if (event.key === 'Enter') commit(false);
        else if (event.key === 'Escape') reset();
      },
    },
  };
}
