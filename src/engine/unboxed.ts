// three.js operations the per-frame engine needs, written so that no double crosses a call: V8
// boxes a double passed to or returned from a function it does not inline (an allocation per
// call), and whether it inlines three's small methods depends on how much else the optimised
// frame loop inlined. These take and return only objects.
import type { Quaternion, Vector3 } from 'three';

/** Makes `v` unit length in place (left as is when zero), without three's `length()`. */
export function normalizeInPlace(v: Vector3): void {
  const size = Math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (size === 0) return;
  v.x /= size;
  v.y /= size;
  v.z /= size;
}

const components = new Float64Array(4);

/** `out.setFromUnitVectors(from, to)` (the shortest turn from one unit vector to another), with no double argument or return. */
export function quaternionFromUnitVectors(out: Quaternion, from: Vector3, to: Vector3): Quaternion {
  const w = from.x * to.x + from.y * to.y + from.z * to.z + 1;
  let x: number, y: number, z: number, r: number;
  if (w < 1e-8) {
    // Opposite vectors: half a turn about any axis perpendicular to `from`.
    r = 0;
    if (Math.abs(from.x) > Math.abs(from.z)) {
      x = -from.y;
      y = from.x;
      z = 0;
    } else {
      x = 0;
      y = -from.z;
      z = from.y;
    }
  } else {
    r = w;
    x = from.y * to.z - from.z * to.y;
    y = from.z * to.x - from.x * to.z;
    z = from.x * to.y - from.y * to.x;
  }
  components[0] = x;
  components[1] = y;
  components[2] = z;
  components[3] = r;
  return setNormalized(out, components);
}

/** Sets `out` to the quaternion `q` (xyzw, not zero) made unit length; `q` is normalised in place. */
export function setNormalized(out: Quaternion, q: Float64Array): Quaternion {
  const x = q[0]!, y = q[1]!, z = q[2]!, w = q[3]!;
  const size = Math.sqrt(x * x + y * y + z * z + w * w);
  q[0] = x / size;
  q[1] = y / size;
  q[2] = z / size;
  q[3] = w / size;
  // Through an array: three's `set` takes doubles as arguments.
  return out.fromArray(q);
}

/** Turns the vector at `v[offset …]` (xyz) by the unit quaternion `q`, in place (three's applyQuaternion, on an array). */
export function rotateInPlace(q: Quaternion, v: Float64Array, offset: number): void {
  const x = v[offset]!, y = v[offset + 1]!, z = v[offset + 2]!;
  const qx = q.x, qy = q.y, qz = q.z, qw = q.w;
  // t = 2 q × v; v + w t + q × t
  const tx = 2 * (qy * z - qz * y), ty = 2 * (qz * x - qx * z), tz = 2 * (qx * y - qy * x);
  v[offset] = x + qw * tx + qy * tz - qz * ty;
  v[offset + 1] = y + qw * ty + qz * tx - qx * tz;
  v[offset + 2] = z + qw * tz + qx * ty - qy * tx;
}
