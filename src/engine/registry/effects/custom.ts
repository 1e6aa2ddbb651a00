// paper §5.3: a custom stylization, a cluster whose Effect node's Stylization Type is Custom. Its
// clips run the Animation curve as drawn in the node graph (Easing does not change it) through
// whatever Action node the graph connects, with that Action's parameters. A custom track always
// runs its own node graph, which names it ("Wing flap") in the library and on the timeline.
import { z } from 'zod/mini';
import { defineEffect, type CurveInput } from '../types';

export const customEffect = defineEffect({
  type: 'custom',
  label: 'Custom',
  description: 'A stylization made in the node graph.',
  icon: 'M3 15 C 6 3, 8 3, 10 10 S 14 17, 17 5',
  color: '#2f8f83',
  custom: true,
  // Only nominal: a custom track runs its graph's Action node, never a factory cluster.
  action: 'bend',
  params: z.object({}),
  fields: [],
  curve: ({ points }: CurveInput) => points,
});
