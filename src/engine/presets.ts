// The preset library (paper §4.2): each preset is a stylization with default parameters; its
// node cluster is built by cluster.ts' presetGraph. More principle presets join as they arrive.
import { PARAM_SCHEMAS, type ClipParams, type Stylization } from './schema';

export interface PresetInfo {
  stylization: Stylization;
  label: string;
  /** One line for the library panel. */
  description: string;
}

export const PRESETS: readonly PresetInfo[] = [
  { stylization: 'motionPath', label: 'Motion Path', description: 'Moves the object along a 3D spline.' },
  { stylization: 'scale', label: 'Scale', description: 'Grows or shrinks it from a chosen centre.' },
  { stylization: 'rotate', label: 'Rotate', description: 'Turns it from a start to an end rotation.' },
  { stylization: 'bend', label: 'Bend', description: 'Bends its shape along a direction.' },
];

export function presetInfo(stylization: Stylization): PresetInfo {
  return PRESETS.find((p) => p.stylization === stylization)!;
}

/** Default parameters of a new clip (a Motion Path clip's path is chosen when it is added). */
export function presetDefaults(stylization: Stylization): ClipParams {
  if (stylization === 'motionPath') return { ...PARAM_SCHEMAS.motionPath.parse({ pathId: 'unset' }), pathId: '' };
  return PARAM_SCHEMAS[stylization].parse({}) as ClipParams;
}
