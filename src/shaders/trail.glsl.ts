// paper §5.1.3 Motion Trail, Figure 3d: "The custom vertex shader scales down the object mesh
// slightly and extrudes each mesh vertex along Direction by the amount of Staging Factor with added
// perlin noise." Drawn as a second, transparent pass over the object's own mesh. The mesh goes
// through the same lattice as the object (ffd.glsl.ts), so the trail bends and squashes with it;
// each vertex is then pushed along the trail offset (Direction × length, in model space) as far as
// its normal faces that way, so the back of the object draws out into the trail and the front
// stays inside the object. The noise is seeded by the rest position and the scene time, so a frame
// is the same whenever it is drawn.
import { FFD_FUNCTIONS_GLSL, FFD_UNIFORMS_GLSL } from './ffd.glsl';

/** How much the trail's mesh is shrunk about the box centre, so it never shows through the object. */
export const TRAIL_SHRINK = 0.94;

/** paper: "perlin noise" — gradient noise on the integer lattice with Perlin's quintic fade. */
const PERLIN_GLSL = /* glsl */ `
vec3 trailGradient(vec3 cell) {
  vec3 h = fract(sin(vec3(dot(cell, vec3(127.1, 311.7, 74.7)), dot(cell, vec3(269.5, 183.3, 246.1)), dot(cell, vec3(113.5, 271.9, 124.6)))) * 43758.5453);
  return normalize(h * 2.0 - 1.0 + 1e-4);
}

float trailPerlin(vec3 p) {
  vec3 i = floor(p);
  vec3 f = p - i;
  vec3 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  float n000 = dot(trailGradient(i), f);
  float n100 = dot(trailGradient(i + vec3(1.0, 0.0, 0.0)), f - vec3(1.0, 0.0, 0.0));
  float n010 = dot(trailGradient(i + vec3(0.0, 1.0, 0.0)), f - vec3(0.0, 1.0, 0.0));
  float n110 = dot(trailGradient(i + vec3(1.0, 1.0, 0.0)), f - vec3(1.0, 1.0, 0.0));
  float n001 = dot(trailGradient(i + vec3(0.0, 0.0, 1.0)), f - vec3(0.0, 0.0, 1.0));
  float n101 = dot(trailGradient(i + vec3(1.0, 0.0, 1.0)), f - vec3(1.0, 0.0, 1.0));
  float n011 = dot(trailGradient(i + vec3(0.0, 1.0, 1.0)), f - vec3(0.0, 1.0, 1.0));
  float n111 = dot(trailGradient(i + vec3(1.0)), f - vec3(1.0));
  return mix(mix(mix(n000, n100, u.x), mix(n010, n110, u.x), u.y), mix(mix(n001, n101, u.x), mix(n011, n111, u.x), u.y), u.z);
}
`;

export const TRAIL_VERTEX_GLSL = /* glsl */ `
${FFD_UNIFORMS_GLSL}
uniform vec3 trailOffset;
uniform float trailShrink;
uniform float trailTime;
varying float vAlong;
varying vec2 vAcross;
${FFD_FUNCTIONS_GLSL}
${PERLIN_GLSL}

void main() {
  vec3 center = ffdMin + 0.5 * ffdSize;
  float size = max(ffdSize.x, max(ffdSize.y, ffdSize.z));
  vec3 shrunk = center + (position - center) * trailShrink;
  vec3 deformed;
  vec3 deformedNormal;
  ffdDeform(shrunk, normal, deformed, deformedNormal);
  float reach = length(trailOffset);
  vec3 direction = reach > 0.0 ? trailOffset / reach : vec3(1.0, 0.0, 0.0);
  // Only the back draws out: a vertex near the silhouette that moved a little would slide out just
  // over the object's own surface and tint it.
  float facing = smoothstep(0.2, 1.0, dot(deformedNormal, direction));
  // Streaks: the noise varies across the trail (the rest position) and flickers with time.
  float noise = trailPerlin(position * (4.0 / size) + vec3(0.0, 0.0, 3.0 * trailTime));
  float along = facing * clamp(1.0 + 1.2 * noise, 0.2, 1.8);
  vAlong = along;
  vec3 side = normalize(cross(direction, abs(direction.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 up = cross(direction, side);
  vAcross = vec2(dot(shrunk - center, side), dot(shrunk - center, up)) / size + 0.5;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(deformed + trailOffset * along, 1.0);
}
`;

export const TRAIL_FRAGMENT_GLSL = /* glsl */ `
uniform vec3 trailColor;
uniform float trailOpacity;
uniform sampler2D trailMap;
uniform float trailMapOn;
varying float vAlong;
varying vec2 vAcross;

void main() {
  // Fades in just behind the object (where the trail's sheets pass close over its surface) and
  // out towards the tail; Trail Texture masks it, running along the trail.
  float mask = mix(1.0, texture2D(trailMap, vec2(vAlong * 1.5, vAcross.x * 2.0)).r, trailMapOn);
  float alpha = trailOpacity * smoothstep(0.0, 0.2, vAlong) * (1.0 - 0.7 * clamp(vAlong, 0.0, 1.0)) * mask;
  if (alpha < 0.004) discard;
  gl_FragColor = vec4(trailColor, alpha);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
`;
