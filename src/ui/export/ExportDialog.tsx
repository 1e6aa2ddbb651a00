// Export ▾ → Video… / GIF… / PNG sequence…: a modal dialog that asks for the frames (FrameFields),
// draws them offscreen at t = n / fps and downloads the file named after the scene. Loaded on
// first use, with the encoders it needs.
import { useEffect, useMemo, useRef, useState } from 'react';
import { exportGif } from '../../export/gif';
import { exportPngSequence } from '../../export/png-sequence';
import { encodableVideoFormats, exportVideo, type VideoFormat } from '../../export/video';
import { fileStem } from '../../io/files';
import { useScene } from '../../store/scene-store';
import { viewportCameraView } from '../viewport/OrbitCamera';
import { ExportForm, saveExport } from './ExportForm';
import { FrameFields } from './FrameFields';
import { EmbedExport } from './EmbedExport';
import { GltfExport } from './GltfExport';
import { GIF_FRAME_RATES, GIF_SIZES, VIDEO_SIZES, backgroundOf, defaultFrameSettings, frameProblems, rangeOf, type ExportKind, type FrameSettings } from './export-settings';
import { RunStatus } from './RunStatus';
import { useExportRun, type ExportRunner } from './useExportRun';

const TITLES: Record<ExportKind, string> = { video: 'Export video', gif: 'Export GIF', png: 'Export PNG sequence', gltf: 'Export glTF (.glb)', embed: 'Embed in a web page' };

export default function ExportDialog({ kind, onClose, onSwitch }: { kind: ExportKind; onClose: () => void; onSwitch: (kind: ExportKind) => void }) {
  const dialog = useRef<HTMLDialogElement>(null);
  const runner = useExportRun();
  useEffect(() => {
    dialog.current?.showModal();
  }, []);
  return (
    <dialog
      ref={dialog}
      className="export-dialog"
      aria-label={TITLES[kind]}
      onCancel={(event) => {
        // Escape while an export runs cancels the export; the dialog stays to say so.
        event.preventDefault();
        if (runner.running) runner.cancel();
        else onClose();
      }}
    >
      <div className="export-head">
        <h2>{TITLES[kind]}</h2>
        <button type="button" aria-label={`Close ${TITLES[kind]}`} onClick={runner.running ? runner.cancel : onClose} title={runner.running ? 'Cancel the export' : undefined}>×</button>
      </div>
      {kind === 'gltf' ? (
        <GltfExport onClose={onClose} runner={runner} />
      ) : kind === 'embed' ? (
        <EmbedExport onClose={onClose} />
      ) : (
        <FrameExport key={kind} kind={kind} onClose={onClose} onSwitch={onSwitch} runner={runner} />
      )}
    </dialog>
  );
}

