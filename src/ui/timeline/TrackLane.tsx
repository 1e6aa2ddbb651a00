import { memo } from 'react';
import type { Track } from '../../engine/schema';
import { deleteTrack, setTrackMuted } from '../../store/scene-edits';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { trackLabel } from './track-label';
import { ClipView } from './ClipView';
import { inWindow } from './time-window';
import type { TimelineRow } from './rows';

interface Props {
  row: TimelineRow;
  track: Track;
  zoom: number;
  selectedClipIds: readonly string[];
  /** The time the timeline draws (time-window.ts): clips outside it are left out. */
  windowStart: number;
  windowEnd: number;
}

/** One track: its header (stylization, mute, remove) and its lane of clips. */
export const TrackLane = memo(function TrackLane({ row, track, zoom, selectedClipIds, windowStart, windowEnd }: Props) {
  const label = useScene((state) => trackLabel(state.doc, track));
  const selected = useUi((state) => state.selectedTrackId === track.id);
  return (
    <div className={`tl-row track-row${track.muted ? ' muted' : ''}${selected ? ' selected-track' : ''}`} data-drop-row={row.id} data-target-kind={row.target.kind} data-track-id={track.id}>
      <div className="tl-header track-header">
        <span className="track-name">{label}</span>
        <button
          type="button"
          className="small"
          aria-pressed={track.muted}
          aria-label={`Mute ${label} track of ${row.name}`}
          title={track.muted ? 'Unmute' : 'Mute'}
          onClick={() => useScene.getState().apply((doc) => setTrackMuted(doc, track.id, !track.muted), track.muted ? 'unmute track' : 'mute track')}
        >
          M
        </button>
        <button type="button" className="small" aria-label={`Remove ${label} track of ${row.name}`} title="Remove track" onClick={() => useScene.getState().apply((doc) => deleteTrack(doc, track.id), 'remove track')}>
          ×
        </button>
      </div>
      <div className="tl-lane" data-lane>
        {track.clips.filter((clip) => inWindow({ start: windowStart, end: windowEnd }, clip.start, clip.start + clip.duration)).map((clip) => (
          <ClipView key={clip.id} track={track} trackName={label} clip={clip} zoom={zoom} selected={selectedClipIds.includes(clip.id)} />
        ))}
      </div>
    </div>
  );
});
