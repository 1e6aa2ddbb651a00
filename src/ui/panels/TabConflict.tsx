// Two tabs on one autosaved scene: the second asks before it saves over the first, and a tab whose
// scene was taken over says it no longer saves.
import { resolveConflict } from '../session/session';
import { useSession } from '../session/session-state';

export function TabConflict() {
  const conflict = useSession((state) => state.conflict);
  if (!conflict) return null;
  return (
    <div className="tab-conflict" role="alertdialog" aria-label="Scene open in another tab">
      {conflict === 'open-elsewhere' ? (
        <p>This scene is open in another tab. This tab does not write over it: a change made here goes into a copy of its own.</p>
      ) : (
        <p>This scene is now being edited in another tab, so this tab stopped saving it.</p>
      )}
      <div className="actions">
        <button type="button" onClick={() => void resolveConflict('copy')}>Keep working on a copy</button>
        <button type="button" onClick={() => void resolveConflict('take-over')}>Edit it here instead</button>
      </div>
    </div>
  );
}
