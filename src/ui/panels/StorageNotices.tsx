// What keeping work could not do (restore a damaged record, store at all, write over another
// tab's newer save) and where the work went instead. Each notice stays until dismissed.
import { downloadScene } from '../../io/files';
import { useScene } from '../../store/scene-store';
import { saveSetAsideRecords } from '../session/recent-commands';
import { dismissNotice, useSession } from '../session/session-state';

export function StorageNotices() {
  const notices = useSession((state) => state.notices);
  if (!notices.length) return null;
  return (
    <div className="storage-notices" role="alert" aria-label="About your saved work">
      {notices.map((notice) => (
        <div className="storage-notice" key={notice.id}>
          <p>{notice.message}</p>
          <div className="actions">
            {notice.offer === 'save-file' && (
              <button type="button" onClick={() => downloadScene(useScene.getState().doc)}>Save file</button>
            )}
            {notice.offer === 'save-set-aside' && (
              <button type="button" onClick={() => void saveSetAsideRecords()}>Save the records kept aside</button>
            )}
            <button type="button" onClick={() => dismissNotice(notice.id)}>Dismiss</button>
          </div>
        </div>
      ))}
    </div>
  );
}
