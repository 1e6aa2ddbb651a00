// One object's collision proxy in a collision world. Each frame `update` takes the object's pose
// and finds, from the lattice alone, bounds that hold the proxy however the lattice deforms it
// (the broad phase needs no more); only when a pair is tested does `prepare` deform the proxy,
// place it in the world and refit its BVH (built once, never rebuilt). An object that neither
// moved nor deformed since the last frame costs a comparison.
import { Box3, Matrix3, Matrix4, Vector3, type Triangle } from 'three';
import { LATTICE_FLOATS, LATTICE_POINTS, type LatticeBox } from '../ffd';
import type { Pose } from '../pose';
import { TriangleBVH } from './bvh';
import { LatticeDeformer } from './lattice-deformer';
import { normalMatrixOf, transformBox } from './transforms';
import type { ProxyMesh } from './proxy';

/**
 * A deformed proxy triangle may keep no less than this share of its rest area: degenerate
 * triangles make triangle–triangle tests report false contacts.
 */
const MIN_AREA_RATIO = 0.02;
/** Halvings of the lattice tried before falling back to the rest shape. */
const CLAMP_STEPS = 4;

const reachScratch = new Float64Array(6);

export class Collider {
  /** Model space → world, and for normals (current after `prepare`). */
  readonly matrix = new Matrix4();
  readonly normalMatrix = new Matrix3();
  /** A world box that holds the proxy however the lattice deforms it (the broad phase's), and its longest side. */
  readonly bounds = new Box3();
  boundsExtent = 0.5;
  /** The longest side of the proxy's world box (current after `prepare`). */
  boxExtent = 0.5;
  /** World velocity at this frame (the motion path's, from its curve at t), and its length. */
  readonly velocity = new Vector3();
  speed = 0;
  /** Incremented whenever the collider moved or changed shape, so unchanged pairs can be skipped. */
  version = 0;
  readonly triangleCount: number;
  /** The proxy's vertices in world space, and its BVH over them (both current after `prepare`). */
  readonly world: Float64Array;
  readonly bvh: TriangleBVH;
  readonly indices: Uint16Array;
  private readonly mesh: ProxyMesh;
  private readonly deformer: LatticeDeformer;
  private readonly deformed: Float64Array;
  /** Each triangle's rest area, doubled and squared (as doubleAreaSq measures it). */
  private readonly restArea: Float64Array;
  private readonly lattice = new Float64Array(LATTICE_FLOATS);
  /** The lattice the proxy shows: the pose's, times `share`. */
  private readonly applied = new Float64Array(LATTICE_FLOATS);
  private share = 1;
  private undeformed = true;
  private readonly box = new Box3();
  /** The rest proxy's box, per axis. */
  private readonly restMin = new Float64Array(3);
  private readonly restMax = new Float64Array(3);
  /** `bounds` in model space. */
  private readonly reach = new Box3();
  private readonly lastMatrix = new Matrix4();
  private fresh = true;
  private shapeStale = true;
  private placeStale = true;
  /** World normals, computed when a contact asks for them: each vertex's and the placement it is for. */
  private readonly normals: Float64Array;
  private readonly normalPlacement: Int32Array;
  private placement = 0;

  constructor(readonly objectIndex: number, readonly objectId: string, readonly latticeBox: LatticeBox, proxy: ProxyMesh) {
    this.mesh = proxy;
    this.indices = proxy.indices;
    this.triangleCount = proxy.indices.length / 3;
    const vertices = proxy.positions.length / 3;
    this.deformer = new LatticeDeformer(latticeBox, proxy.positions);
    this.deformed = Float64Array.from(proxy.positions);
    this.world = Float64Array.from(proxy.positions);
    this.normals = new Float64Array(3 * vertices);
    this.normalPlacement = new Int32Array(vertices).fill(-1);
    this.bvh = new TriangleBVH(proxy.positions, proxy.indices);
    const restBox = new Box3().setFromArray(proxy.positions);
    restBox.min.toArray(this.restMin);
    restBox.max.toArray(this.restMax);
    this.restArea = new Float64Array(this.triangleCount);
    for (let t = 0; t < this.triangleCount; t++) this.restArea[t] = doubleAreaSq(proxy.positions, proxy.indices, t);
  }

