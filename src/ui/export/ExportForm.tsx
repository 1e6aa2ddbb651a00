// What every export dialog's form shares: its layout, Sway's own field messages in place of the
// browser's step checks (export-settings.ts), and how a finished export is handed over.
import type { ReactNode } from 'react';
import { downloadBlob } from '../../io/files';
import { useToast } from '../panels/toast';
import { formatBytes } from './export-settings';

export function ExportForm({ onSubmit, children }: { onSubmit: () => void; children: ReactNode }) {
  return (
    <form
      className="export-body"
      noValidate
      onSubmit={(event) => {
        event.preventDefault();
        onSubmit();
      }}
    >
      {children}
    </form>
  );
}

/** Downloads an export under its name and says so, with its size. */
export function saveExport(blob: Blob, name: string): void {
  downloadBlob(blob, name);
  useToast.getState().show(`Exported ${name} (${formatBytes(blob.size)})`);
}
