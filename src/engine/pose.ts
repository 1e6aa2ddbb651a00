import type { Quaternion, Vector3 } from 'three';

/** paper §4.2.3 Trail Texture: the bundled textures a motion trail can carry (render/trail-textures.ts). */
export const TRAIL_TEXTURES = ['none', 'streaks', 'dots', 'smoke'] as const;
export type TrailTexture = (typeof TRAIL_TEXTURES)[number];

/** How a staging clip draws its trail; prepared once per clip, so a pose points at it rather than copying. */
export interface TrailAppearance {
  /** Trail Color, '#rrggbb'. */
  color: string;
  /** 1 − Trail Transparency. */
  opacity: number;
  texture: TrailTexture;
}

/** One object's pose at a time: what evaluate returns and the viewport draws. */
export interface Pose {
  objectId: string;
  position: Vector3;
  quaternion: Quaternion;
  scale: Vector3;
  /**
   * 64 control-point offsets from the rest lattice, xyz each (model space). Doubles, so the CPU
   * deformation (tests, collision proxies) keeps the formulas' precision; the GPU gets floats.
   * Read it, never write it: evaluate rewrites only the parts that changed since its last call.
   */
  lattice: Float64Array;
  /**
   * Motion trail state for staging: the unit direction opposite to the motion (world space), the
   * trail's length in world units (0 = none), and its look (null without a staging clip).
   */
  trail: { direction: Vector3; length: number; appearance: TrailAppearance | null };
}
