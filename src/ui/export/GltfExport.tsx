// Export ▾ → glTF (.glb): the animation baked at a chosen frame rate (transforms as channels, the
// lattice as morph targets) and written by three's GLTFExporter. It bakes as soon as the dialog
// opens, so the dialog can say how many targets and how large the file is before it is saved.
import { useEffect, useMemo, useState } from 'react';
import { loadBakeSources } from '../../export/bake-sources';
import { exportGlb } from '../../export/glb';
import { bakeScene, type BakeReport } from '../../export/gltf-bake';
import { fileStem } from '../../io/files';
import { useScene } from '../../store/scene-store';
import { defaultFrameSettings, formatBytes, frameProblems, rangeOf, type FrameSettings } from './export-settings';
import { ExportForm, saveExport } from './ExportForm';
import { RunStatus } from './RunStatus';
import type { ExportRunner } from './useExportRun';

interface Baked {
  key: string;
  glb: ArrayBuffer;
  report: BakeReport;
}

export function GltfExport({ onClose, runner }: { onClose: () => void; runner: ExportRunner }) {
  const doc = useScene((state) => state.doc);
  const [settings, setSettings] = useState<FrameSettings>(() => defaultFrameSettings(doc, 'gltf'));
  const problems = useMemo(() => frameProblems(settings, doc, 'gltf'), [settings, doc]);
  const [baked, setBaked] = useState<Baked | null>(null);
  const valid = Object.keys(problems).length === 0;
  const range = rangeOf(settings, doc);
  const key = `${range.fps}:${range.start}:${range.end}`;
  const { state, run, running } = runner;

  useEffect(() => {
    if (!valid) return;
    let live = true;
    void run(async () => {
      const geometryOf = await loadBakeSources(doc);
      const bake = bakeScene(doc, geometryOf, range);
      const glb = await exportGlb(bake.scene, [bake.clip]);
      return { glb, report: bake.report };
    }).then((made) => live && made && setBaked({ key, ...made }));
    return () => {
      live = false;
    };
  }, [doc, key, valid]); // eslint-disable-line react-hooks/exhaustive-deps

  const current = baked && baked.key === key ? baked : null;
  const save = () => {
    if (!current) return;
    saveExport(new Blob([current.glb], { type: 'model/gltf-binary' }), `${fileStem(doc)}.glb`);
    onClose();
  };

  return (
    <ExportForm onSubmit={save}>
      <fieldset className="export-fields" disabled={running}>
        <label>
          Frame rate
          <input type="number" min={1} max={60} value={Number.isNaN(settings.fps) ? '' : settings.fps} aria-invalid={!!problems.fps} onChange={(e) => setSettings((s) => ({ ...s, fps: e.currentTarget.value === '' ? NaN : Number(e.currentTarget.value) }))} />
        </label>
        {problems.fps && <span className="field-problem" role="alert">{problems.fps}</span>}
      </fieldset>
      <RunStatus state={state} idle={current && <BakeSummary baked={current} />} />
      <p className="export-note">
        Plays back in three.js (GLTFLoader with an AnimationMixer), Blender and other glTF viewers: each object's transform is keyed at every frame, and its lattice
        deformation is carried exactly as morph targets. The staging trail is a shader effect and is left out.
      </p>
      <div className="export-actions">
        <button type="button" onClick={onClose}>Close</button>
        <button type="submit" className="primary" disabled={!current || running}>Save .glb</button>
      </div>
    </ExportForm>
  );
}

function BakeSummary({ baked }: { baked: Baked }) {
  const { report } = baked;
  const targets = report.objects.reduce((n, o) => n + o.morphTargets, 0);
  const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;
  return (
    <div className="bake-summary" role="status">
      <p>
        <strong>{formatBytes(baked.glb.byteLength)}</strong>
        {` · ${plural(report.objects.length, 'object')} · ${plural(report.frames, 'frame')} at ${report.fps} fps · ${plural(targets, 'morph target')}`}
      </p>
      <ul>
        {report.objects.map((o) => (
          <li key={o.id}>{`${o.name}: ${o.morphTargets === 0 ? 'no deformation' : plural(o.morphTargets, 'morph target')}${o.moves ? '' : ', still'}`}</li>
        ))}
        {report.skipped.map((o) => (
          <li key={o.id}>{`${o.name}: left out (${o.reason === 'hidden' ? 'hidden' : 'its model is not in this browser'})`}</li>
        ))}
      </ul>
    </div>
  );
}
