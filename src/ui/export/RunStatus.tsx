// An export's state in the dialog: the progress bar with frames done and the time left, or what
// went wrong, or that it was cancelled (and otherwise what the dialog shows when idle).
import type { ReactNode } from 'react';
import { timeLeft } from '../../export/frames';
import type { RunState } from './useExportRun';

export function RunStatus({ state, idle }: { state: RunState; idle?: ReactNode }) {
  if (state.phase === 'running') {
    const p = state.progress;
    const left = p ? timeLeft(p) : null;
    return (
      <div className="export-progress" aria-live="polite">
        <progress max={p?.total ?? 1} value={p?.done ?? 0} aria-label="Export progress" />
        <span>{p ? `Frame ${p.done} of ${p.total}${left ? ` · ${left}` : ''}` : 'Preparing…'}</span>
      </div>
    );
  }
  if (state.phase === 'failed') return <p className="export-note error" role="alert">{state.message}</p>;
  if (state.phase === 'cancelled') return <p className="export-note" role="status">Export cancelled: nothing was saved.</p>;
  return <>{idle}</>;
}
