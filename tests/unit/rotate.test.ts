import { describe, expect, it } from 'vitest';
import { Euler, Quaternion } from 'three';
import { composeRotation, prepareRotate } from '../../src/engine/registry/actions/rotate';
import { mulberry32 } from './helpers/random';

const DEG = Math.PI / 180;

/** The definition (paper §5.1.3): Euler angles lerped from Start to End Rotation, XYZ order. */
function reference(start: number[], end: number[], progress: number): Quaternion {
  const angle = (a: number) => (start[a]! + (end[a]! - start[a]!) * progress) * DEG;
  return new Quaternion().setFromEuler(new Euler(angle(0), angle(1), angle(2), 'XYZ'));
}

describe('the Rotate action', () => {
  it('matches the Euler definition for turns about one axis and about several (seed 42)', () => {
    const random = mulberry32(42);
    for (let n = 0; n < 300; n++) {
      const axes = n % 4; // 0, 1, 2: one axis; 3: all three
      const pick = () => Math.round((random() - 0.5) * 1440);
      const start = [0, 0, 0].map((_, a) => (axes === 3 || a === axes ? pick() : 0));
      const end = [0, 0, 0].map((_, a) => (axes === 3 || a === axes ? pick() : 0));
      const progress = random() * 1.2 - 0.1;
      const spin = new Quaternion();
      composeRotation(prepareRotate({ startRotation: start as [number, number, number], endRotation: end as [number, number, number] }), { progress }, spin);
      const expected = reference(start, end, progress);
      // q and −q are the same rotation.
      expect(Math.abs(spin.dot(expected))).toBeCloseTo(1, 9);
    }
  });
});
