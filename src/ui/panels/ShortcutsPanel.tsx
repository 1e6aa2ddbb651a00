import { useUi } from '../../store/ui-store';
import { SHORTCUTS } from '../timeline/useTimelineShortcuts';

/** The keyboard shortcuts, opened with ? (or the timeline's ? button); Escape or × closes it. */
export function ShortcutsPanel() {
  const open = useUi((state) => state.showShortcuts);
  if (!open) return null;
  return (
    <div className="shortcuts" role="dialog" aria-label="Keyboard shortcuts">
      <div className="shortcuts-head">
        <h2>Keyboard shortcuts</h2>
        <button type="button" aria-label="Close keyboard shortcuts" onClick={() => useUi.getState().setShowShortcuts(false)}>×</button>
      </div>
      <table>
        <tbody>
          {SHORTCUTS.map(({ keys, what }) => (
            <tr key={keys}>
              <th scope="row"><kbd>{keys}</kbd></th>
              <td>{what}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}
