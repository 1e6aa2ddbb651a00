// Reading a baked path (path.ts) each frame: progress maps to distance (arc length), and the
// path's table of equal distance steps finds the sample in a step or two, allocation-free. Between
// samples, positions and tangents are lerped, and the frame is their quaternions' normalised lerp.
import { Vector3, type Quaternion } from 'three';
import type { BakedPath } from './path';
import { normalizeInPlace, setNormalized } from './unboxed';

const scratch = new Vector3();

/**
 * Progress along a path. The hot calls take it in an object: a double passed to a call V8 does
 * not inline is boxed, one allocation per call (see registry/types.ts TrackSample).
 */
export interface PathProgress {
  progress: number;
}
// Initialised with a fraction so that V8 stores the field as an unboxed double.
const scratchProgress: PathProgress = { progress: 0.5 };

/** The sample interval [j, j + 1] holding distance d, and where in it: the last j with distances[j] ≤ d. */
function locate(path: BakedPath, at: Readonly<PathProgress>): number {
  const u = at.progress;
  const d = (u < 0 ? 0 : u > 1 ? 1 : u) * path.length;
  const { distances, count } = path;
  // The step holding d starts at or before it, so its sample does too; walk on to the last one
  // (and back, should rounding have put the step's start an ulp past d).
  let lo = path.steps[Math.min(count - 1, (d * path.stepScale) | 0)]!;
  while (lo < count - 1 && distances[lo + 1]! <= d) lo++;
  while (lo > 0 && distances[lo]! > d) lo--;
  const j = Math.min(lo, count - 2);
  const span = distances[j + 1]! - distances[j]!;
  located[0] = span > 0 ? Math.min(1, Math.max(0, (d - distances[j]!) / span)) : 1;
  return j;
}
// Where in its interval `locate` found the distance. A typed array, not a `let`: writing a double to
// a module variable boxes it, one allocation per frame.
const located = new Float64Array(1);

/**
 * Interpolates samples j and j + 1 at the fraction `locate` left in `located[0]`. Writes the
 * fields directly: three's `set(x, y, z)` takes doubles, which are boxed when V8 does not inline it.
 */
function lerpAt(array: Float32Array, j: number, out: Vector3): Vector3 {
  const f = located[0]!;
  const a = 3 * j, b = a + 3;
  out.x = array[a]! + (array[b]! - array[a]!) * f;
  out.y = array[a + 1]! + (array[b + 1]! - array[a + 1]!) * f;
  out.z = array[a + 2]! + (array[b + 2]! - array[a + 2]!) * f;
  return out;
}

/** Position and tangent at progress u ∈ [0, 1] along the path's length. */
export function samplePath(path: BakedPath, u: number, position: Vector3, tangent?: Vector3): void {
  scratchProgress.progress = u;
  samplePathAt(path, scratchProgress, position, tangent);
}

/** samplePath with the progress in an object: allocation-free, for per-frame callers. */
export function samplePathAt(path: BakedPath, at: Readonly<PathProgress>, position: Vector3, tangent?: Vector3): void {
  if (path.count < 2) {
    position.fromArray(path.points, 0);
    tangent?.fromArray(path.tangents, 0);
    return;
  }
  const j = locate(path, at);
  lerpAt(path.points, j, position);
  if (tangent) normalizeInPlace(lerpAt(path.tangents, j, tangent));
}

/**
 * Positions at signed distances `offsets` (scene units) along the path from progress `at`, to `out`
 * (xyz each): round a closed path, and past an open one's end along the end's tangent. What the
 * arc reads about its object each frame (registry/actions/arc-writer.ts), in one call.
 */
