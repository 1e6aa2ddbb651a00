// The collision code's own transforms (collision/transforms.ts, written so that no double crosses
// a call) against three's: the normal matrix, and a box moved by a matrix.
import { Box3, Euler, Matrix3, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { normalMatrixOf, transformBox } from '../../src/engine/collision/transforms';
import { mulberry32, uniform, type Random } from './helpers/random';

/** A random affine matrix: any turn, a translation, and scales of either sign (every other one mirrors along y). */
function randomMatrix(random: Random, mirrored: boolean): Matrix4 {
  const position = new Vector3(uniform(random, -3, 3), uniform(random, -3, 3), uniform(random, -3, 3));
  const quaternion = new Quaternion().setFromEuler(new Euler(uniform(random, 0, 6.3), uniform(random, 0, 6.3), uniform(random, 0, 6.3)));
  const scale = new Vector3(uniform(random, 0.2, 2), uniform(random, 0.2, 2) * (mirrored ? -1 : 1), uniform(random, 0.2, 2));
  return new Matrix4().compose(position, quaternion, scale);
}

describe('collision transforms agree with three.js', () => {
  it('seed 51: normalMatrixOf turns normals as Matrix3.getNormalMatrix does, up to length (mirrors included)', () => {
    const random = mulberry32(51);
    for (let n = 0; n < 100; n++) {
      const matrix = randomMatrix(random, n % 2 === 1);
      const reference = new Matrix3().getNormalMatrix(matrix), ours = normalMatrixOf(matrix, new Matrix3());
      const normal = new Vector3(uniform(random, -1, 1), uniform(random, -1, 1), uniform(random, -1, 1)).normalize();
      const expected = normal.clone().applyMatrix3(reference).normalize();
      expect(normal.clone().applyMatrix3(ours).normalize().distanceTo(expected), `matrix ${n}`).toBeLessThan(1e-9);
    }
  });

  it('seed 52: transformBox gives the box Box3.applyMatrix4 gives', () => {
    const random = mulberry32(52);
    for (let n = 0; n < 100; n++) {
      const matrix = randomMatrix(random, n % 2 === 1);
      const corner = new Vector3(uniform(random, -2, 2), uniform(random, -2, 2), uniform(random, -2, 2));
      const box = new Box3(corner, corner.clone().add(new Vector3(uniform(random, 0, 2), uniform(random, 0, 2), uniform(random, 0, 2))));
      const expected = box.clone().applyMatrix4(matrix), ours = transformBox(box, matrix, new Box3());
      expect(ours.min.distanceTo(expected.min) + ours.max.distanceTo(expected.max), `matrix ${n}`).toBeLessThan(1e-9);
    }
  });
});
