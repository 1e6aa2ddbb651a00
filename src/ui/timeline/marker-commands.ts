// What a user does from an event marker: go to it, and add a squash there.
import type { ContactMarker } from '../../engine/collision/sweep';
import { addSquashAtContact, addSquashAtEveryContact, type EveryContactResult, type SquashResult } from '../../store/contact-edits';
import { markerFrom, markersTouching, useContacts } from '../../store/contacts';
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

/** "Add squash here" at each of the object's contacts: one undo step, said in the status line. */
export function addSquashAtEveryMarker(objectId: string): void {
  const contacts = markersTouching(useContacts.getState().markers, new Set([objectId])).map((marker) => ({ objectId, time: marker.start, end: marker.end, point: marker.point, normal: markerFrom(marker, objectId).normal }));
  if (contacts.length === 0) {
    useUi.getState().setStatus('No contacts to squash at: this object touches nothing.');
    return;
  }
  let result: EveryContactResult | null = null;
  useScene.getState().apply((doc) => (result = addSquashAtEveryContact(doc, contacts)).doc, 'add squash at every contact');
  const done = result as EveryContactResult | null;
  if (!done) return;
  if (done.clipIds.length) useUi.getState().selectClips(done.clipIds);
  const already = done.skipped ? ` (${done.skipped} already had one)` : '';
  useUi.getState().setStatus(done.added ? `Added a squash at ${done.added} contact${done.added === 1 ? '' : 's'}${already}.` : `Every contact already has a squash${done.skipped > 1 ? ` (${done.skipped})` : ''}.`);
}
