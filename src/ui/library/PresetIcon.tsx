import { effectModule, type Stylization } from '../../engine/registry';

/** The preset's line icon (its Effect module's SVG path), drawn in a 20×20 box. */
export function PresetIcon({ stylization }: { stylization: Stylization }) {
  return (
    <svg className="preset-icon" width="20" height="20" viewBox="0 0 20 20" aria-hidden="true">
      <path d={effectModule(stylization).icon} fill="none" stroke="currentColor" strokeWidth="1.6" strokeLinecap="round" strokeLinejoin="round" />
    </svg>
  );
}
