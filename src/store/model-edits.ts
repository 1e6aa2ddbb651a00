// Adding an object whose model the user brought: pure (doc, args) → doc like the other edits.
import { CUSTOM_MODEL, LIMITS, type CustomModel, type SceneDoc } from '../engine/schema';
import { freshId } from './edits';

/** Objects added side by side along x, this far apart, standing on the floor (y = 0). */
const SPACING = 1.6;

export function addCustomObject(doc: SceneDoc, custom: CustomModel, name: string): { doc: SceneDoc; objectId: string | null } {
  if (doc.objects.length >= LIMITS.objects) return { doc, objectId: null };
  const objectId = freshId(doc, 'model');
  const customCount = doc.objects.filter((o) => o.model === CUSTOM_MODEL).length;
  // Centred on x by the box; lifted by its bottom so it stands on the floor.
  const x = Math.round((customCount % 5) * SPACING * 100) / 100 - (custom.min[0] + custom.max[0]) / 2;
  const y = -custom.min[1];
  const z = 1.5 - (custom.min[2] + custom.max[2]) / 2;
  const object = {
    id: objectId,
    name: name.trim().slice(0, LIMITS.nameLength) || 'Model',
    model: CUSTOM_MODEL,
    custom,
    position: [x, y, z] as [number, number, number],
    rotation: [0, 0, 0] as [number, number, number],
    scale: [1, 1, 1] as [number, number, number],
    color: '#ffffff',
    hidden: false,
    collider: true,
  };
  return { doc: { ...doc, objects: [...doc.objects, object] }, objectId };
}