  /** Takes the object's pose and velocity at this frame; returns whether the collider moved or changed shape. */
  update(pose: Pose, velocity?: Vector3): boolean {
    if (velocity) this.velocity.copy(velocity);
    else this.velocity.set(0, 0, 0);
    const v = this.velocity;
    this.speed = Math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    let changed = this.fresh;
    if (this.fresh || !sameValues(this.lattice, pose.lattice)) {
      this.lattice.set(pose.lattice);
      this.findReach();
      this.shapeStale = true;
      changed = true;
    }
    this.matrix.compose(pose.position, pose.quaternion, pose.scale);
    if (changed || !this.matrix.equals(this.lastMatrix)) {
      this.lastMatrix.copy(this.matrix);
      transformBox(this.reach, this.matrix, this.bounds);
      const b = this.bounds;
      this.boundsExtent = Math.max(b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z);
      this.placeStale = true;
      changed = true;
    }
    this.fresh = false;
    if (changed) this.version++;
    return changed;
  }

  /** Deforms and places the proxy for this frame's pose, if it is not already. */
  prepare(): void {
    if (this.shapeStale) {
      this.deform();
      this.shapeStale = false;
      this.placeStale = true;
    }
    if (!this.placeStale) return;
    const m = this.matrix.elements, d = this.deformed, w = this.world;
    for (let v = 0; v < d.length; v += 3) {
      const x = d[v]!, y = d[v + 1]!, z = d[v + 2]!;
      w[v] = m[0]! * x + m[4]! * y + m[8]! * z + m[12]!;
      w[v + 1] = m[1]! * x + m[5]! * y + m[9]! * z + m[13]!;
      w[v + 2] = m[2]! * x + m[6]! * y + m[10]! * z + m[14]!;
    }
    this.bvh.refit(w);
    const b = this.bvh.bounds;
    this.box.min.fromArray(b, 0);
    this.box.max.fromArray(b, 3);
    this.boxExtent = Math.max(b[3]! - b[0]!, b[4]! - b[1]!, b[5]! - b[2]!);
    normalMatrixOf(this.matrix, this.normalMatrix);
    this.placement++;
    this.placeStale = false;
  }

  /** The proxy's world box (deforming and placing it first, if needed). */
  get worldBox(): Box3 {
    this.prepare();
    return this.box;
  }

  /** How much of the lattice the proxy shows after clamping (1 = all of it). */
  get latticeShare(): number {
    this.prepare();
    return this.share;
  }

  /** Triangle `t`'s corners in world space (after `prepare`). */
  worldTriangle(t: number, target: Triangle): Triangle {
    const w = this.world, i = this.indices;
    const a = 3 * i[3 * t]!, b = 3 * i[3 * t + 1]!, c = 3 * i[3 * t + 2]!;
    // Field by field: Vector3.set takes doubles as arguments (see transforms.ts).
    target.a.x = w[a]!, target.a.y = w[a + 1]!, target.a.z = w[a + 2]!;
    target.b.x = w[b]!, target.b.y = w[b + 1]!, target.b.z = w[b + 2]!;
    target.c.x = w[c]!, target.c.y = w[c + 1]!, target.c.z = w[c + 2]!;
    return target;
  }

