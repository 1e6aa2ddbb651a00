import { useState } from 'react';
import { useScene } from '../../store/scene-store';

/** How many lines the report lists before it counts the rest. */
const SHOWN = 20;

/**
 * What was wrong with a document that could not be opened (by JSON path), or what was repaired.
 * A long report lists its first lines and counts the rest; Copy all puts every line on the
 * clipboard, and Dismiss sits beside the heading, so it is always in reach.
 */
export function LoadReport() {
  const report = useScene((state) => state.loadReport);
  const [copied, setCopied] = useState(false);
  if (!report) return null;
  const failed = report.errors.length > 0;
  const lines = failed ? report.errors : report.warnings;
  const repairs = report.repairs ?? report.warnings.length;
  const total = failed ? lines.length : repairs;
  const copyAll = () => {
    void navigator.clipboard?.writeText(lines.join('\n')).then(() => setCopied(true), () => setCopied(false));
  };
  return (
    <div className={`load-report ${failed ? 'failed' : 'repaired'}`} role={failed ? 'alert' : 'status'}>
      <div className="load-report-head">
        <strong>
          {failed
            ? `Could not open “${report.source}”. Your scene was not changed.`
            : `Opened “${report.source}” with ${repairs} repair${repairs === 1 ? '' : 's'}.`}
        </strong>
        {lines.length > SHOWN && (
          <button type="button" onClick={copyAll}>{copied ? 'Copied' : 'Copy all'}</button>
        )}
        <button type="button" onClick={() => { setCopied(false); useScene.getState().dismissReport(); }}>Dismiss</button>
      </div>
      <ul>
        {lines.slice(0, SHOWN).map((line, i) => (
          <li key={i}><code>{line}</code></li>
        ))}
      </ul>
      {total > SHOWN && <p className="load-report-more">… and {total - SHOWN} more (Copy all has {lines.length < total ? `the first ${lines.length - 1}` : 'every line'})</p>}
    </div>
  );
}
