// paper §5.1.3: the Action nodes. Each one turns a progress value (the Animation node's output)
// and the clip's parameters into a change of one object's pose. All allocation-free.
import { Euler, Quaternion, Vector3 } from 'three';
import type { Pose } from './compile';
import { boxSize, LATTICE_POINTS, restCoordinate, type LatticeBox } from './ffd';
import type { DirectionalRamp, SeparableRamp } from './lattice-accumulator';
import { samplePath, type BakedPath } from './path';
import type { Axis, BendParams, Center, MotionPathParams, RotateParams, ScaleParams, Vec3 } from './schema';

const DEG = Math.PI / 180;
const tangent = new Vector3();
const axis = new Vector3();
const euler = new Euler();
const quaternion = new Quaternion();
const center = new Vector3();
const direction = new Vector3();

export function axisVector(name: Axis, out: Vector3): Vector3 {
  const sign = name[0] === '-' ? -1 : 1;
  return out.set(name[1] === 'X' ? sign : 0, name[1] === 'Y' ? sign : 0, name[1] === 'Z' ? sign : 0);
}

/** paper §4.2.2 Scale Center / Bend Center: Top Center, Center, Bottom Center or a freeform point. */
export function centerPoint(box: LatticeBox, option: Center, freeform: Vec3, out: Vector3): Vector3 {
  if (option === 'freeform') return out.set(freeform[0], freeform[1], freeform[2]);
  const cx = (box.min[0] + box.max[0]) / 2;
  const cz = (box.min[2] + box.max[2]) / 2;
  const y = option === 'topCenter' ? box.max[1] : option === 'bottomCenter' ? box.min[1] : (box.min[1] + box.max[1]) / 2;
  return out.set(cx, y, cz);
}

/** Motion Path: position from the spline at `progress`, plus Path Offset; optionally align to it. */
export function applyMotionPath(path: BakedPath, params: MotionPathParams, progress: number, pose: Pose, align: Quaternion): void {
  samplePath(path, progress, pose.position, tangent);
  pose.position.x += params.pathOffset[0];
  pose.position.y += params.pathOffset[1];
  pose.position.z += params.pathOffset[2];
  pose.trail.direction.copy(tangent).negate();
  if (params.rotateToPath) align.setFromUnitVectors(axisVector(params.alignAxis, axis), tangent);
}

/** Rotate: Euler angles interpolated linearly from Start to End Rotation, composed onto `spin`. */
export function applyRotate(params: RotateParams, progress: number, spin: Quaternion): void {
  const s = params.startRotation, e = params.endRotation;
  // A turn about one axis (a turntable, a roll) is one half-angle sine and cosine, not six.
  const still = (a: 0 | 1 | 2) => s[a] === 0 && e[a] === 0;
  const axis = still(1) && still(2) ? 0 : still(0) && still(2) ? 1 : still(0) && still(1) ? 2 : -1;
  if (axis !== -1) {
    const half = (s[axis] + (e[axis] - s[axis]) * progress) * DEG * 0.5;
    const sin = Math.sin(half);
    spin.multiply(quaternion.set(axis === 0 ? sin : 0, axis === 1 ? sin : 0, axis === 2 ? sin : 0, Math.cos(half)));
    return;
  }
  euler.set(
    (s[0] + (e[0] - s[0]) * progress) * DEG,
    (s[1] + (e[1] - s[1]) * progress) * DEG,
    (s[2] + (e[2] - s[2]) * progress) * DEG,
    'XYZ',
  );
  spin.multiply(quaternion.setFromEuler(euler));
}

/**
 * Scale (paper §5.1.3): each lattice point is translated by −Scale Center, scaled, and translated
 * back, i.e. displaced by (P − C)(s − 1) with s interpolated from Start to End Scale. The x part
 * of that depends only on the point's x index (and so on), so the ramp is 3 × 4 numbers.
 */
export function prepareScale(box: LatticeBox, params: ScaleParams): SeparableRamp {
  centerPoint(box, params.scaleCenter, params.scaleCenterPoint, center);
  const base = new Float32Array(12);
  const delta = new Float32Array(12);
  const c = [center.x, center.y, center.z];
  for (let a = 0; a < 3; a++) {
    for (let q = 0; q < 4; q++) {
      const arm = box.min[a]! + (q / 3) * boxSize(box, a) - c[a]!;
      base[4 * a + q] = arm * (params.startScale[a]! - 1);
      delta[4 * a + q] = arm * (params.endScale[a]! - params.startScale[a]!);
    }
  }
  return { base, delta };
}

/**
 * Bend Deformation (paper §5.1.3): V_B runs from Bend Origin along Bend Direction; each lattice
 * point moves by V_B · D_i · Bend Factor, D_i being its distance from the line of V_B. The amount
 * grows with progress, so a bend clip bends from rest to the full Bend Factor.
 */
export function prepareBend(box: LatticeBox, params: BendParams): DirectionalRamp {
  const amounts = new Float32Array(LATTICE_POINTS);
  centerPoint(box, params.bendCenter, params.bendCenterPoint, center);
  if (params.bendDirection === 'freeform') direction.fromArray(params.bendDirectionVector);
  else axisVector(params.bendDirection, direction);
  if (direction.lengthSq() === 0) return { x: 0, y: 0, z: 0, amounts };
  direction.normalize();
  for (let p = 0; p < LATTICE_POINTS; p++) {
    const vx = restCoordinate(box, p, 0) - center.x;
    const vy = restCoordinate(box, p, 1) - center.y;
    const vz = restCoordinate(box, p, 2) - center.z;
    const along = vx * direction.x + vy * direction.y + vz * direction.z;
    amounts[p] = Math.hypot(vx - along * direction.x, vy - along * direction.y, vz - along * direction.z) * params.bendFactor;
  }
  return { x: direction.x, y: direction.y, z: direction.z, amounts };
}
