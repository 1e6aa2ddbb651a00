// Physical timing of a motion path clip (Easing "Physical"): the path's corners split it into hops,
// and the object travels each hop as a thrown body would, slow at the top and fast at the floor.
//
// A body thrown under gravity g is at height y, a height H below its top, √(2H/g) after the top
// (or before it): so with heights measured along the path, the time at every sample follows from
// its height alone, whatever the hop's width. A hop from height yₐ up to its top y* and down to
// y_b lasts √(y* − yₐ) + √(y* − y_b) in units of √(2/g) (a hop of height h, 2√h), and the clip's
// duration sets g. A hop with no height (the object rolls along the floor) keeps the mean speed
// of the others. The result is an Animation curve, progress against time: a point at each
// contact (with the speed on each side of it, which differ: that is the bounce) and at each top.
import type { CurvePoint } from './schema';
import type { BakedPath } from './path';

/** Below this share of the path's length a hop has no height: its time comes from its length. */
const FLAT = 1e-4;

interface Hop {
  /** Its first and last sample. */
  first: number;
  last: number;
  /** The sample at its top. */
  top: number;
  /** How long it lasts, in units of √(2/g) (a time per sample is found later). */
  duration: number;
  /** Whether it has height, so gravity times it (else its length does). */
  ballistic: boolean;
}

const cache = new WeakMap<BakedPath, readonly CurvePoint[] | null>();

/**
 * The physical curve of a path with corners (cached per baked path); null when no hop has any
 * height (a flat or cornerless path has no gravity to follow).
 */
export function physicalCurve(path: BakedPath): readonly CurvePoint[] | null {
  let curve = cache.get(path);
  if (curve === undefined) cache.set(path, (curve = buildCurve(path)));
  return curve;
}

function buildCurve(path: BakedPath): CurvePoint[] | null {
  if (path.corners.length === 0 || path.length <= 0) return null;
  const hops = splitIntoHops(path);
  const y = (j: number) => path.points[3 * j + 1]!;
  const flatHeight = FLAT * path.length;
  let ballisticLength = 0, ballisticTime = 0;
  for (const hop of hops) {
    const up = Math.max(0, y(hop.top) - y(hop.first)), down = Math.max(0, y(hop.top) - y(hop.last));
    if (Math.max(up, down) <= flatHeight) continue;
    hop.duration = Math.sqrt(up) + Math.sqrt(down);
    hop.ballistic = true;
    ballisticLength += path.distances[hop.last]! - path.distances[hop.first]!;
    ballisticTime += hop.duration;
  }
  if (ballisticTime === 0) return null;
  const meanSpeed = ballisticLength / ballisticTime;
  for (const hop of hops) if (!hop.ballistic) hop.duration = (path.distances[hop.last]! - path.distances[hop.first]!) / meanSpeed;

  // The time of every sample, then the curve through the contacts and tops.
  const times = new Float64Array(path.count);
  let start = 0;
  for (const hop of hops) {
    timeSamples(path, hop, start, meanSpeed, times);
    start += hop.duration;
  }
  const total = start;
  const points: CurvePoint[] = [];
  // A contact ends one hop and starts the next: one point, the first's in-tangent and the next's out.
  const add = (j: number, inSlope: number, outSlope: number) => {
    const time = times[j]! / total;
    const previous = points[points.length - 1];
    if (previous && time - previous.time < 1e-9) {
      previous.outTangent = outSlope;
      return;
    }
    points.push({ time, value: path.distances[j]! / path.length, inTangent: inSlope, outTangent: outSlope });
  };
  // Slopes in the curve's units (progress per clip time), from the nearest sample on each side
  // that is elsewhere (a vertex is two samples at one place).
  const slope = (from: number, to: number) => {
    const dt = times[to]! - times[from]!;
    return dt > 0 ? ((path.distances[to]! - path.distances[from]!) / path.length) * (total / dt) : 0;
  };
  const before = (j: number) => {
    let k = j - 1;
    while (k > 0 && path.distances[k]! >= path.distances[j]!) k--;
    return slope(Math.max(0, k), j);
  };
  const after = (j: number) => {
    let k = j + 1;
    while (k < path.count - 1 && path.distances[k]! <= path.distances[j]!) k++;
    return slope(j, Math.min(path.count - 1, k));
  };
  for (const hop of hops) {
    add(hop.first, 0, after(hop.first));
    if (hop.top > hop.first && hop.top < hop.last) add(hop.top, before(hop.top), after(hop.top));
    add(hop.last, before(hop.last), 0);
  }
  // The first point's in-tangent and the last's out-tangent lie outside the clip.
  points[0]!.inTangent = 0;
  points[points.length - 1]!.outTangent = 0;
  return points;
}

/** The path's samples split at its corners, each hop with its top (duration still 0). */
function splitIntoHops(path: BakedPath): Hop[] {
  const bounds = [0];
  for (const corner of path.corners) {
    const j = path.vertexSamples[corner]!;
    if (j > bounds[bounds.length - 1]! && j < path.count - 1) bounds.push(j);
  }
  bounds.push(path.count - 1);
  const hops: Hop[] = [];
  for (let h = 0; h + 1 < bounds.length; h++) {
    const first = bounds[h]!, last = bounds[h + 1]!;
    let top = first;
    for (let j = first; j <= last; j++) if (path.points[3 * j + 1]! > path.points[3 * top + 1]!) top = j;
    hops.push({ first, last, top, duration: 0, ballistic: false });
  }
  return hops;
}

/**
 * Each sample's time within its hop, from `start`: by its height below the top (monotone, so a
 * hop that dips on the way up waits rather than runs back), or by distance on a flat hop.
 */
function timeSamples(path: BakedPath, hop: Hop, start: number, meanSpeed: number, times: Float64Array): void {
  const y = (j: number) => path.points[3 * j + 1]!;
  const top = y(hop.top);
  const up = Math.sqrt(Math.max(0, top - y(hop.first)));
  let latest = 0;
  for (let j = hop.first; j <= hop.last; j++) {
    let t: number;
    if (!hop.ballistic) t = (path.distances[j]! - path.distances[hop.first]!) / meanSpeed;
    else if (j <= hop.top) t = up - Math.sqrt(Math.max(0, top - y(j)));
    else t = up + Math.sqrt(Math.max(0, top - y(j)));
    latest = Math.min(hop.duration, Math.max(latest, t));
    times[j] = start + latest;
  }
}
