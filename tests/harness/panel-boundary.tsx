// Browser harness for the panels' error boundary: the app's PanelBoundary around a panel that a
// button breaks (its render throws, as a bug would), beside a panel that keeps working.
import { useState } from 'react';
import { createRoot } from 'react-dom/client';
import { PanelBoundary } from '../../src/ui/PanelBoundary';

function BreakablePanel() {
  const [broken, setBroken] = useState(false);
  if (broken) throw new Error('Objects are not valid as a React child (found: object with keys {first})');
  return (
    <section aria-label="Breakable panel">
      <p>This panel works.</p>
      <button type="button" onClick={() => setBroken(true)}>Break this panel</button>
    </section>
  );
}

createRoot(document.getElementById('root')!).render(
  <>
    <PanelBoundary name="timeline"><BreakablePanel /></PanelBoundary>
    <PanelBoundary name="inspector"><section aria-label="Other panel"><p>The other panel works.</p></section></PanelBoundary>
  </>,
);
