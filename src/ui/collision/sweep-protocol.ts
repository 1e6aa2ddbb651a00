// Messages between the page and the contact sweep worker.
import type { ContactMarker } from '../../engine/collision/sweep';
import type { SceneDoc } from '../../engine/schema';

export interface SweepRequest {
  id: number;
  doc: SceneDoc;
}

/**
 * A request as the page posts it: the document as its JSON text (io/scene-json.ts, built from the
 * pieces autosave keeps), not the document itself. Cloning a document at the clip limit takes the
 * main thread about 90 ms; the text, after an edit, a few.
 */
export interface SweepMessage {
  id: number;
  text: string;
}

export type SweepReply = { id: number; markers: ContactMarker[] } | { id: number; error: string };
