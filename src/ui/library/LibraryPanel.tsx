// The preset library (paper §4.2): drag a preset onto an object's row, or onto a free time range
// of one of its tracks, to add a clip there, placed by its context (store/drop-placement.ts; Alt
// places freely). Clicking a preset adds it to the selected object at the playhead. Plain pointer
// events: the card follows the pointer, the row under it lights up, and a ghost clip with its
// times shows where it will land.
import { useRef, type PointerEvent } from 'react';
import { PRESETS } from '../../engine/presets';
import { myStylizations, type LibraryEntry } from './my-stylizations';
import { addClip, type Target } from '../../store/edits';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { dropPlacement, type Placement } from '../../store/drop-placement';
import { contactsOfTarget } from '../../store/contacts';
import { useUi } from '../../store/ui-store';
import { useSceneValue } from '../hooks/useSceneValue';
import { SNAP_PX, timeAtClientX } from '../timeline/geometry';
import { addPresetAtPlayhead } from '../timeline/RowHeader';
import { timelineRows } from '../timeline/rows';
import { PresetIcon } from './PresetIcon';

interface Drop extends Placement {
  target: Target;
  trackId?: string;
  row: HTMLElement;
}

/** Where `preset` released at (x, y) would land, or null when not over a timeline row. */
function dropAt(preset: LibraryEntry, x: number, y: number, free: boolean): Drop | null {
  const row = (document.elementFromPoint(x, y) as HTMLElement | null)?.closest<HTMLElement>('[data-drop-row]');
  const lane = row?.querySelector<HTMLElement>('[data-lane]');
  if (!row || !lane) return null;
  const { doc } = useScene.getState();
  const zoom = useUi.getState().zoom;
  const target: Target = { kind: row.dataset.targetKind === 'group' ? 'group' : 'object', id: row.dataset.dropRow! };
  const placement = dropPlacement(doc, {
    target,
    stylization: preset.stylization,
    time: timeAtClientX(x, lane.getBoundingClientRect().left, zoom),
    threshold: SNAP_PX / zoom,
    playhead: usePlayback.getState().time,
    contacts: contactsOfTarget(doc, target),
    free,
  });
  return { ...placement, target, trackId: row.dataset.trackId, row };
}

const seconds = (t: number) => `${t.toFixed(2)} s`;

