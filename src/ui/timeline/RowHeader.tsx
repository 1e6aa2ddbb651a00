import { useDismiss } from '../useDismiss';
import { useRef, useState } from 'react';
import { PRESETS, presetInfo } from '../../engine/presets';
import type { Stylization } from '../../engine/schema';
import { addClip } from '../../store/edits';
import { dropPlacement } from '../../store/drop-placement';
import { SNAP_PX } from './geometry';
import { renameGroup, renameObject, ungroup } from '../../store/scene-edits';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { PresetIcon } from '../library/PresetIcon';
import type { TimelineRow } from './rows';
import { contactsOfTarget, markersTouching, useContacts } from '../../store/contacts';
import { addSquashAtEveryMarker } from './marker-commands';

/** Adds a preset clip to a row at the playhead, for people who do not drag: placed as a drop there would be. */
export function addPresetAtPlayhead(row: TimelineRow, stylization: Stylization, graph?: { id: string; name: string }): void {
  let clipId: string | null = null;
  useScene.getState().apply((doc) => {
    const time = usePlayback.getState().time;
    const contacts = contactsOfTarget(doc, row.target);
    const { start, duration } = dropPlacement(doc, { target: row.target, stylization, time, threshold: SNAP_PX / useUi.getState().zoom, playhead: time, contacts, free: false });
    const result = addClip(doc, { target: row.target, stylization, start, duration, graphId: graph?.id });
    clipId = result.clipId;
    return result.doc;
  }, `add ${graph?.name ?? presetInfo(stylization).label} clip`);
  if (clipId) useUi.getState().selectClips([clipId]);
}

interface Props {
  row: TimelineRow;
  collapsed: boolean;
  selected: boolean;
}

export function RowHeader({ row, collapsed, selected }: Props) {
  const [editing, setEditing] = useState(false);
  const [menuOpen, setMenuOpen] = useState(false);
  const menu = useRef<HTMLDivElement>(null);
  useDismiss(menuOpen, menu, () => setMenuOpen(false));
  const isGroup = row.target.kind === 'group';
  const contacts = useContacts((state) => (isGroup ? 0 : markersTouching(state.markers, new Set([row.id])).length));
  const commitName = (name: string) => {
    setEditing(false);
    useScene.getState().apply((doc) => (isGroup ? renameGroup(doc, row.id, name) : renameObject(doc, row.id, name)), isGroup ? 'rename group' : 'rename object');
  };
  return (
    <div className={`tl-header row-header${selected ? ' selected' : ''}${menuOpen ? ' menu-open' : ''}`}>
      <button
        type="button"
        className="twisty"
        aria-expanded={!collapsed}
        aria-label={`${collapsed ? 'Expand' : 'Collapse'} ${row.name}`}
        onClick={() => useUi.getState().toggleRow(row.id)}
      >
        {collapsed ? '▸' : '▾'}
      </button>
      {editing ? (
        <input
          className="rename"
          aria-label={`Rename ${row.name}`}
          defaultValue={row.name}
          autoFocus
          onBlur={(event) => commitName(event.currentTarget.value)}
          onKeyDown={(event) => {
            if (event.key === 'Enter') commitName(event.currentTarget.value);
            if (event.key === 'Escape') setEditing(false);
          }}
        />
      ) : (
        <>
        {isGroup && <span className="group-badge">group</span>}
        <span
          className="row-name"
          title={isGroup ? `Group: ${row.detail}. Click to select, double-click to rename` : 'Double-click to rename'}
          onClick={(event) => (isGroup ? useUi.getState().selectGroup(row.id) : useUi.getState().selectObject(row.id, event.shiftKey))}
          onDoubleClick={() => setEditing(true)}
        >
          {row.name}
        </span>
        </>
      )}
      {isGroup && (
        <button type="button" className="small" aria-label={`Ungroup ${row.name}`} title="Ungroup (removes the group's tracks)" onClick={() => useScene.getState().apply((doc) => ungroup(doc, row.id), 'ungroup')}>
          ⊟
        </button>
      )}
      <div className="add-menu" ref={menu}>
        <button type="button" className="small" aria-label={`Add clip to ${row.name}`} aria-haspopup="menu" aria-expanded={menuOpen} onClick={() => setMenuOpen(!menuOpen)}>
          +
        </button>
        {menuOpen && (
          <ul role="menu" className="menu" aria-label={`Presets to add to ${row.name}`}>
            {PRESETS.map((preset) => (
              <li key={preset.stylization} role="none">
                <button
                  type="button"
                  role="menuitem"
                  onClick={() => {
                    setMenuOpen(false);
                    addPresetAtPlayhead(row, preset.stylization);
                  }}
                >
                  <PresetIcon stylization={preset.stylization} /> {preset.label}
                </button>
              </li>
            ))}
            {contacts > 0 && (
              <li role="none" className="menu-separated">
                <button
                  type="button"
                  role="menuitem"
                  onClick={() => {
                    setMenuOpen(false);
                    addSquashAtEveryMarker(row.id);
                  }}
                >
                  <PresetIcon stylization="squashStretch" /> Add squash at every contact ({contacts})
                </button>
              </li>
            )}
          </ul>
        )}
      </div>
    </div>
  );
}
