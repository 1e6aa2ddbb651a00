// The staging trail's material (paper §5.1.3 Motion Trail): the trail shader over the object's own
// geometry, sharing the object's lattice uniforms so the trail deforms with it. Transparent and
// drawn after the opaque objects (three's transparent pass); it writes no depth.
import { Color, FrontSide, NormalBlending, ShaderMaterial, Texture, Vector3 } from 'three';
import type { TrailTexture } from '../engine/pose';
import { TRAIL_FRAGMENT_GLSL, TRAIL_SHRINK, TRAIL_VERTEX_GLSL } from '../shaders/trail.glsl';
import type { FfdUniforms } from './ffd-material';
import { createTrailTexture } from './trail-textures';

export interface TrailUniforms {
  trailOffset: { value: Vector3 };
  trailShrink: { value: number };
  trailTime: { value: number };
  trailColor: { value: Color };
  trailOpacity: { value: number };
  trailMap: { value: Texture | null };
  trailMapOn: { value: number };
}

const blank = new Texture();
const textures = new Map<TrailTexture, Texture>();

/** A bundled Trail Texture (trail-textures.ts), built once on first use. */
export function trailTexture(name: TrailTexture): Texture | null {
  if (name === 'none') return null;
  let texture = textures.get(name);
  if (!texture) {
    texture = createTrailTexture(name);
    textures.set(name, texture);
  }
  return texture;
}

export function createTrailMaterial(ffd: FfdUniforms): { material: ShaderMaterial; uniforms: TrailUniforms } {
  const uniforms: TrailUniforms = {
    trailOffset: { value: new Vector3() },
    trailShrink: { value: TRAIL_SHRINK },
    trailTime: { value: 0 },
    trailColor: { value: new Color('#ffffff') },
    trailOpacity: { value: 0.5 },
    trailMap: { value: blank },
    trailMapOn: { value: 0 },
  };
  const material = new ShaderMaterial({
    // The same uniform objects as the object's surface: the lattice written once moves both.
    uniforms: { ...ffd, ...uniforms },
    vertexShader: TRAIL_VERTEX_GLSL,
    fragmentShader: TRAIL_FRAGMENT_GLSL,
    transparent: true,
    depthWrite: false,
    side: FrontSide,
    blending: NormalBlending,
  });
  return { material, uniforms };
}
