// paper §4.2.3 and §5.2 follow through: "some parts of an object lag behind other parts near the
// source of motion due to inertia". A Bend Deformation whose direction is opposite to the object's
// current velocity (in object space, across its length axis), so the far end trails the motion.
// The same curved bend as bend.ts (a circle pinned at the Bend Center), with a direction that
// changes every frame.
import { Vector3 } from 'three';
import { bernstein, boxSize, LATTICE_POINTS, restCoordinate, type LatticeBox } from '../../ffd';
import type { LatticeWriter } from '../../lattice-accumulator';

const sines = new Float64Array(LATTICE_POINTS);
const halfVersines = new Float64Array(LATTICE_POINTS);
const alongLength = new Float64Array(LATTICE_POINTS);
const alongDirection = new Float64Array(LATTICE_POINTS);

export class MotionBendWriter implements LatticeWriter {
  /** This frame's amount, [0]: a typed array, whose stores never box a double (a field's may). */
  readonly amount = new Float64Array(1);
  /** Unit direction to bend towards this frame (across `length`); set by `aimAgainst`. */
  readonly direction = new Vector3();
  /** [0]: the size of the motion across `length` that `aimAgainst` was given (0 when none). */
  readonly across = new Float64Array(1);
  /** Each control point relative to the centre, xyz. */
  private readonly rest = new Float64Array(LATTICE_POINTS * 3);
  /** Distinct length coordinates and each point's index into them. */
  private readonly lengths: Float64Array;
  private readonly lengthIndex = new Uint8Array(LATTICE_POINTS);

  constructor(
    readonly length: Vector3,
    /** Curvature at amount 1. */
    readonly curvature: number,
    center: Vector3,
    box: LatticeBox,
    private readonly pinWeights: Float64Array,
  ) {
    const distinct: number[] = [];
    for (let p = 0; p < LATTICE_POINTS; p++) {
      const v = new Vector3(restCoordinate(box, p, 0), restCoordinate(box, p, 1), restCoordinate(box, p, 2)).sub(center);
      v.toArray(this.rest, 3 * p);
      const s = v.dot(length);
      let u = distinct.findIndex((d) => Math.abs(d - s) < 1e-12);
      if (u < 0) u = distinct.push(s) - 1;
      this.lengthIndex[p] = u;
    }
    this.lengths = Float64Array.from(distinct);
  }

  /**
   * Bends away from `motion` (any length; only its part across the length axis counts). False when
   * there is none. Takes a vector, not numbers: a number passed to a call may be boxed.
   */
  aimAgainst(motion: Vector3): boolean {
    const L = this.length;
    const x = -motion.x, y = -motion.y, z = -motion.z;
    const along = x * L.x + y * L.y + z * L.z;
    // Field by field: three's set, length and divideScalar pass doubles, which V8 may box.
    const dx = x - along * L.x, dy = y - along * L.y, dz = z - along * L.z;
    const size = Math.sqrt(dx * dx + dy * dy + dz * dz);
    this.across[0] = size;
    if (size < 1e-9) return false;
    const D = this.direction;
    D.x = dx / size;
    D.y = dy / size;
    D.z = dz / size;
    return true;
  }

  addTo(lattice: Float64Array): void {
    const k = this.curvature * this.amount[0]!;
    if (Math.abs(k) < 1e-12) return;
    const radius = 1 / k;
    for (let u = 0; u < this.lengths.length; u++) {
      const theta = k * this.lengths[u]!;
      sines[u] = Math.sin(theta);
      const half = Math.sin(theta / 2);
      halfVersines[u] = 2 * half * half;
    }
    const D = this.direction, L = this.length;
    let pinS = 0, pinA = 0;
    for (let p = 0, v = 0; p < LATTICE_POINTS; p++, v += 3) {
      const u = this.lengthIndex[p]!;
      const a = this.rest[v]! * D.x + this.rest[v + 1]! * D.y + this.rest[v + 2]! * D.z;
      const arm = radius - a;
      const ds = (alongLength[p] = arm * sines[u]! - this.lengths[u]!);
      const da = (alongDirection[p] = arm * halfVersines[u]!);
      pinS += this.pinWeights[p]! * ds;
      pinA += this.pinWeights[p]! * da;
    }
    for (let p = 0, w = 0; p < LATTICE_POINTS; p++, w += 3) {
      const ds = alongLength[p]! - pinS, da = alongDirection[p]! - pinA;
      lattice[w] = lattice[w]! + ds * L.x + da * D.x;
      lattice[w + 1] = lattice[w + 1]! + ds * L.y + da * D.y;
      lattice[w + 2] = lattice[w + 2]! + ds * L.z + da * D.z;
    }
  }
}

/** The 64 lattice weights of a point (clamped into the box), so Σ wₚ dₚ is its displacement. */
export function latticeWeights(box: LatticeBox, point: Vector3): Float64Array {
  const per = [0, 1, 2].map((a) => {
    const b = new Float64Array(4);
    const s = (point.getComponent(a) - box.min[a]!) / boxSize(box, a);
    bernstein(Math.min(1, Math.max(0, s)), b, new Float64Array(4));
    return b;
  });
  const weights = new Float64Array(LATTICE_POINTS);
  for (let p = 0; p < LATTICE_POINTS; p++) weights[p] = per[0]![p % 4]! * per[1]![Math.floor(p / 4) % 4]! * per[2]![Math.floor(p / 16)]!;
  return weights;
}

/** The box axis reaching farthest from `center` (Y first on ties: the paper's centres are top and bottom). */
export function longestAxisFrom(box: LatticeBox, center: Vector3): { axis: Vector3; reach: number } {
  let best = { axis: new Vector3(0, 1, 0), reach: -1 };
  for (const [a, axis] of [[1, new Vector3(0, 1, 0)], [0, new Vector3(1, 0, 0)], [2, new Vector3(0, 0, 1)]] as const) {
    const reach = Math.max(Math.abs(box.max[a]! - center.getComponent(a)), Math.abs(box.min[a]! - center.getComponent(a)));
    if (reach > best.reach + 1e-9) best = { axis, reach };
  }
  return best;
}
