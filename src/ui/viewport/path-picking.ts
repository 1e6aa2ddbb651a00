// Pointer → scene geometry for path editing: a ray from the camera through the pointer, cut with a
// working plane (paper §4.1: the user translates vertices) through a point.
import { Plane, Raycaster, Vector2, Vector3, type Camera } from 'three';
import type { Vec3 } from '../../engine/schema';
import type { WorkingPlane } from '../../store/ui-store';

const raycaster = new Raycaster();
const ndc = new Vector2();
const plane = new Plane();
const normal = new Vector3();
const hit = new Vector3();

export const PLANE_NORMALS: Readonly<Record<WorkingPlane, Vec3>> = { xz: [0, 1, 0], xy: [0, 0, 1], yz: [1, 0, 0] };

/** Where the pointer's ray meets the working plane through `through`, or null (ray parallel to it). */
export function pointerOnPlane(clientX: number, clientY: number, element: HTMLElement, camera: Camera, working: WorkingPlane, through: Vec3): Vec3 | null {
  const rect = element.getBoundingClientRect();
  ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  normal.fromArray(PLANE_NORMALS[working]);
  plane.setFromNormalAndCoplanarPoint(normal, hit.fromArray(through));
  if (!raycaster.ray.intersectPlane(plane, hit)) return null;
  // Keep the drag within a sane reach of the camera: a ray nearly parallel to the plane meets it far away.
  if (hit.distanceTo(raycaster.ray.origin) > 200) return null;
  return [hit.x, hit.y, hit.z];
}
