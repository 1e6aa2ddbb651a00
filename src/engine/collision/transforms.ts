// The transforms a collider needs every frame, written so that no double crosses a call (V8 boxes
// a double passed to or returned from a function it does not inline: see engine/unboxed.ts).
// three's Matrix3.getNormalMatrix and Box3.applyMatrix4 pass their numbers to `set`.
import type { Box3, Matrix3, Matrix4 } from 'three';

/** The normal matrix of `m`'s upper 3 × 3 (its inverse transposed, up to a positive factor) into `out`. */
export function normalMatrixOf(m: Matrix4, out: Matrix3): Matrix3 {
  const e = m.elements, o = out.elements;
  const a = e[0]!, b = e[4]!, c = e[8]!;
  const d = e[1]!, f = e[5]!, g = e[9]!;
  const h = e[2]!, i = e[6]!, j = e[10]!;
  // The cofactors are the inverse transposed times the determinant; its sign keeps normals outward.
  const c00 = f * j - g * i, c01 = g * h - d * j, c02 = d * i - f * h;
  const det = a * c00 + b * c01 + c * c02;
  const s = det < 0 ? -1 : 1;
  // Column-major: o[row + 3 * column] is the cofactor at (row, column).
  o[0] = s * c00;
  o[1] = s * (c * i - b * j);
  o[2] = s * (b * g - c * f);
  o[3] = s * c01;
  o[4] = s * (a * j - c * h);
  o[5] = s * (c * d - a * g);
  o[6] = s * c02;
  o[7] = s * (b * h - a * i);
  o[8] = s * (a * f - b * d);
  return out;
}

/** The world box of `box` moved by the affine `m` (Arvo's method) into `out`. */
export function transformBox(box: Box3, m: Matrix4, out: Box3): Box3 {
  const e = m.elements;
  const x0 = box.min.x, y0 = box.min.y, z0 = box.min.z, x1 = box.max.x, y1 = box.max.y, z1 = box.max.z;
  for (let row = 0; row < 3; row++) {
    let lo = e[12 + row]!, hi = lo;
    const ex = e[row]!, ey = e[4 + row]!, ez = e[8 + row]!;
    if (ex > 0) (lo += ex * x0), (hi += ex * x1);
    else (lo += ex * x1), (hi += ex * x0);
    if (ey > 0) (lo += ey * y0), (hi += ey * y1);
    else (lo += ey * y1), (hi += ey * y0);
    if (ez > 0) (lo += ez * z0), (hi += ez * z1);
    else (lo += ez * z1), (hi += ez * z0);
    if (row === 0) (out.min.x = lo), (out.max.x = hi);
    else if (row === 1) (out.min.y = lo), (out.max.y = hi);
    else (out.min.z = lo), (out.max.z = hi);
  }
  return out;
}
