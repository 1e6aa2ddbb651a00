// The top bar's Scene menu: new scene, copy a link, add a model, the demos and the recent
// (autosaved) scenes, each listed once with what it holds and when it was saved.
import { useEffect, useRef, useState } from 'react';
import { copyLink, openRecent, refreshRecent } from '../session/session';
import { deleteRecent, duplicateRecent, renameRecent, restoreDeleted } from '../session/recent-commands';
import { useSession } from '../session/session-state';
import { ModelFileInput } from './ModelFileInput';
import { useDismiss } from '../useDismiss';
import { newScene } from './scene-commands';
import { DEMO_SCENES, type DemoName } from '../../io/demo';
import { isFutureDated, type SceneEntry } from '../../io/scene-records';
import { useScene } from '../../store/scene-store';

/** Opens a bundled demo as a scene of its own (one undo step; the scene it replaces stays in Recent). */
function openDemo(name: DemoName): void {
  useScene.getState().load(DEMO_SCENES[name].source, DEMO_SCENES[name].label);
}

const when = (ms: number) => {
  const now = Date.now();
  if (isFutureDated(ms, now)) return 'saved at a future date (check the clock)';
  const date = new Date(ms);
  const today = new Date(now).toDateString() === date.toDateString();
  return today ? date.toLocaleTimeString([], { hour: '2-digit', minute: '2-digit' }) : date.toLocaleString([], { dateStyle: 'medium', timeStyle: 'short' });
};

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

/** "3 objects · 5 clips", for entries saved since the list kept counts. */
const contents = (entry: SceneEntry) => (entry.objects === undefined ? '' : `${plural(entry.objects, 'object')} · ${plural(entry.clips ?? 0, 'clip')}`);

/** The entry actions' icons, drawn rather than taken from a font that may lack the glyph. */
const ICONS = {
  rename: 'M3 13l1-3 7-7 2 2-7 7zM10 4l2 2',
  duplicate: 'M5 5h8v8H5zM3 11V3h8',
  delete: 'M4 4l8 8M12 4l-8 8',
} as const;

function ActionIcon({ name }: { name: keyof typeof ICONS }) {
  return (
    <svg width="14" height="14" viewBox="0 0 16 16" aria-hidden="true" fill="none" stroke="currentColor" strokeWidth="1.5" strokeLinejoin="round">
      <path d={ICONS[name]} />
    </svg>
  );
}

function RenameField({ entry, done }: { entry: SceneEntry; done: () => void }) {
  const [draft, setDraft] = useState(entry.name);
  const commit = () => {
    void renameRecent(entry.id, draft);
    done();
  };
  return (
    <input
      className="recent-rename"
      aria-label={`New name for “${entry.name}”`}
      autoFocus
      maxLength={120}
      value={draft}
      onChange={(event) => setDraft(event.currentTarget.value)}
      onKeyDown={(event) => {
        event.stopPropagation(); // Escape leaves the field, not the menu
        if (event.key === 'Enter') commit();
        else if (event.key === 'Escape') done();
      }}
      onBlur={done}
    />
  );
}

function RecentRow({ entry, current, close }: { entry: SceneEntry; current: boolean; close: () => void }) {
  const [renaming, setRenaming] = useState(false);
  const held = contents(entry);
  return (
    <div className="recent-row" role="none">
      {renaming ? (
        <RenameField entry={entry} done={() => setRenaming(false)} />
      ) : (
        <button
          type="button"
          role="menuitem"
          className="recent"
          aria-current={current || undefined}
          disabled={current}
          onClick={() => {
            close();
            void openRecent(entry.id);
          }}
        >
          <span className="recent-name">{entry.name}</span>
          <small>{[held, current ? 'open now' : when(entry.savedAt)].filter(Boolean).join(' · ')}</small>
        </button>
      )}
      <button type="button" role="menuitem" className="recent-action" aria-label={`Rename “${entry.name}”`} title="Rename" onClick={() => setRenaming(true)}><ActionIcon name="rename" /></button>
      <button type="button" role="menuitem" className="recent-action" aria-label={`Duplicate “${entry.name}”`} title="Duplicate" onClick={() => void duplicateRecent(entry.id)}><ActionIcon name="duplicate" /></button>
      <button
        type="button"
        role="menuitem"
        className="recent-action"
        aria-label={`Delete “${entry.name}”`}
        title={current ? 'The open scene cannot be deleted' : 'Delete'}
        disabled={current}
        onClick={() => void deleteRecent(entry.id)}
      >
        <ActionIcon name="delete" />
      </button>
    </div>
  );
}

export function SceneMenu() {
  const [open, setOpen] = useState(false);
  const recent = useSession((state) => state.recent);
  const deleted = useSession((state) => state.deleted);
  const current = useScene((state) => state.sceneId);
  const root = useRef<HTMLDivElement>(null);
  const modelInput = useRef<HTMLInputElement>(null);

  useEffect(() => {
    if (open) void refreshRecent();
  }, [open]);
  useDismiss(open, root, () => setOpen(false));

  const run = (action: () => void) => () => {
    setOpen(false);
    action();
  };

  return (
    <div className="scene-menu" ref={root}>
      <button type="button" aria-haspopup="menu" aria-expanded={open} onClick={() => setOpen(!open)}>Scene ▾</button>
      {open && (
        <div className="menu" role="menu" aria-label="Scene">
          <button type="button" role="menuitem" onClick={run(newScene)}>New scene</button>
          <button type="button" role="menuitem" onClick={run(() => void copyLink())}>Copy link <kbd>Ctrl+Shift+C</kbd></button>
          <button type="button" role="menuitem" onClick={run(() => modelInput.current?.click())}>Add model…</button>
          <div className="menu-heading">Demo scenes</div>
          {(Object.keys(DEMO_SCENES) as DemoName[]).map((name) => (
            <button key={name} type="button" role="menuitem" onClick={run(() => openDemo(name))}>
              {DEMO_SCENES[name].label}
            </button>
          ))}
          <div className="menu-heading">Recent scenes</div>
          {recent.length === 0 && <div className="menu-empty">None yet: your scenes are kept here as you work.</div>}
          {recent.map((entry) => (
            <RecentRow key={entry.id} entry={entry} current={entry.id === current} close={() => setOpen(false)} />
          ))}
          {deleted.length > 0 && <div className="menu-heading">Deleted in this session</div>}
          {deleted.map((item) => (
            <div className="recent-row" role="none" key={item.deleted.id}>
              <span className="recent-name deleted">{item.name}</span>
              <button type="button" role="menuitem" aria-label={`Restore “${item.name}”`} onClick={() => void restoreDeleted(item.deleted)}>Restore</button>
            </div>
          ))}
        </div>
      )}
      <ModelFileInput ref={modelInput} label="Add model file" />
    </div>
  );
}
