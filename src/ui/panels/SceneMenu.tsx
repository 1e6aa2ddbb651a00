// The top bar's Scene menu: copy a link, add a model, and the recent (autosaved) scenes.
import { useEffect, useRef, useState } from 'react';
import { copyLink, openRecent, refreshRecent, startNewSceneRecord, useSession } from '../session/session';
import { ModelFileInput } from './ModelFileInput';
import { useDismiss } from '../useDismiss';
import { newScene } from './scene-commands';
import { DEMO_SCENES, type DemoName } from '../../io/demo';
import { useScene } from '../../store/scene-store';

/** Opens a bundled demo as a scene of its own (one undo step; the scene it replaces stays in Recent). */
function openDemo(name: DemoName): void {
  if (useScene.getState().load(DEMO_SCENES[name].source, DEMO_SCENES[name].label)) startNewSceneRecord();
}

const when = (ms: number) => {
  const date = new Date(ms);
  const today = new Date().toDateString() === date.toDateString();
  return today ? date.toLocaleTimeString([], { hour: '2-digit', minute: '2-digit' }) : date.toLocaleString([], { dateStyle: 'medium', timeStyle: 'short' });
};

export function SceneMenu() {
  const [open, setOpen] = useState(false);
  const recent = useSession((state) => state.recent);
  const current = useSession((state) => state.sceneId);
  const root = useRef<HTMLDivElement>(null);
  const modelInput = useRef<HTMLInputElement>(null);

  useEffect(() => {
    if (open) refreshRecent();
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
          {recent.map((scene) => (
            <button
              key={scene.id}
              type="button"
              role="menuitem"
              className="recent"
              aria-current={scene.id === current || undefined}
              disabled={scene.id === current}
              onClick={run(() => void openRecent(scene.id))}
            >
              <span>{scene.name}</span>
              <small>{scene.id === current ? 'open now' : when(scene.savedAt)}</small>
            </button>
          ))}
        </div>
      )}
      <ModelFileInput ref={modelInput} label="Add model file" />
    </div>
  );
}
