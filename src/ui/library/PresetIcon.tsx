import type { Stylization } from '../../engine/schema';

/** Small line icons for the presets, drawn in a 20×20 box. */
const ICONS: Record<Stylization, string> = {
  motionPath: 'M2 16 C 6 2, 10 2, 12 10 S 17 16, 18 4',
  scale: 'M4 4 h12 v12 h-12 z M8 8 h4 v4 h-4 z',
  rotate: 'M16 10 a6 6 0 1 1 -2 -4.5 M14 2 v4 h-4',
  bend: 'M4 18 C 4 8, 8 4, 16 3 M8 18 C 8 11, 11 8, 16 7',
};

export function PresetIcon({ stylization }: { stylization: Stylization }) {
  return (
    <svg className="preset-icon" width="20" height="20" viewBox="0 0 20 20" aria-hidden="true">
      <path d={ICONS[stylization]} fill="none" stroke="currentColor" strokeWidth="1.6" strokeLinecap="round" strokeLinejoin="round" />
    </svg>
  );
}
