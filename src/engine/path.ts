// paper §4.1: a motion path is a 3D spline through the user's vertices whose Smoothness controls
// the curvature between two vertices (0 makes straight segments). The spline is three's
// centripetal CatmullRomCurve3 (no overshoot on unevenly spaced vertices); each segment is the
// Hermite cubic whose end tangents are Smoothness × the spline's, so 1 is the spline, 0 the chord,
// and anything between passes smoothly through every vertex (the tangents at a vertex keep the
// spline's direction), rounder as it grows. A corner vertex (a bounce's contact) is sharp: each
// side of it takes the tangent that makes its segment the parabola through the segment's ends
// with the other end's tangent (2 · chord − that tangent), the chord when both ends are corners.
//
// A path is baked once per path object into samples: every segment sampled on its own (so every
// vertex is a sample, reached exactly), as densely as its length asks within a memory bound, with
// the distance along the path at each sample and a table of equal distance steps. Each sample
// carries a rotation-minimising frame (double reflection, Wang et al. 2008), so an object turned
// to the path never flips or rolls. Reading a baked path is path-sampling.ts.
import { CatmullRomCurve3, Matrix4, Quaternion, Vector3 } from 'three';
import type { MotionPath } from './schema';

/** Sample spacing a smooth segment aims for, in scene units. */
export const SAMPLE_SPACING = 0.02;
/** Samples per smooth segment: at least, and at most. */
const MIN_SEGMENT_SAMPLES = 4;
const MAX_SEGMENT_SAMPLES = 256;
/** Memory bound of one baked path: 52 bytes a sample, so 1.7 MB at most. */
export const MAX_PATH_SAMPLES = 32_768;

export interface BakedPath {
  /** Number of samples (a vertex between two segments is two samples at one place). */
  count: number;
  /** xyz per sample. */
  points: Float32Array;
  /** Unit tangent per sample (each segment's own at its ends: corners stay sharp). */
  tangents: Float32Array;
  /**
   * The rotation-minimising frame per sample, as a quaternion (xyzw) taking +X to the tangent and
   * +Y to the frame's normal; neighbours in one hemisphere, so that a lerp between them is short.
   */
  frames: Float32Array;
  /** Distance along the path at each sample, non-decreasing, from 0 to `length`. */
  distances: Float64Array;
  /**
   * The lookup of a distance: `count` equal steps of the length, each with the last sample at or
   * before the step's start. Samples are nearly evenly spaced, so from there the sample holding a
   * distance is a step or two on, where a binary search would take log₂ count.
   */
  steps: Int32Array;
  /** Steps per unit of distance: count / length (0 on a path of no length). */
  stepScale: number;
  /** Sample index of each vertex (its first, for a vertex between two segments). */
  vertexSamples: Int32Array;
  /** The corner vertices (sharp at any Smoothness), ascending. */
  corners: Int32Array;
  length: number;
  closed: boolean;
}

const EPSILON = 1e-4;

/** The curve a path draws: per segment, a Hermite cubic with Smoothness × the centripetal Catmull-Rom's end tangents. */
export class PathCurve {
  readonly vertices: Vector3[];
  readonly segments: number;
  readonly smoothness: number;
  /** Each segment's tangents (d point / d s) at its start and its end, already times Smoothness. */
  private readonly startTangents: Vector3[];
  private readonly endTangents: Vector3[];
  constructor(path: Pick<MotionPath, 'points' | 'closed' | 'smoothness' | 'corners'>) {
    this.vertices = path.points.map(([x, y, z]) => new Vector3(x, y, z));
    this.segments = path.closed ? this.vertices.length : this.vertices.length - 1;
    this.smoothness = path.smoothness;
    const spline = new CatmullRomCurve3(this.vertices, path.closed, 'centripetal');
    this.startTangents = [];
    this.endTangents = [];
    const p = [new Vector3(), new Vector3(), new Vector3(), new Vector3()];
    for (let i = 0; i < this.segments; i++) {
      // A Catmull-Rom segment is a cubic in s: four points of it give its end derivatives exactly.
      for (let q = 0; q < 4; q++) spline.getPoint(Math.min(1, (i + q / 3) / this.segments), p[q]!);
      const [p0, p1, p2, p3] = p as [Vector3, Vector3, Vector3, Vector3];
      const k = this.smoothness / 2;
      this.startTangents.push(new Vector3().addScaledVector(p0, -11 * k).addScaledVector(p1, 18 * k).addScaledVector(p2, -9 * k).addScaledVector(p3, 2 * k));
      this.endTangents.push(new Vector3().addScaledVector(p3, 11 * k).addScaledVector(p2, -18 * k).addScaledVector(p1, 9 * k).addScaledVector(p0, -2 * k));
    }
    if (path.corners?.length) this.sharpenCorners(new Set(path.corners));
  }

