// Patches three's standard material (and the depth material used for shadows) with the FFD
// vertex chunk, so lighting and shadows keep working on the deformed mesh. Every FFD material
// shares one shader program (customProgramCacheKey); each object differs only by its uniforms.
import { Vector3, type Material, type WebGLProgramParametersWithUniforms } from 'three';
import { LATTICE_FLOATS, boxSize, type LatticeBox } from '../engine/ffd';
import { FFD_FUNCTIONS_GLSL, FFD_UNIFORMS_GLSL } from '../shaders/ffd.glsl';

export interface FfdUniforms {
  ffdOffsets: { value: Float32Array };
  ffdMin: { value: Vector3 };
  ffdSize: { value: Vector3 };
}

export function createFfdUniforms(box: LatticeBox): FfdUniforms {
  return {
    ffdOffsets: { value: new Float32Array(LATTICE_FLOATS) },
    ffdMin: { value: new Vector3(...box.min) },
    ffdSize: { value: new Vector3(boxSize(box, 0), boxSize(box, 1), boxSize(box, 2)) },
  };
}

export function patch(material: Material, uniforms: FfdUniforms, withNormals: boolean): void {
  material.onBeforeCompile = (shader: WebGLProgramParametersWithUniforms) => {
    Object.assign(shader.uniforms, uniforms);
    let vertex = shader.vertexShader.replace('#include <common>', `#include <common>\n${FFD_UNIFORMS_GLSL}\n${FFD_FUNCTIONS_GLSL}`);
    if (withNormals) {
      vertex = vertex
        .replace('#include <beginnormal_vertex>', '#include <beginnormal_vertex>\nvec3 ffdPosition;\nffdDeform(position, objectNormal, ffdPosition, objectNormal);')
        .replace('#include <begin_vertex>', 'vec3 transformed = ffdPosition;');
    } else {
      vertex = vertex.replace('#include <begin_vertex>', 'vec3 transformed;\nvec3 ffdUnusedNormal;\nffdDeform(position, vec3(0.0, 1.0, 0.0), transformed, ffdUnusedNormal);');
    }
    shader.vertexShader = vertex;
  };
  material.customProgramCacheKey = () => (withNormals ? 'ffd' : 'ffd-depth');
}
