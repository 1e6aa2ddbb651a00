import type { Quaternion, Vector3 } from 'three';

/** One object's pose at a time: what evaluate returns and the viewport draws. */
export interface Pose {
  objectId: string;
  position: Vector3;
  quaternion: Quaternion;
  scale: Vector3;
  /** 64 control-point offsets from the rest lattice, xyz each (model space). */
  lattice: Float32Array;
  /** Motion trail state for staging: direction opposite to the motion, and length (0 = none). */
  trail: { direction: Vector3; length: number };
}
