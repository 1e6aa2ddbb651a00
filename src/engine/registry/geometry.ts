// Object-space helpers shared by the Actions.
import type { Vector3 } from 'three';
import type { LatticeBox } from '../ffd';
import type { Axis, Center, Vec3 } from '../schema-parts';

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
