// What a user does from an event marker: go to it, and add a squash there.
import type { ContactMarker } from '../../engine/collision/sweep';
import { addSquashAtContact, type SquashResult } from '../../store/contact-edits';
import { markerFrom, useContacts } from '../../store/contacts';
import { usePlayback } from '../../store/playback';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';

export function goToMarker(marker: ContactMarker, objectId: string): void {
  usePlayback.getState().setPlaying(false);
  usePlayback.getState().setTime(marker.start);
  useContacts.getState().select({ markerId: marker.id, objectId });
}

/** A squash centred on the contact, with stretches before and after, on the object of the row. */
export function addSquashAtMarker(marker: ContactMarker, objectId: string): void {
  const { normal } = markerFrom(marker, objectId);
  let result: SquashResult | null = null;
  useScene.getState().apply((doc) => {
    result = addSquashAtContact(doc, { objectId, time: marker.start, end: marker.end, point: marker.point, normal });
    return result.doc;
  }, 'add squash at contact');
  const done = result as SquashResult | null;
  if (!done) return;
  if (done.error !== null) {
    useUi.getState().setStatus(done.error);
    return;
  }
  useUi.getState().selectClips(done.clipIds);
  useUi.getState().setStatus(`Added a squash at the contact at ${marker.start.toFixed(2)} s${done.clipIds.length > 1 ? ', with stretches around it' : ''}.`);
}
