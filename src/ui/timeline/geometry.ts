// Timeline layout constants and the time ↔ pixel mapping of a lane.
export const HEADER_WIDTH = 210;
export const ROW_HEIGHT = 30;
export const RULER_HEIGHT = 26;
/** Pointer distance from a clip's edge that grabs the edge for trimming. */
export const TRIM_HANDLE_PX = 7;
/** Pointer distance within which an edge snaps to another edge, the playhead or a marker. */
export const SNAP_PX = 8;
/** Extra time shown after the scene's end so clips can be dragged past it. */
export const TAIL_SECONDS = 2;

/** Time at a pointer's clientX over a lane whose left edge (at time 0) is at `laneLeft`. */
export function timeAtClientX(clientX: number, laneLeft: number, zoom: number): number {
  return Math.max(0, (clientX - laneLeft) / zoom);
}
