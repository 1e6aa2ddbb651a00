// paper §5, Figure 4: the free-form deformation of src/engine/ffd.ts as a GLSL vertex chunk.
// The 64 control-point offsets arrive in one uniform array (model space), so a lattice that is
// all zeros leaves the mesh exactly as it was. Normals are carried by the cofactor matrix of the
// deformation's Jacobian, which needs no matrix inverse.

export const FFD_UNIFORMS_GLSL = /* glsl */ `
uniform vec3 ffdOffsets[64];
uniform vec3 ffdMin;
uniform vec3 ffdSize;
`;

export const FFD_FUNCTIONS_GLSL = /* glsl */ `
void ffdBernstein(float s, out vec4 b, out vec4 db) {
  float r = 1.0 - s;
  b = vec4(r * r * r, 3.0 * s * r * r, 3.0 * s * s * r, s * s * s);
  db = vec4(-3.0 * r * r, 3.0 * r * r - 6.0 * s * r, 6.0 * s * r - 3.0 * s * s, 3.0 * s * s);
}

// Deforms a model-space point and its normal through the lattice.
void ffdDeform(vec3 p, vec3 n, out vec3 deformed, out vec3 deformedNormal) {
  vec3 s = clamp((p - ffdMin) / ffdSize, 0.0, 1.0);
  vec4 bx, by, bz, dbx, dby, dbz;
  ffdBernstein(s.x, bx, dbx);
  ffdBernstein(s.y, by, dby);
  ffdBernstein(s.z, bz, dbz);
  vec3 d = vec3(0.0);
  vec3 c0 = vec3(1.0, 0.0, 0.0);
  vec3 c1 = vec3(0.0, 1.0, 0.0);
  vec3 c2 = vec3(0.0, 0.0, 1.0);
  for (int k = 0; k < 4; k++) {
    for (int j = 0; j < 4; j++) {
      float wjk = by[j] * bz[k];
      float gyjk = dby[j] * bz[k] / ffdSize.y;
      float gzjk = by[j] * dbz[k] / ffdSize.z;
      for (int i = 0; i < 4; i++) {
        vec3 o = ffdOffsets[i + 4 * j + 16 * k];
        d += (bx[i] * wjk) * o;
        c0 += o * (dbx[i] * wjk / ffdSize.x);
        c1 += o * (bx[i] * gyjk);
        c2 += o * (bx[i] * gzjk);
      }
    }
  }
  deformed = p + d;
  // cofactor(J) · n = nx (c1 × c2) + ny (c2 × c0) + nz (c0 × c1)
  vec3 m = n.x * cross(c1, c2) + n.y * cross(c2, c0) + n.z * cross(c0, c1);
  deformedNormal = length(m) > 0.0 ? normalize(m) : n;
}
`;
