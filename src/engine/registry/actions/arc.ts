// paper §5.1.3 Arc Deformation, Figure 4b: the Action that deforms an object along its motion
// path, its progress the motion path's (Figure 6). The geometry is ArcWriter's (arc-writer.ts).
import { z } from 'zod/mini';
import { AXES } from '../../schema-parts';
import { AXIS_OPTIONS } from '../options';
import { defineAction } from '../types';
import { ArcWriter } from './arc-writer';

const params = z.object({ alignAxis: z._default(z.enum(AXES), '+X') });

export const arcAction = defineAction({
  type: 'arc',
  label: 'Arc Deformation',
  phase: 'lattice',
  // Outside its clips the object keeps its own shape.
  hold: { after: 'rest' },
  params,
  fields: [{ key: 'alignAxis', label: 'Align Axis', kind: 'select', options: AXIS_OPTIONS }],
  help: 'Needs a motion path clip of the same object over it. Set the motion path’s Is Rotate To Path with the same Align Axis so the object faces along the path. Arc never bends the object tighter than its thickness allows: on a tighter turn of the path it takes only as much of the turn as the object can, and it fades out where the path doubles back under the object or turns across its Align Axis.',
  prepare: (p, target) => new ArcWriter(target.box, p.alignAxis),
  apply(writer, sample, frame) {
    if (sample.progress === 0) return;
    writer.amount[0] = sample.progress;
    if (writer.bend(frame)) frame.lattice.addWriter(writer);
  },
});
