// Event markers as the timeline shows them (paper §4.1): derived from the document by the sweep
// worker, never stored in it, so nothing here is undone. Ephemeral state, like ui-store's.
import { create } from 'zustand';
import type { ContactMarker } from '../engine/collision/sweep';
import type { SceneDoc } from '../engine/schema';
import { targetObjectIds, type Target } from './edits';

export interface ContactsState {
  markers: readonly ContactMarker[];
  /** The document the markers were swept from (the current one, unless a sweep is running). */
  sweptDoc: SceneDoc | null;
  /** Whether a sweep of a newer document is running. */
  sweeping: boolean;
  /** Why the last sweep failed, if it did. */
  error: string | null;
  /** The marker clicked last, with the row (object) it was clicked on: its details stay open. */
  selected: { markerId: string; objectId: string } | null;
  /** The marker under the pointer (or focused), seen from its row's object. */
  hovered: { markerId: string; objectId: string } | null;
  select(selected: ContactsState['selected']): void;
  hover(hovered: ContactsState['hovered']): void;
}

export const useContacts = create<ContactsState>()((set) => ({
  markers: [],
  sweptDoc: null,
  sweeping: false,
  error: null,
  selected: null,
  hovered: null,
  select(selected) {
    set({ selected });
  },
  hover(hovered) {
    set({ hovered });
  },
}));

/** The times clip edges snap to: where each contact starts and ends. */
export function markerTimes(): number[] {
  return useContacts.getState().markers.flatMap((m) => (m.end > m.start ? [m.start, m.end] : [m.start]));
}

/** The marker as seen from one of its two objects: the other one, and the normal pointing into this one. */
export function markerFrom(marker: ContactMarker, objectId: string): { otherId: string; normal: ContactMarker['normal'] } {
  if (marker.a === objectId) return { otherId: marker.b, normal: marker.normal };
  return { otherId: marker.a, normal: [-marker.normal[0] + 0, -marker.normal[1] + 0, -marker.normal[2] + 0] };
}

/** The markers of the contacts any of `objectIds` takes part in. */
export function markersTouching(markers: readonly ContactMarker[], objectIds: ReadonlySet<string>): ContactMarker[] {
  return markers.filter((m) => objectIds.has(m.a) || objectIds.has(m.b));
}

/** The current markers of a timeline row's target: its object's, or its members'. */
export function contactsOfTarget(doc: SceneDoc, target: Target): ContactMarker[] {
  return markersTouching(useContacts.getState().markers, new Set(targetObjectIds(doc, target)));
}