export function samplePathOffsets(path: BakedPath, at: Readonly<PathProgress>, offsets: Float64Array, out: Float64Array): void {
  for (let i = 0, o = 0; i < offsets.length; i++, o += 3) {
    let u = at.progress + offsets[i]! / path.length;
    if (path.closed) u -= Math.floor(u);
    const on = u < 0 ? 0 : u > 1 ? 1 : u;
    if (path.count < 2) {
      out[o] = path.points[0]!;
      out[o + 1] = path.points[1]!;
      out[o + 2] = path.points[2]!;
      if (on === u) continue;
      scratch.fromArray(path.tangents, 0);
    } else {
      scratchProgress.progress = on;
      const j = locate(path, scratchProgress);
      lerpInto(path.points, j, out, o);
      if (on === u) continue;
      normalizeInPlace(lerpAt(path.tangents, j, scratch));
    }
    const beyond = (u - on) * path.length;
    out[o] = out[o]! + scratch.x * beyond;
    out[o + 1] = out[o + 1]! + scratch.y * beyond;
    out[o + 2] = out[o + 2]! + scratch.z * beyond;
  }
}

/** lerpAt into `out` at `offset` (xyz). */
function lerpInto(array: Float32Array, j: number, out: Float64Array, offset: number): void {
  const f = located[0]!;
  const a = 3 * j, b = a + 3;
  out[offset] = array[a]! + (array[b]! - array[a]!) * f;
  out[offset + 1] = array[a + 1]! + (array[b + 1]! - array[a + 1]!) * f;
  out[offset + 2] = array[a + 2]! + (array[b + 2]! - array[a + 2]!) * f;
}

/** The path's rotation-minimising frame at progress u as a rotation taking +X to the tangent and +Y to the frame's normal. */
export function pathFrame(path: BakedPath, u: number, out: Quaternion): Quaternion {
  scratchProgress.progress = u;
  return pathFrameAt(path, scratchProgress, out);
}

/** pathFrame with the progress in an object: allocation-free, for per-frame callers. */
export function pathFrameAt(path: BakedPath, at: Readonly<PathProgress>, out: Quaternion): Quaternion {
  if (path.count < 2) return out.identity();
  return frameAlong(path, locate(path, at), out);
}

/**
 * samplePathAt and pathFrameAt at one progress, with one search for it: what a motion path that
 * turns its object to the path needs each frame.
 */
export function samplePathAndFrameAt(path: BakedPath, at: Readonly<PathProgress>, position: Vector3, tangent: Vector3, frame: Quaternion): void {
  if (path.count < 2) {
    samplePathAt(path, at, position, tangent);
    frame.identity();
    return;
  }
  const j = locate(path, at);
  lerpAt(path.points, j, position);
  normalizeInPlace(lerpAt(path.tangents, j, tangent));
  frameAlong(path, j, frame);
}

/**
 * The frame at the place `locate` found: its two samples' frames lerped and normalised (the
 * samples are close, so this is the rotation between them within a hair of the slerp).
 */
function frameAlong(path: BakedPath, j: number, out: Quaternion): Quaternion {
  const f = located[0]!, q = path.frames;
  const a = 4 * j, b = a + 4;
  frameComponents[0] = q[a]! + (q[b]! - q[a]!) * f;
  frameComponents[1] = q[a + 1]! + (q[b + 1]! - q[a + 1]!) * f;
  frameComponents[2] = q[a + 2]! + (q[b + 2]! - q[a + 2]!) * f;
  frameComponents[3] = q[a + 3]! + (q[b + 3]! - q[a + 3]!) * f;
  return setNormalized(out, frameComponents);
}
const frameComponents = new Float64Array(4);

/** The segment (vertex index it starts at) holding the sample nearest `point`, and that sample's index. */
export function nearestSegment(path: BakedPath, point: Vector3): { segment: number; sample: number } {
  let best = 0, bestDistance = Infinity;
  for (let j = 0; j < path.count; j++) {
    const d = scratch.fromArray(path.points, 3 * j).distanceToSquared(point);
    if (d < bestDistance) {
      bestDistance = d;
      best = j;
    }
  }
  const samples = path.vertexSamples;
  let segment = 0;
  for (let v = 0; v < samples.length; v++) if (samples[v]! <= best) segment = v;
  // The last vertex of an open path ends a segment rather than starting one.
  if (!path.closed && segment >= samples.length - 1) segment = Math.max(0, samples.length - 2);
  return { segment, sample: best };
}
