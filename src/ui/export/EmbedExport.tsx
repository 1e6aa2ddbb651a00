// Export ▾ → Embed in a web page…: a snippet with the player's script and a <sway-player> (the
// scene inline, or as a file to put beside the page), copied in one click, and a live preview of
// that very element, so what the dialog shows is what the page will.
import { useEffect, useMemo, useRef, useState } from 'react';
import { downloadBlob, sceneFileName, serializeScene } from '../../io/files';
import { encodeSceneHash, formatChars } from '../../io/share-link';
import { defineSwayPlayer } from '../../player/sway-player-element';
import { useScene } from '../../store/scene-store';
import { embedSnippet, playerAttributes, playerScriptUrl, viewerLink, type EmbedChoices } from './embed-snippet';

defineSwayPlayer();

/** Past this, a scene inline makes a heavy page: the dialog suggests the file. */
const INLINE_COMFORT_CHARS = 32 * 1024;
const PREVIEW_WIDTH = 420;

export function EmbedExport({ onClose }: { onClose: () => void }) {
  const doc = useScene((state) => state.doc);
  const hash = useMemo(() => encodeSceneHash(doc), [doc]);
  const [choices, setChoices] = useState({ inline: true, autoplay: true, loop: true, controls: true, orbit: false, width: 640, height: 360 });
  const [copied, setCopied] = useState<string | null>(null);
  const full: EmbedChoices = { ...choices, scriptUrl: playerScriptUrl(location.href), scene: choices.inline ? hash : sceneFileName(doc) };
  const snippet = embedSnippet(full);
  const change = (patch: Partial<typeof choices>) => {
    setCopied(null);
    setChoices((c) => ({ ...c, ...patch }));
  };
  const copy = async (text: string, what: string) => {
    try {
      await navigator.clipboard.writeText(text);
      setCopied(`${what} copied.`);
    } catch {
      setCopied(`The browser did not allow copying: select the text and copy it by hand.`);
    }
  };
  return (
    <div className="export-body">
      <fieldset className="export-fields">
        <div className="export-row" role="radiogroup" aria-label="Scene">
          <label className="inline">
            <input type="radio" name="embed-scene" checked={choices.inline} onChange={() => change({ inline: true })} /> Scene inline ({formatChars(hash.length)})
          </label>
          <label className="inline">
            <input type="radio" name="embed-scene" checked={!choices.inline} onChange={() => change({ inline: false })} /> Scene as a file
          </label>
        </div>
        {choices.inline && hash.length > INLINE_COMFORT_CHARS && <p className="export-note">This scene is large for an inline attribute: a file keeps the page light.</p>}
        {!choices.inline && (
          <p className="export-note">
            {'Put '}
            <button type="button" className="link" onClick={() => downloadBlob(new Blob([serializeScene(doc)], { type: 'application/json' }), sceneFileName(doc))}>{sceneFileName(doc)}</button>
            {' beside the page.'}
          </p>
        )}
        <div className="export-row">
          {(['autoplay', 'loop', 'controls'] as const).map((flag) => (
            <label key={flag} className="inline">
              <input type="checkbox" checked={choices[flag]} onChange={(e) => change({ [flag]: e.currentTarget.checked })} /> {flag[0]!.toUpperCase() + flag.slice(1)}
            </label>
          ))}
          <label className="inline">
            <input type="checkbox" checked={choices.orbit} onChange={(e) => change({ orbit: e.currentTarget.checked })} /> Visitors can orbit
          </label>
        </div>
        <div className="export-row">
          <label>
            Width (px)
            <input type="number" min={16} max={3840} value={choices.width} onChange={(e) => change({ width: Math.max(16, Math.min(3840, Math.round(Number(e.currentTarget.value) || 640))) })} />
          </label>
          <label>
            Height (px)
            <input type="number" min={16} max={3840} value={choices.height} onChange={(e) => change({ height: Math.max(16, Math.min(3840, Math.round(Number(e.currentTarget.value) || 360))) })} />
          </label>
        </div>
      </fieldset>
      <label>
        HTML to paste into your page
        <textarea className="embed-snippet" readOnly rows={4} value={snippet} onFocus={(e) => e.currentTarget.select()} />
      </label>
      <PlayerPreview choices={full} hash={hash} />
      <p className="export-note" role="status">{copied ?? 'The player is one script (no React); it plays the scene as this viewport shows it, from the camera saved with the scene.'}</p>
      <div className="export-actions">
        <button type="button" onClick={() => void copy(viewerLink(location.href, hash), 'Viewer link')}>Copy viewer link</button>
        <button type="button" onClick={onClose}>Close</button>
        <button type="button" className="primary" onClick={() => void copy(snippet, 'HTML')}>Copy HTML</button>
      </div>
    </div>
  );
}

/** The snippet's element, live: rebuilt when the scene or a choice changes (always inline, scaled to fit). */
function PlayerPreview({ choices, hash }: { choices: EmbedChoices; hash: string }) {
  const host = useRef<HTMLDivElement>(null);
  const scale = Math.min(1, PREVIEW_WIDTH / choices.width);
  useEffect(() => {
    const element = document.createElement('sway-player');
    for (const [name, value] of playerAttributes({ ...choices, inline: true, scene: hash })) {
      if (name !== 'style') element.setAttribute(name, value);
    }
    element.style.width = `${Math.round(choices.width * scale)}px`;
    element.style.height = `${Math.round(choices.height * scale)}px`;
    element.setAttribute('aria-label', 'Preview of the embedded player');
    host.current?.replaceChildren(element);
    return () => element.remove();
  }, [hash, choices.autoplay, choices.loop, choices.controls, choices.orbit, choices.width, choices.height, scale]); // eslint-disable-line react-hooks/exhaustive-deps
  return <div className="embed-preview" ref={host} data-testid="embed-preview" />;
}