function PresetCard({ preset }: { preset: LibraryEntry }) {
  const ghost = useRef<HTMLDivElement>(null);
  const drag = useRef<{ x: number; y: number; moved: boolean; over: HTMLElement | null } | null>(null);

  const preview = useRef<HTMLDivElement | null>(null);

  /** Lights up the row under the pointer and outlines where the new clip would land in it. */
  const highlight = (drop: Drop | null) => {
    const state = drag.current!;
    const row = drop?.row ?? null;
    if (state.over !== row) {
      state.over?.classList.remove('drop-target');
      row?.classList.add('drop-target');
      state.over = row;
    }
    if (!drop) return preview.current?.remove();
    preview.current ??= Object.assign(document.createElement('div'), { className: 'drop-preview' });
    preview.current.dataset.testid = 'drop-preview';
    const zoom = useUi.getState().zoom;
    preview.current.style.left = `${drop.start * zoom}px`;
    preview.current.style.width = `${drop.duration * zoom}px`;
    preview.current.textContent = `${preset.label} ${seconds(drop.start)}–${seconds(drop.start + drop.duration)}`;
    preview.current.title = drop.reason === 'free' ? 'Placed freely (Alt)' : 'Hold Alt to place freely';
    drop.row.querySelector('[data-lane]')?.appendChild(preview.current);
  };
  const onPointerDown = (event: PointerEvent<HTMLButtonElement>) => {
    if (event.button !== 0) return;
    event.currentTarget.setPointerCapture(event.pointerId);
    drag.current = { x: event.clientX, y: event.clientY, moved: false, over: null };
  };
  const onPointerMove = (event: PointerEvent<HTMLButtonElement>) => {
    const state = drag.current;
    if (!state) return;
    if (!state.moved && Math.hypot(event.clientX - state.x, event.clientY - state.y) < 4) return;
    state.moved = true;
    if (ghost.current) {
      ghost.current.style.display = 'flex';
      ghost.current.style.transform = `translate(${event.clientX + 8}px, ${event.clientY + 8}px)`;
    }
    highlight(dropAt(preset, event.clientX, event.clientY, event.altKey));
  };
  const onPointerUp = (event: PointerEvent<HTMLButtonElement>) => {
    const state = drag.current;
    if (!state) return;
    highlight(null);
    drag.current = null;
    if (ghost.current) ghost.current.style.display = 'none';
    if (!state.moved) return addToSelection(preset);
    const drop = dropAt(preset, event.clientX, event.clientY, event.altKey);
    if (!drop) return;
    let clipId: string | null = null;
    useScene.getState().apply((doc) => {
      const result = addClip(doc, { target: drop.target, stylization: preset.stylization, start: drop.start, duration: drop.duration, trackId: drop.trackId, graphId: preset.graphId });
      clipId = result.clipId;
      return result.doc;
    }, `add ${preset.label} clip`);
    if (clipId) useUi.getState().selectClips([clipId]);
  };

  return (
    <li>
      <button
        type="button"
        className="preset-card"
        aria-label={`${preset.label}: ${preset.description}`}
        title={preset.description}
        onPointerDown={onPointerDown}
        onPointerMove={onPointerMove}
        onPointerUp={onPointerUp}
        // Enter or Space (a click with no pointer): added to the selected object at the playhead.
        onClick={(event) => event.detail === 0 && addToSelection(preset)}
        onPointerCancel={() => {
          if (drag.current) highlight(null);
          drag.current = null;
          if (ghost.current) ghost.current.style.display = 'none';
        }}
      >
        <PresetIcon stylization={preset.stylization} />
        {/* A preset is one line (its description is the tooltip); a stylization of the user's says what it is and where it runs. */}
        {preset.graphId ? (
          <span className="preset-text">
            <strong>{preset.label}</strong>
            <small>{preset.description}</small>
          </span>
        ) : (
          <strong className="preset-text">{preset.label}</strong>
        )}
      </button>
      <div ref={ghost} className="preset-ghost" aria-hidden="true">
        <PresetIcon stylization={preset.stylization} /> {preset.label}
      </div>
    </li>
  );
}

function addToSelection(preset: LibraryEntry): void {
  const objectId = useUi.getState().selectedObjectIds[0];
  const row = timelineRows(useScene.getState().doc).find((r) => r.target.kind === 'object' && r.id === objectId);
  if (row) addPresetAtPlayhead(row, preset.stylization, preset.graphId ? { id: preset.graphId, name: preset.label } : undefined);
  else useUi.getState().setStatus('Drag a preset onto a row of the timeline, or select an object first.');
}

export function LibraryPanel() {
  // Its entries, not the graphs: a curve drag changes a graph but no entry.
  const mine = useSceneValue(myStylizations);
  return (
    <aside className="library" aria-label="Preset library">
      <h2>Library</h2>
      <ul>
        {PRESETS.map((preset) => (
          <PresetCard key={preset.stylization} preset={preset} />
        ))}
      </ul>
      <h2 className="library-mine">My stylizations</h2>
      {mine.length ? (
        <ul aria-label="My stylizations">
          {mine.map((entry) => (
            <PresetCard key={entry.graphId} preset={entry} />
          ))}
        </ul>
      ) : (
        <p className="hint">None yet. In the node graph, set a cluster’s Effect to Custom, draw its curve and name it: it appears here.</p>
      )}
      <p className="hint">Drag a preset onto a row of the timeline, or click it to add it to the selected object.</p>
    </aside>
  );
}
