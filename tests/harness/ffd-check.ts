// Browser harness for the shader-vs-CPU test: runs the real FFD GLSL chunk on a set of vertices,
// writes each deformed position (and normal) into one texel of a float render target, reads them
// back and compares with the CPU reference in src/engine/ffd.ts. The result lands in #result.
import {
  BufferAttribute, BufferGeometry, Camera, FloatType, GLSL3, NearestFilter, Points, RGBAFormat, Scene, ShaderMaterial,
  WebGLRenderTarget, WebGLRenderer,
} from 'three';
import { deformVertex, LATTICE_FLOATS, type LatticeBox } from '../../src/engine/ffd';
import { FFD_FUNCTIONS_GLSL, FFD_UNIFORMS_GLSL } from '../../src/shaders/ffd.glsl';
import { createFfdUniforms } from '../../src/render/ffd-material';
import { mulberry32 } from '../unit/helpers/random';

const SIDE = 32;
const COUNT = SIDE * SIDE;
const seed = Number(new URLSearchParams(location.search).get('seed') ?? '1');

const random = mulberry32(seed);
const box: LatticeBox = { min: [-0.6, -0.3, -0.15], max: [0.6, 0.3, 0.15] };
const offsets = new Float32Array(LATTICE_FLOATS).map(() => (random() - 0.5) * 0.3);
const positions = new Float32Array(COUNT * 3);
const normals = new Float32Array(COUNT * 3);
const texel = new Float32Array(COUNT);
for (let v = 0; v < COUNT; v++) {
  for (let a = 0; a < 3; a++) positions[3 * v + a] = box.min[a]! + random() * (box.max[a]! - box.min[a]!);
  const n = [random() - 0.5, random() - 0.5, random() - 0.5];
  const length = Math.hypot(...n);
  for (let a = 0; a < 3; a++) normals[3 * v + a] = n[a]! / length;
  texel[v] = v;
}

const vertexShader = /* glsl */ `
${FFD_UNIFORMS_GLSL}
${FFD_FUNCTIONS_GLSL}
uniform int mode;
in float texel;
out vec3 value;
void main() {
  vec3 p, n;
  ffdDeform(position, normal, p, n);
  value = mode == 0 ? p : n;
  vec2 cell = vec2(mod(texel, ${SIDE}.0), floor(texel / ${SIDE}.0));
  gl_Position = vec4((cell + 0.5) / ${SIDE}.0 * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
}`;
const fragmentShader = /* glsl */ `
in vec3 value;
out vec4 color;
void main() { color = vec4(value, 1.0); }`;

function run() {
  const renderer = new WebGLRenderer();
  const target = new WebGLRenderTarget(SIDE, SIDE, { type: FloatType, format: RGBAFormat, minFilter: NearestFilter, magFilter: NearestFilter });
  const uniforms = { ...createFfdUniforms(box), mode: { value: 0 } };
  uniforms.ffdOffsets.value.set(offsets);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  geometry.setAttribute('normal', new BufferAttribute(normals, 3));
  geometry.setAttribute('texel', new BufferAttribute(texel, 1));
  const material = new ShaderMaterial({ glslVersion: GLSL3, vertexShader, fragmentShader, uniforms });
  const scene = new Scene();
  const points = new Points(geometry, material);
  points.frustumCulled = false;
  scene.add(points);
  const camera = new Camera();

  const readBack = (mode: number) => {
    uniforms.mode.value = mode;
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
    const pixels = new Float32Array(COUNT * 4);
    renderer.readRenderTargetPixels(target, 0, 0, SIDE, SIDE, pixels);
    return pixels;
  };
  const gpuPositions = readBack(0);
  const gpuNormals = readBack(1);

  const cpuPosition = new Float64Array(3);
  const cpuNormal = new Float64Array(3);
  let maxPositionError = 0;
  let maxNormalError = 0;
  let maxDisplacement = 0;
  let written = 0;
  for (let v = 0; v < COUNT; v++) {
    const [x, y, z] = [positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!];
    deformVertex(box, offsets, x, y, z, cpuPosition, 0, normals[3 * v]!, normals[3 * v + 1]!, normals[3 * v + 2]!, cpuNormal, 0);
    if (gpuPositions[4 * v + 3] === 1) written++;
    for (let a = 0; a < 3; a++) {
      maxPositionError = Math.max(maxPositionError, Math.abs(gpuPositions[4 * v + a]! - cpuPosition[a]!));
      maxNormalError = Math.max(maxNormalError, Math.abs(gpuNormals[4 * v + a]! - cpuNormal[a]!));
    }
    maxDisplacement = Math.max(maxDisplacement, Math.hypot(cpuPosition[0]! - x, cpuPosition[1]! - y, cpuPosition[2]! - z));
  }
  return { seed, vertices: COUNT, written, maxPositionError, maxNormalError, maxDisplacement };
}

const output = document.getElementById('result')!;
try {
  output.textContent = JSON.stringify(run());
} catch (error) {
  output.textContent = JSON.stringify({ error: String(error) });
}
