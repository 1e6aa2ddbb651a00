// Runs one export at a time for a dialog: progress for its bar, Cancel through an AbortSignal,
// and every failure turned into a sentence (the scene itself is only read).
import { useCallback, useRef, useState } from 'react';
import { ExportCancelled, type ExportProgress } from '../../export/frames';
import type { ExportHooks } from '../../export/frame-loop';

export type RunState = { phase: 'idle' } | { phase: 'running'; progress: ExportProgress | null } | { phase: 'failed'; message: string } | { phase: 'cancelled' };

export function failureMessage(error: unknown): string {
  if (error instanceof RangeError || (error instanceof DOMException && error.name === 'QuotaExceededError')) {
    return 'The export ran out of memory. Try a smaller size, a lower frame rate or a shorter span.';
  }
  const text = error instanceof Error ? error.message : String(error);
  return `The export failed: ${text}`;
}

export function useExportRun() {
  const [state, setState] = useState<RunState>({ phase: 'idle' });
  const controller = useRef<AbortController | null>(null);

  const run = useCallback(async <T,>(work: (hooks: ExportHooks) => Promise<T>): Promise<T | null> => {
    const abort = new AbortController();
    controller.current = abort;
    setState({ phase: 'running', progress: null });
    try {
      const result = await work({ signal: abort.signal, onProgress: (progress) => setState({ phase: 'running', progress }) });
      setState({ phase: 'idle' });
      return result;
    } catch (error) {
      setState(error instanceof ExportCancelled ? { phase: 'cancelled' } : { phase: 'failed', message: failureMessage(error) });
      return null;
    } finally {
      controller.current = null;
    }
  }, []);

  const cancel = useCallback(() => controller.current?.abort(), []);
  return { state, run, cancel, running: state.phase === 'running' };
}

export type ExportRunner = ReturnType<typeof useExportRun>;