  /** Gives each side of a corner vertex its parabola's tangent (see the top of this file). */
  private sharpenCorners(corners: ReadonlySet<number>): void {
    const n = this.vertices.length, k = this.smoothness;
    const chord = new Vector3();
    for (let i = 0; i < this.segments; i++) {
      const startSharp = corners.has(i), endSharp = corners.has((i + 1) % n);
      if (!startSharp && !endSharp) continue;
      chord.subVectors(this.vertices[(i + 1) % n]!, this.vertices[i]!).multiplyScalar(k);
      const start = this.startTangents[i]!, end = this.endTangents[i]!;
      if (startSharp && endSharp) {
        start.copy(chord);
        end.copy(chord);
      } else if (startSharp) start.copy(chord).multiplyScalar(2).sub(end);
      else end.copy(chord).multiplyScalar(2).sub(start);
    }
  }

  /** The point at `s` ∈ [0, 1] of segment `i`. */
  point(i: number, s: number, out: Vector3): Vector3 {
    const n = this.vertices.length;
    const a = this.vertices[i % n]!, b = this.vertices[(i + 1) % n]!;
    if (s <= 0) return out.copy(a);
    if (s >= 1) return out.copy(b);
    if (this.smoothness === 0) return out.copy(a).lerp(b, s);
    const s2 = s * s, s3 = s2 * s;
    return out
      .copy(a)
      .multiplyScalar(2 * s3 - 3 * s2 + 1)
      .addScaledVector(b, 3 * s2 - 2 * s3)
      .addScaledVector(this.startTangents[i]!, s3 - 2 * s2 + s)
      .addScaledVector(this.endTangents[i]!, s3 - s2);
  }

  /** d point / d s at `s` ∈ [0, 1] of segment `i` (the chord, at Smoothness 0). */
  derivative(i: number, s: number, out: Vector3): Vector3 {
    const n = this.vertices.length;
    const a = this.vertices[i % n]!, b = this.vertices[(i + 1) % n]!;
    if (this.smoothness === 0) return out.copy(b).sub(a);
    const s2 = s * s;
    return out
      .copy(b)
      .sub(a)
      .multiplyScalar(6 * s - 6 * s2)
      .addScaledVector(this.startTangents[i]!, 3 * s2 - 4 * s + 1)
      .addScaledVector(this.endTangents[i]!, 3 * s2 - 2 * s);
  }
}

const scratchA = new Vector3();

function segmentTangent(curve: PathCurve, i: number, s: number, out: Vector3): Vector3 {
  curve.derivative(i, s, out);
  if (out.lengthSq() < 1e-20) {
    // A cusp of the cubic (its derivative vanishes at a point): the direction it moves in around it.
    const s0 = Math.max(0, s - EPSILON), s1 = Math.min(1, s + EPSILON);
    curve.point(i, s1, out).sub(curve.point(i, s0, scratchA));
  }
  if (out.lengthSq() < 1e-20) {
    // A segment of zero length (two vertices at one place): its chord, or nothing.
    const n = curve.vertices.length;
    out.copy(curve.vertices[(i + 1) % n]!).sub(curve.vertices[i % n]!);
  }
  return out.lengthSq() < 1e-20 ? out.set(0, 0, 0) : out.normalize();
}

