// The preset library (paper §4.2) as the library panel and the timeline show it: read from the
// Effect modules of the registry, in their registered order.
import { effectModule, STYLIZATIONS, type Stylization } from './registry';

export interface PresetInfo {
  stylization: Stylization;
  label: string;
  /** One line for the library panel. */
  description: string;
  /** An SVG path in a 20 × 20 box. */
  icon: string;
}

export const PRESETS: readonly PresetInfo[] = STYLIZATIONS.filter((stylization) => !effectModule(stylization).custom).map((stylization) => {
  const { label, description, icon } = effectModule(stylization);
  return { stylization, label, description, icon };
});

export function presetInfo(stylization: Stylization): PresetInfo {
  const { label, description, icon } = effectModule(stylization);
  return PRESETS.find((p) => p.stylization === stylization) ?? { stylization, label, description, icon };
}
