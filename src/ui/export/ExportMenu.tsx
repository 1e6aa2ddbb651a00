// The top bar's Export ▾: video, GIF, PNG sequence and glTF, each a dialog loaded on first use
// (the encoders and the exporter stay out of the first load).
import { Suspense, lazy, useRef, useState } from 'react';
import { useDismiss } from '../useDismiss';
import type { ExportKind } from './export-settings';

const ExportDialog = lazy(() => import('./ExportDialog'));

const ITEMS: { kind: ExportKind; label: string; hint: string }[] = [
  { kind: 'video', label: 'Video…', hint: 'MP4 or WebM, frame-exact' },
  { kind: 'gif', label: 'GIF…', hint: 'for chats and slides' },
  { kind: 'png', label: 'PNG sequence (.zip)…', hint: 'lossless frames' },
  { kind: 'gltf', label: 'glTF (.glb)…', hint: 'for three.js, Blender, games' },
  { kind: 'embed', label: 'Embed in a web page…', hint: 'a player and its HTML' },
];

export function ExportMenu() {
  const [open, setOpen] = useState(false);
  const [dialog, setDialog] = useState<ExportKind | null>(null);
  const root = useRef<HTMLDivElement>(null);
  const button = useRef<HTMLButtonElement>(null);
  useDismiss(open, root, () => setOpen(false));
  const close = () => {
    setDialog(null);
    button.current?.focus();
  };
  return (
    <div className="scene-menu" ref={root}>
      <button ref={button} type="button" aria-haspopup="menu" aria-expanded={open} onClick={() => setOpen(!open)}>Export ▾</button>
      {open && (
        <div className="menu" role="menu" aria-label="Export">
          {ITEMS.map((item) => (
            <button
              key={item.kind}
              type="button"
              role="menuitem"
              onClick={() => {
                setOpen(false);
                setDialog(item.kind);
              }}
            >
              {item.label}
              <small className="menu-hint">{item.hint}</small>
            </button>
          ))}
        </div>
      )}
      {dialog && (
        <Suspense fallback={null}>
          <ExportDialog kind={dialog} onClose={close} onSwitch={setDialog} />
        </Suspense>
      )}
    </div>
  );
}