/** A unit vector perpendicular to `tangent`, as close to world up (+Y) as possible. */
export function referenceNormal(tangent: Vector3, out: Vector3): Vector3 {
  out.set(0, 1, 0).addScaledVector(tangent, -tangent.y);
  if (out.lengthSq() < 1e-6) out.set(0, 0, -1).addScaledVector(tangent, tangent.z);
  return out.normalize();
}

/** How many samples each segment gets: by its length, within the path's memory bound. */
function segmentSampleCounts(curve: PathCurve): Int32Array {
  const counts = new Int32Array(curve.segments);
  const n = curve.vertices.length;
  let total = 0;
  for (let i = 0; i < curve.segments; i++) {
    if (curve.smoothness === 0) counts[i] = 1;
    else {
      const chord = curve.vertices[i]!.distanceTo(curve.vertices[(i + 1) % n]!);
      counts[i] = Math.min(MAX_SEGMENT_SAMPLES, MIN_SEGMENT_SAMPLES + Math.ceil(chord / SAMPLE_SPACING));
    }
    total += counts[i]! + 1;
  }
  if (total > MAX_PATH_SAMPLES) {
    const scale = (MAX_PATH_SAMPLES - curve.segments) / (total - curve.segments);
    for (let i = 0; i < curve.segments; i++) counts[i] = Math.max(1, Math.floor(counts[i]! * scale));
  }
  return counts;
}

export function bakePath(path: MotionPath): BakedPath {
  const curve = new PathCurve(path);
  const counts = segmentSampleCounts(curve);
  let count = 0;
  for (let i = 0; i < counts.length; i++) count += counts[i]! + 1;
  const points = new Float32Array(count * 3);
  const tangents = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  const distances = new Float64Array(count);
  const vertexSamples = new Int32Array(path.points.length);
  const point = new Vector3(), previous = new Vector3(), tangent = new Vector3();
  let j = 0, distance = 0;
  for (let i = 0; i < curve.segments; i++) {
    const k = counts[i]!;
    if (i < vertexSamples.length) vertexSamples[i] = j;
    for (let m = 0; m <= k; m++, j++) {
      const s = m / k;
      curve.point(i, s, point);
      if (j > 0) distance += point.distanceTo(previous);
      previous.copy(point);
      point.toArray(points, j * 3);
      segmentTangent(curve, i, s, tangent).toArray(tangents, j * 3);
      distances[j] = distance;
    }
  }
  if (!path.closed) vertexSamples[path.points.length - 1] = count - 1;
  fillZeroTangents(tangents, count);
  transportFrames(points, tangents, normals, distances, count, path.closed);
  return { count, points, tangents, frames: frameQuaternions(tangents, normals, count), distances, steps: distanceSteps(distances, distance), stepScale: distance > 0 ? count / distance : 0, vertexSamples, corners: Int32Array.from(new Set(path.corners ?? [])).filter((c) => c < path.points.length).sort(), length: distance, closed: path.closed };
}

/** BakedPath.steps: for each of `distances.length` equal steps of `length`, the last sample at or before its start. */
function distanceSteps(distances: Float64Array, length: number): Int32Array {
  const count = distances.length;
  const steps = new Int32Array(count);
  for (let b = 0, j = 0; b < count; b++) {
    const start = (b / count) * length;
    while (j < count - 1 && distances[j + 1]! <= start) j++;
    steps[b] = j;
  }
  return steps;
}

/** BakedPath.frames: each sample's tangent and normal as one rotation, in the hemisphere of the one before. */
function frameQuaternions(tangents: Float32Array, normals: Float32Array, count: number): Float32Array {
  const frames = new Float32Array(count * 4);
  const t = new Vector3(), n = new Vector3(), b = new Vector3(), basis = new Matrix4(), q = new Quaternion(), previous = new Quaternion();
  for (let j = 0; j < count; j++) {
    t.fromArray(tangents, 3 * j);
    n.fromArray(normals, 3 * j).addScaledVector(t, -n.dot(t));
    if (n.lengthSq() < 1e-12) referenceNormal(t, n);
    else n.normalize();
    q.setFromRotationMatrix(basis.makeBasis(t, n, b.crossVectors(t, n)));
    if (j > 0 && q.dot(previous) < 0) q.set(-q.x, -q.y, -q.z, -q.w);
    q.toArray(frames, 4 * j);
    previous.copy(q);
  }
  return frames;
}

