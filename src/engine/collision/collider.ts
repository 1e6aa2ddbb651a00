// One object's collision proxy in a collision world: its BVH (three-mesh-bvh), built once and
// refit — never rebuilt — when the lattice deforms it; its world matrix; and its world box for the
// broad phase. An object that neither moved nor deformed since the last frame costs a comparison.
import { Box3, BufferAttribute, BufferGeometry, Matrix3, Matrix4, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { deformPositions, LATTICE_FLOATS, type LatticeBox } from '../ffd';
import type { Pose } from '../pose';
import type { ProxyMesh } from './proxy';

/**
 * A deformed proxy triangle may keep no less than this share of its rest area: degenerate
 * triangles make `intersectsGeometry` and triangle–triangle tests report false contacts.
 */
const MIN_AREA_RATIO = 0.02;
/** Halvings of the lattice tried before falling back to the rest shape. */
const CLAMP_STEPS = 4;

const ab = new Vector3(), ac = new Vector3(), cross = new Vector3();

export class Collider {
  readonly geometry = new BufferGeometry();
  readonly bvh: MeshBVH;
  /** Model space → world, and back. */
  readonly matrix = new Matrix4();
  readonly inverse = new Matrix4();
  /** Model-space direction → world, for normals. */
  readonly normalMatrix = new Matrix3();
  readonly worldBox = new Box3();
  /** The largest axis scale of the world matrix: model-space lengths times this bound world ones. */
  maxScale = 1;
  /** World velocity at this frame (the motion path's, from its curve at t), and its length. */
  readonly velocity = new Vector3();
  speed = 0;
  /** Incremented whenever the collider moved or changed shape, so unchanged pairs can be skipped. */
  version = 0;
  /** How much of the lattice the proxy shows after clamping (1 = all of it). */
  latticeShare = 1;
  private readonly rest: Float32Array;
  private readonly deformed: Float32Array;
  private readonly restArea: Float64Array;
  private readonly lattice = new Float64Array(LATTICE_FLOATS);
  private readonly scaled = new Float64Array(LATTICE_FLOATS);
  private readonly localBox = new Box3();
  private readonly lastMatrix = new Matrix4();
  private fresh = true;

  constructor(readonly objectIndex: number, readonly objectId: string, readonly box: LatticeBox, proxy: ProxyMesh) {
    this.rest = proxy.positions;
    this.deformed = Float32Array.from(proxy.positions);
    this.geometry.setAttribute('position', new BufferAttribute(this.deformed, 3));
    // The BVH reorders the index in place: a copy, so the shared proxy stays as it was.
    this.geometry.setIndex(new BufferAttribute(Uint16Array.from(proxy.indices), 1));
    this.bvh = new MeshBVH(this.geometry, { targetLeafSize: 4 });
    // closestPointToGeometry walks the other geometry's BVH when it has one.
    (this.geometry as BufferGeometry & { boundsTree?: MeshBVH }).boundsTree = this.bvh;
    this.geometry.boundingBox = new Box3();
    this.bvh.getBoundingBox(this.geometry.boundingBox);
    this.localBox.copy(this.geometry.boundingBox);
    const index = this.geometry.index!.array as Uint16Array;
    this.restArea = new Float64Array(index.length / 3);
    for (let t = 0; t < this.restArea.length; t++) this.restArea[t] = triangleArea(this.rest, index, t);
  }

  /** Takes the object's pose and velocity at this frame; returns whether the collider moved or changed shape. */
  update(pose: Pose, velocity?: Vector3): boolean {
    if (velocity) this.velocity.copy(velocity);
    else this.velocity.set(0, 0, 0);
    this.speed = this.velocity.length();
    let changed = this.fresh;
    const latticeChanged = this.fresh || !sameValues(this.lattice, pose.lattice);
    if (latticeChanged) {
      this.lattice.set(pose.lattice);
      this.deform();
      changed = true;
    }
    this.matrix.compose(pose.position, pose.quaternion, pose.scale);
    if (changed || !this.matrix.equals(this.lastMatrix)) {
      this.lastMatrix.copy(this.matrix);
      this.inverse.copy(this.matrix).invert();
      this.normalMatrix.getNormalMatrix(this.matrix);
      this.maxScale = this.matrix.getMaxScaleOnAxis();
      this.worldBox.copy(this.localBox).applyMatrix4(this.matrix);
      changed = true;
    }
    this.fresh = false;
    if (changed) this.version++;
    return changed;
  }

  /** Deforms the proxy by the lattice, halving the lattice while a triangle would degenerate. */
  private deform(): void {
    let share = 1;
    for (let step = 0; step <= CLAMP_STEPS; step++) {
      if (step === CLAMP_STEPS) share = 0;
      for (let i = 0; i < LATTICE_FLOATS; i++) this.scaled[i] = this.lattice[i]! * share;
      deformPositions(this.box, this.scaled, this.rest, this.deformed);
      if (share === 0 || !this.degenerate()) break;
      share /= 2;
    }
    this.latticeShare = share;
    this.bvh.refit();
    this.bvh.getBoundingBox(this.localBox);
    this.geometry.boundingBox!.copy(this.localBox);
  }

  private degenerate(): boolean {
    const index = this.geometry.index!.array as Uint16Array;
    for (let t = 0; t < this.restArea.length; t++) {
      if (triangleArea(this.deformed, index, t) < MIN_AREA_RATIO * this.restArea[t]!) return true;
    }
    return false;
  }
}

function triangleArea(positions: Float32Array, index: ArrayLike<number>, triangle: number): number {
  const a = 3 * index[3 * triangle]!, b = 3 * index[3 * triangle + 1]!, c = 3 * index[3 * triangle + 2]!;
  ab.set(positions[b]! - positions[a]!, positions[b + 1]! - positions[a + 1]!, positions[b + 2]! - positions[a + 2]!);
  ac.set(positions[c]! - positions[a]!, positions[c + 1]! - positions[a + 1]!, positions[c + 2]! - positions[a + 2]!);
  return cross.crossVectors(ab, ac).length() / 2;
}

function sameValues(a: Float64Array, b: Float64Array): boolean {
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
