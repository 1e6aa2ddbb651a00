// Labels of the choices that several Actions share (paper §4.2.2).
import { AXES, CENTERS, type Axis, type Center } from '../schema-parts';

const CENTER_LABELS: Record<Center, string> = { topCenter: 'Top Center', center: 'Center', bottomCenter: 'Bottom Center', freeform: 'Freeform' };
export const CENTER_OPTIONS = CENTERS.map((value) => ({ value, label: CENTER_LABELS[value] }));
export const AXIS_OPTIONS = AXES.map((value) => ({ value, label: value.replace('-', '−') }));

export const isFreeform = (key: string) => (params: Readonly<Record<string, unknown>>) => params[key] === 'freeform';

export function axisSign(name: Axis): { axis: 0 | 1 | 2; sign: 1 | -1 } {
  return { axis: name[1] === 'X' ? 0 : name[1] === 'Y' ? 1 : 2, sign: name[0] === '-' ? -1 : 1 };
}