/** Samples of zero-length segments borrow a neighbour's tangent (+X on a path of one point). */
function fillZeroTangents(tangents: Float32Array, count: number): void {
  let last = -1;
  for (let j = 0; j < count; j++) {
    const zero = tangents[3 * j] === 0 && tangents[3 * j + 1] === 0 && tangents[3 * j + 2] === 0;
    if (!zero) last = j;
    else if (last >= 0) tangents.copyWithin(3 * j, 3 * last, 3 * last + 3);
  }
  const first = Array.from({ length: count }, (_, j) => j).find((j) => tangents[3 * j] !== 0 || tangents[3 * j + 1] !== 0 || tangents[3 * j + 2] !== 0);
  for (let j = 0; j < count; j++) {
    if (tangents[3 * j] !== 0 || tangents[3 * j + 1] !== 0 || tangents[3 * j + 2] !== 0) break;
    if (first === undefined) tangents[3 * j] = 1;
    else tangents.copyWithin(3 * j, 3 * first, 3 * first + 3);
  }
}

/**
 * Rotation-minimising frames by double reflection (Wang, Jüttler, Zheng, Liu 2008), starting from
 * the normal nearest world up. On a closed path the twist left after one round is spread evenly
 * along its length, so the frame meets itself.
 */
function transportFrames(points: Float32Array, tangents: Float32Array, normals: Float32Array, distances: Float64Array, count: number, closed: boolean): void {
  const x0 = new Vector3(), x1 = new Vector3(), t0 = new Vector3(), t1 = new Vector3(), r = new Vector3();
  const v = new Vector3(), tl = new Vector3(), turn = new Quaternion();
  referenceNormal(t0.fromArray(tangents, 0), r).toArray(normals, 0);
  for (let j = 1; j < count; j++) {
    x0.fromArray(points, 3 * (j - 1));
    x1.fromArray(points, 3 * j);
    t0.fromArray(tangents, 3 * (j - 1));
    t1.fromArray(tangents, 3 * j);
    transport(x0, x1, t0, t1, r, v, tl, turn);
    r.toArray(normals, 3 * j);
  }
  if (!closed || count < 2) return;
  // The frame after a round, carried across the closing vertex onto the first sample's tangent.
  t0.fromArray(tangents, 3 * (count - 1));
  t1.fromArray(tangents, 0);
  r.applyQuaternion(turn.setFromUnitVectors(t0, t1));
  const start = x0.fromArray(normals, 0);
  const twist = Math.atan2(v.crossVectors(r, start).dot(t1), r.dot(start));
  const length = distances[count - 1]!;
  if (!(length > 0) || Math.abs(twist) < 1e-9) return;
  for (let j = 1; j < count; j++) {
    t0.fromArray(tangents, 3 * j);
    r.fromArray(normals, 3 * j).applyAxisAngle(t0, (twist * distances[j]!) / length).toArray(normals, 3 * j);
  }
}

function transport(x0: Vector3, x1: Vector3, t0: Vector3, t1: Vector3, r: Vector3, v: Vector3, tl: Vector3, turn: Quaternion): void {
  v.subVectors(x1, x0);
  const c1 = v.lengthSq();
  if (c1 < 1e-16) {
    // Two samples at one place (a corner): the smallest rotation taking one tangent to the other.
    r.applyQuaternion(turn.setFromUnitVectors(t0, t1));
  } else {
    r.addScaledVector(v, (-2 / c1) * v.dot(r));
    tl.copy(t0).addScaledVector(v, (-2 / c1) * v.dot(t0));
    v.subVectors(t1, tl);
    const c2 = v.lengthSq();
    if (c2 > 1e-16) r.addScaledVector(v, (-2 / c2) * v.dot(r));
  }
  // Keep it exactly perpendicular and unit despite rounding.
  r.addScaledVector(t1, -r.dot(t1));
  if (r.lengthSq() < 1e-12) referenceNormal(t1, r);
  r.normalize();
}
