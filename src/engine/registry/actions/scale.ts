// paper §5.1.3 Scale: each lattice point is translated by −Scale Center, scaled, and translated
// back. The scale interpolates from Start to End Scale by progress. Scale clips on one object
// compose by multiplying (two 2× make 4×), each about its own centre: the lattice keeps a
// per-axis affine map (see LatticeAccumulator), so any number of them costs 3 × 4 numbers.
// paper §5.2: with Preserve Volume along an axis (what squash and stretch triggers), that axis
// scales by s (interpolated from its Start to End Scale) and the other two by 1/√s.
import { Vector3 } from 'three';
import { z } from 'zod/mini';
import { CENTERS, rangedVec3, vec3 } from '../../schema-parts';
import { centerPoint } from '../geometry';
import { CENTER_OPTIONS, isFreeform } from '../options';
import { defineAction, HOLD_END } from '../types';

const params = z.object({
  startScale: z._default(rangedVec3(0.01, 100), [1, 1, 1]),
  endScale: z._default(rangedVec3(0.01, 100), [1.5, 1.5, 1.5]),
  scaleCenter: z._default(z.enum(CENTERS), 'center'),
  /** Object-space point used when scaleCenter is freeform. */
  scaleCenterPoint: z._default(vec3, [0, 0, 0]),
  preserveVolume: z._default(z.enum(['off', 'X', 'Y', 'Z']), 'off'),
});

/** The smallest factor a volume-preserving scale reaches: below it the mesh would invert. */
export const MIN_VOLUME_FACTOR = 0.05;

interface PreparedScale {
  center: Float64Array;
  /** Start Scale and End Scale (xyz), in the prepared object's own arrays. */
  start: Float64Array;
  end: Float64Array;
  /** The axis whose scale the other two balance (0, 1, 2), or -1. */
  volumeAxis: number;
}

const factors = new Float64Array(3);

export const scaleAction = defineAction({
  type: 'scale',
  label: 'Scale',
  phase: 'lattice',
  hold: HOLD_END,
  params,
  fields: [
    { key: 'startScale', label: 'Start Scale', kind: 'vec3', unit: '×' },
    { key: 'endScale', label: 'End Scale', kind: 'vec3', unit: '×' },
    { key: 'scaleCenter', label: 'Scale Center', kind: 'select', options: CENTER_OPTIONS },
    { key: 'scaleCenterPoint', label: 'Center Point', kind: 'vec3', when: isFreeform('scaleCenter') },
    {
      key: 'preserveVolume',
      label: 'Preserve Volume',
      kind: 'select',
      options: [
        { value: 'off', label: 'Off' },
        { value: 'X', label: 'Along X' },
        { value: 'Y', label: 'Along Y' },
        { value: 'Z', label: 'Along Z' },
      ],
    },
  ],
  help: 'Scale clips on one object multiply: two clips of 2× make it 4× as large. Preserve Volume scales the other two axes by 1/√ of the chosen one.',
  prepare(p, target): PreparedScale {
    const c = centerPoint(target.box, p.scaleCenter, p.scaleCenterPoint, new Vector3());
    const volumeAxis = p.preserveVolume === 'off' ? -1 : 'XYZ'.indexOf(p.preserveVolume);
    return { center: Float64Array.of(c.x, c.y, c.z), start: Float64Array.from(p.startScale), end: Float64Array.from(p.endScale), volumeAxis };
  },
  apply(prepared, sample, frame) {
    const { start: s, end: e } = prepared;
    const progress = sample.progress;
    const v = prepared.volumeAxis;
    if (v < 0) {
      // Written out: a loop of three over typed arrays costs more than its body here.
      factors[0] = s[0]! + (e[0]! - s[0]!) * progress;
      factors[1] = s[1]! + (e[1]! - s[1]!) * progress;
      factors[2] = s[2]! + (e[2]! - s[2]!) * progress;
    } else {
      const f = Math.max(MIN_VOLUME_FACTOR, s[v]! + (e[v]! - s[v]!) * progress);
      const balance = 1 / Math.sqrt(f);
      for (let a = 0; a < 3; a++) factors[a] = a === v ? f : balance;
    }
    frame.lattice.scaleAbout(prepared.center, factors);
  },
});
