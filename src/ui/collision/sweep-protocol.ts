// Messages between the page and the contact sweep worker.
import type { ContactMarker } from '../../engine/collision/sweep';
import type { SceneDoc } from '../../engine/schema';

export interface SweepRequest {
  id: number;
  doc: SceneDoc;
}

export type SweepReply = { id: number; markers: ContactMarker[] } | { id: number; error: string };
