// paper §4.1 event markers (Figure 1c) on an object's row: a diamond where each contact starts and
// a band to where it ends. Hover or select one for the other object, the point and the normal;
// click it to go there; right-click (or the button in its details) to add a squash there.
import { memo, useEffect, useMemo, useRef, useState } from 'react';
import { createPortal } from 'react-dom';
import type { ContactMarker } from '../../engine/collision/sweep';
import type { Vec3 } from '../../engine/schema';
import { markerFrom, markersTouching, useContacts } from '../../store/contacts';
import { useScene } from '../../store/scene-store';
import { useDismiss } from '../useDismiss';
import { addSquashAtEveryMarker, addSquashAtMarker, goToMarker } from './marker-commands';

const HOVER_GRACE_MS = 200;
/** Room the details need below a marker (px), about their height. */
const DETAILS_HEIGHT = 120;
const vector = (v: Vec3) => `(${v.map((x) => (Math.abs(x) < 0.005 ? 0 : x).toFixed(2)).join(', ')})`;

export const ContactMarkers = memo(function ContactMarkers({ objectId, zoom }: { objectId: string; zoom: number }) {
  const markers = useContacts((state) => state.markers);
  // While a newer document is being swept, the markers shown are the last ones: drawn faded.
  const stale = useContacts((state) => state.sweeping);
  const mine = useMemo(() => markersTouching(markers, new Set([objectId])), [markers, objectId]);
  return (
    <>
      {mine.map((marker) => (
        <MarkerView key={marker.id} marker={marker} objectId={objectId} zoom={zoom} stale={stale} />
      ))}
    </>
  );
});

function frames(marker: ContactMarker): string {
  if (marker.endFrame === marker.startFrame) return `Frame ${marker.startFrame} (${marker.start.toFixed(2)} s)`;
  return `Frames ${marker.startFrame}–${marker.endFrame} (${marker.start.toFixed(2)}–${marker.end.toFixed(2)} s)`;
}

function MarkerView({ marker, objectId, zoom, stale }: { marker: ContactMarker; objectId: string; zoom: number; stale: boolean }) {
  const { otherId, normal } = markerFrom(marker, objectId);
  const otherName = useScene((state) => state.doc.objects.find((o) => o.id === otherId)?.name ?? otherId);
  const selected = useContacts((state) => state.selected?.markerId === marker.id && state.selected.objectId === objectId);
  const [hovered, setHovered] = useState(false);
  const [menuAt, setMenuAt] = useState<{ x: number; y: number } | null>(null);
  const button = useRef<HTMLButtonElement>(null);
  const details = useRef<HTMLDivElement>(null);
  const menu = useRef<HTMLUListElement>(null);
  const leaveTimer = useRef(0);
  useDismiss(menuAt !== null, menu, () => setMenuAt(null));
  // A selected marker keeps its details open until a press elsewhere (or Escape).
  useEffect(() => {
    if (!selected) return;
    const inside = (target: EventTarget | null) => button.current?.contains(target as Node) || details.current?.contains(target as Node);
    const onPointerDown = (event: PointerEvent) => !inside(event.target) && useContacts.getState().select(null);
    const onKeyDown = (event: KeyboardEvent) => event.key === 'Escape' && useContacts.getState().select(null);
    window.addEventListener('pointerdown', onPointerDown);
    window.addEventListener('keydown', onKeyDown);
    return () => {
      window.removeEventListener('pointerdown', onPointerDown);
      window.removeEventListener('keydown', onKeyDown);
    };
  }, [selected]);
  useEffect(() => () => clearTimeout(leaveTimer.current), []);
  const enter = () => {
    clearTimeout(leaveTimer.current);
    setHovered(true);
    useContacts.getState().hover({ markerId: marker.id, objectId });
  };
  const leave = () => {
    clearTimeout(leaveTimer.current);
    leaveTimer.current = window.setTimeout(() => {
      setHovered(false);
      if (useContacts.getState().hovered?.markerId === marker.id) useContacts.getState().hover(null);
    }, HOVER_GRACE_MS);
  };

  const label = `Contact with ${otherName} at ${marker.start.toFixed(2)} s`;
  const rect = (hovered || selected) && button.current ? button.current.getBoundingClientRect() : null;
  return (
    <>
      <div className={`contact-span${stale ? ' stale' : ''}`} style={{ left: marker.start * zoom, width: (marker.end - marker.start) * zoom }} aria-hidden="true" />
      <button
        ref={button}
        type="button"
        className={`contact-marker${selected ? ' selected' : ''}${stale ? ' stale' : ''}`}
        style={{ left: marker.start * zoom }}
        aria-label={label}
        aria-pressed={selected}
        data-marker-id={marker.id}
        onPointerDown={(event) => event.stopPropagation()}
        onPointerEnter={enter}
        onPointerLeave={leave}
        onFocus={enter}
        onBlur={leave}
        onClick={() => goToMarker(marker, objectId)}
        onContextMenu={(event) => {
          event.preventDefault();
          setMenuAt({ x: event.clientX, y: event.clientY });
        }}
      />
      {rect && !menuAt &&
        createPortal(
          <div
            ref={details}
            role="tooltip"
            className="contact-details"
            // Below the marker, or above it when the window has no room below.
            style={rect.bottom + DETAILS_HEIGHT < window.innerHeight ? { left: rect.left + rect.width / 2, top: rect.bottom + 4 } : { left: rect.left + rect.width / 2, bottom: window.innerHeight - rect.top + 4 }}
            onPointerEnter={enter}
            onPointerLeave={leave}
          >
            <strong>Contact with {otherName}</strong>
            {stale && <em>Finding contacts again after your edit…</em>}
            <span>{frames(marker)}</span>
            <span>Point {vector(marker.point)}</span>
            <span title="Pointing from the other object into this one">Normal {vector(normal)}</span>
            <button type="button" className="small" onClick={() => addSquashAtMarker(marker, objectId)}>
              Add squash here
            </button>
          </div>,
          document.body,
        )}
      {menuAt &&
        createPortal(
          <ul ref={menu} role="menu" className="menu contact-menu" aria-label={label} style={{ left: menuAt.x, top: menuAt.y }}>
            <li role="none">
              <button type="button" role="menuitem" onClick={() => { setMenuAt(null); addSquashAtMarker(marker, objectId); }}>
                Add squash here
              </button>
            </li>
            <li role="none">
              <button type="button" role="menuitem" onClick={() => { setMenuAt(null); addSquashAtEveryMarker(objectId); }}>
                Add squash at every contact
              </button>
            </li>
            <li role="none">
              <button type="button" role="menuitem" onClick={() => { setMenuAt(null); goToMarker(marker, objectId); }}>
                Go to contact
              </button>
            </li>
          </ul>,
          document.body,
        )}
    </>
  );
}
