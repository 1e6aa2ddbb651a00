import { useScene } from '../../store/scene-store';

/** What was wrong with a document that could not be opened (by JSON path), or what was repaired. */
export function LoadReport() {
  const report = useScene((state) => state.loadReport);
  if (!report) return null;
  const failed = report.errors.length > 0;
  return (
    <div className={`load-report ${failed ? 'failed' : 'repaired'}`} role={failed ? 'alert' : 'status'}>
      <strong>
        {failed
          ? `Could not open “${report.source}”. Your scene was not changed.`
          : `Opened “${report.source}” with ${report.warnings.length} repair${report.warnings.length === 1 ? '' : 's'}.`}
      </strong>
      <ul>
        {(failed ? report.errors : report.warnings).map((line, i) => (
          <li key={i}><code>{line}</code></li>
        ))}
      </ul>
      <button type="button" onClick={() => useScene.getState().dismissReport()}>Dismiss</button>
    </div>
  );
}