  /** Vertex `v`'s world unit normal: its rest normal carried by the lattice (as the FFD shader carries it) and the pose. */
  vertexNormal(v: number, out: Vector3): Vector3 {
    const n = this.normals, o = 3 * v;
    if (this.normalPlacement[v] !== this.placement) {
      if (this.undeformed) for (let i = 0; i < 3; i++) n[o + i] = this.mesh.normals[o + i]!;
      else this.deformer.deformNormal(this.applied, v, this.mesh.normals, n);
      const e = this.normalMatrix.elements, x = n[o]!, y = n[o + 1]!, z = n[o + 2]!;
      const wx = e[0]! * x + e[3]! * y + e[6]! * z, wy = e[1]! * x + e[4]! * y + e[7]! * z, wz = e[2]! * x + e[5]! * y + e[8]! * z;
      const length = Math.sqrt(wx * wx + wy * wy + wz * wz) || 1;
      n[o] = wx / length, n[o + 1] = wy / length, n[o + 2] = wz / length;
      this.normalPlacement[v] = this.placement;
    }
    out.x = n[o]!, out.y = n[o + 1]!, out.z = n[o + 2]!;
    return out;
  }

  /**
   * The lattice's reach in model space: a point in the lattice's box moves within the box of the
   * moved control points (Bernstein weights are positive and sum to one), and so does it under a
   * lattice clamped by any share, with the rest grid; a proxy vertex outside the box moves as the
   * nearest point of the box does.
   */
  private findReach(): void {
    const box = this.latticeBox, r = reachScratch;
    for (let axis = 0; axis < 3; axis++) {
      let lo = box.min[axis]!, hi = box.max[axis]!;
      const step = Math.max(hi - lo, 1e-6) / 3; // as ffd.ts's restCoordinate
      for (let p = 0; p < LATTICE_POINTS; p++) {
        const moved = box.min[axis]! + step * ((p >> (2 * axis)) & 3) + this.lattice[3 * p + axis]!;
        if (moved < lo) lo = moved;
        if (moved > hi) hi = moved;
      }
      r[axis] = lo + Math.min(0, this.restMin[axis]! - box.min[axis]!);
      r[3 + axis] = hi + Math.max(0, this.restMax[axis]! - box.max[axis]!);
    }
    this.reach.min.fromArray(r, 0);
    this.reach.max.fromArray(r, 3);
  }

  /** Deforms the proxy by the lattice, halving the lattice while a triangle would degenerate. */
  private deform(): void {
    if (allZero(this.lattice)) {
      this.deformed.set(this.mesh.positions);
      this.applied.fill(0);
      this.share = 1;
      this.undeformed = true;
      return;
    }
    let share = 1;
    for (let step = 0; step <= CLAMP_STEPS; step++) {
      if (step === CLAMP_STEPS) share = 0;
      for (let i = 0; i < LATTICE_FLOATS; i++) this.applied[i] = this.lattice[i]! * share;
      this.deformer.deform(this.applied, this.deformed);
      if (share === 0 || !this.degenerate()) break;
      share /= 2;
    }
    this.share = share;
    this.undeformed = share === 0;
  }

  private degenerate(): boolean {
    for (let t = 0; t < this.triangleCount; t++) {
      if (doubleAreaSq(this.deformed, this.indices, t) < MIN_AREA_RATIO * MIN_AREA_RATIO * this.restArea[t]!) return true;
    }
    return false;
  }
}

/** A triangle's area, doubled and squared (so no square root). */
function doubleAreaSq(positions: ArrayLike<number>, index: ArrayLike<number>, triangle: number): number {
  const a = 3 * index[3 * triangle]!, b = 3 * index[3 * triangle + 1]!, c = 3 * index[3 * triangle + 2]!;
  const abx = positions[b]! - positions[a]!, aby = positions[b + 1]! - positions[a + 1]!, abz = positions[b + 2]! - positions[a + 2]!;
  const acx = positions[c]! - positions[a]!, acy = positions[c + 1]! - positions[a + 1]!, acz = positions[c + 2]! - positions[a + 2]!;
  const x = aby * acz - abz * acy, y = abz * acx - abx * acz, z = abx * acy - aby * acx;
  return x * x + y * y + z * z;
}

function allZero(values: Float64Array): boolean {
  for (let i = 0; i < values.length; i++) if (values[i] !== 0) return false;
  return true;
}

function sameValues(a: Float64Array, b: Float64Array): boolean {
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