function FrameExport({ kind, onClose, onSwitch, runner }: { kind: Exclude<ExportKind, 'gltf' | 'embed'>; onClose: () => void; onSwitch: (kind: ExportKind) => void; runner: ExportRunner }) {
  const doc = useScene((state) => state.doc);
  const [settings, setSettings] = useState<FrameSettings>(() => defaultFrameSettings(doc, kind));
  const [palette, setPalette] = useState<'global' | 'per-frame'>('global');
  const [dither, setDither] = useState(false);
  const [loop, setLoop] = useState(true);
  const formats = useVideoFormats(kind === 'video', settings);
  const [format, setFormat] = useState<VideoFormat | null>(null);
  const { state, run, cancel, running } = runner;
  const problems = useMemo(() => frameProblems(settings, doc, kind), [settings, doc, kind]);
  const chosenFormat = format && formats?.opaque.includes(format) ? format : (formats?.opaque[0] ?? null);
  const videoFormat = settings.background === 'transparent' ? (formats?.alpha[0] ?? null) : chosenFormat;
  const noEncoder = kind === 'video' && formats !== null && videoFormat === null;
  const ready = Object.keys(problems).length === 0 && !running && !noEncoder && !(kind === 'video' && formats === null);

  const start = async () => {
    const snapshot = useScene.getState().doc;
    const options = { width: settings.width, height: settings.height, range: rangeOf(settings, snapshot), background: backgroundOf(settings), camera: viewportCameraView() };
    const stem = fileStem(snapshot);
    const made = await run(async (hooks) => {
      if (kind === 'video') return { blob: await exportVideo(snapshot, { ...options, format: videoFormat! }, hooks), name: `${stem}.${videoFormat}` };
      if (kind === 'gif') return { blob: await exportGif(snapshot, { ...options, palette, dither, loop }, hooks), name: `${stem}.gif` };
      return { blob: await exportPngSequence(snapshot, stem, options, hooks), name: `${stem} frames.zip` };
    });
    if (!made) return;
    saveExport(made.blob, made.name);
    onClose();
  };

  return (
    <ExportForm onSubmit={() => ready && void start()}>
      <FrameFields
        settings={settings}
        change={(patch) => setSettings((s) => ({ ...s, ...patch }))}
        problems={problems}
        doc={doc}
        sizes={kind === 'gif' ? GIF_SIZES : VIDEO_SIZES}
        frameRates={kind === 'gif' ? GIF_FRAME_RATES : undefined}
        transparentAllowed={kind !== 'video' || (formats?.alpha.length ?? 0) > 0}
        disabled={running}
      />
      {kind === 'video' && formats && formats.opaque.length > 0 && settings.background !== 'transparent' && (
        <label>
          Format
          <select value={chosenFormat ?? ''} disabled={running} onChange={(e) => setFormat(e.currentTarget.value as VideoFormat)}>
            {formats.opaque.map((f) => (
              <option key={f} value={f}>{f === 'mp4' ? 'MP4 (H.264)' : 'WebM (VP9)'}</option>
            ))}
          </select>
        </label>
      )}
      {kind === 'video' && settings.background === 'transparent' && videoFormat && <p className="export-note">Transparent video is WebM (VP9 with alpha).</p>}
      {kind === 'video' && formats === null && <p className="export-note">Checking which video formats this browser encodes…</p>}
      {noEncoder && (
        <p className="export-note" role="alert">
          {`This browser cannot encode video at ${settings.width} × ${settings.height} (WebCodecs has no H.264 or VP9 encoder here). Export a `}
          <button type="button" className="link" onClick={() => onSwitch('gif')}>GIF</button>
          {' or a '}
          <button type="button" className="link" onClick={() => onSwitch('png')}>PNG sequence</button>
          {' instead.'}
        </p>
      )}
      {kind === 'gif' && (
        <fieldset className="export-fields" disabled={running}>
          <label>
            Palette
            <select value={palette} onChange={(e) => setPalette(e.currentTarget.value as 'global' | 'per-frame')}>
              <option value="global">One for the whole GIF (smaller, steadier)</option>
              <option value="per-frame">One per frame (truer colours)</option>
            </select>
          </label>
          <label className="inline">
            <input type="checkbox" checked={dither} onChange={(e) => setDither(e.currentTarget.checked)} /> Dither (smoother gradients, larger file)
          </label>
          <label className="inline">
            <input type="checkbox" checked={loop} onChange={(e) => setLoop(e.currentTarget.checked)} /> Loop forever
          </label>
        </fieldset>
      )}
      {kind === 'png' && <p className="export-note">Every frame as a lossless PNG, in one .zip: for video editors and compositing.</p>}
      <RunStatus state={state} />
      <div className="export-actions">
        {running ? (
          <button type="button" onClick={cancel}>Cancel export</button>
        ) : (
          <>
            <button type="button" onClick={onClose}>Close</button>
            <button type="submit" className="primary" disabled={!ready}>Export</button>
          </>
        )}
      </div>
    </ExportForm>
  );
}

/** The formats this browser encodes at the chosen size, opaque and with alpha (null while checking). */
function useVideoFormats(active: boolean, settings: FrameSettings): { opaque: VideoFormat[]; alpha: VideoFormat[] } | null {
  const [formats, setFormats] = useState<{ key: string; opaque: VideoFormat[]; alpha: VideoFormat[] } | null>(null);
  const even = (n: number) => (Number.isInteger(n) && n >= 16 ? n - (n % 2) : 1280);
  const key = `${even(settings.width)}x${even(settings.height)}`;
  useEffect(() => {
    if (!active) return;
    let live = true;
    const [w, h] = key.split('x').map(Number) as [number, number];
    void Promise.all([encodableVideoFormats(w, h, false), encodableVideoFormats(w, h, true)]).then(([opaque, alpha]) => live && setFormats({ key, opaque, alpha }));
    return () => {
      live = false;
    };
  }, [active, key]);
  return formats && formats.key === key ? formats : null;
}
