// The staging trail's material (paper §5.1.3 Motion Trail): the trail shader over the object's own
// geometry, sharing the object's lattice uniforms so the trail deforms with it. Transparent and
// drawn after the opaque objects (three's transparent pass); it writes no depth.
import { Color, FrontSide, NormalBlending, RepeatWrapping, ShaderMaterial, Texture, TextureLoader, Vector3 } from 'three';
import { TRAIL_TEXTURES, type TrailTexture } from '../engine/pose';
import { TRAIL_FRAGMENT_GLSL, TRAIL_SHRINK, TRAIL_VERTEX_GLSL } from '../shaders/trail.glsl';
import { assetUrl } from './assets';
import type { FfdUniforms } from './ffd-material';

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
const loading = new Set<Promise<unknown>>();
const listeners = new Set<() => void>();

/** Calls `listener` whenever a trail texture arrives (the viewport renders on demand); returns the unsubscribe. */
export function onTrailTextureLoad(listener: () => void): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}

/** Resolves once every trail texture asked for so far has arrived (or failed): an export waits for it. */
export async function trailTexturesLoaded(): Promise<void> {
  await Promise.all([...loading]);
}

/** Starts loading every bundled trail texture, so a staging clip's first frames already have theirs. */
export function preloadTrailTextures(): Promise<void> {
  for (const name of TRAIL_TEXTURES) trailTexture(name);
  return trailTexturesLoaded();
}

/** A bundled Trail Texture (public/textures/trail-<name>.png), loaded once on first use. */
export function trailTexture(name: TrailTexture): Texture | null {
  if (name === 'none') return null;
  let texture = textures.get(name);
  if (!texture) {
    let settle = () => {};
    const load = new Promise<void>((resolve) => (settle = resolve)).then(() => {
      loading.delete(load);
      for (const listener of listeners) listener();
    });
    loading.add(load);
    texture = new TextureLoader().load(assetUrl(`textures/trail-${name}.png`), settle, undefined, settle);
    texture.wrapS = texture.wrapT = RepeatWrapping;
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
