// The geometry of every object for the glTF bake, as the viewport has it: bundled models built
// from their recipes, brought ones from this browser's store (an object whose model is not here is skipped).
import type { SceneDoc } from '../engine/schema';
import { loadCustomModel } from '../render/custom-models';
import { bundledGeometry } from '../render/built-models';
import type { BakeSource, GeometryOf } from './gltf-bake';

export async function loadBakeSources(doc: SceneDoc): Promise<GeometryOf> {
  const sources = new Map<string, BakeSource | null>();
  await Promise.all(
    doc.objects.map(async (object) => {
      if (object.model === 'custom' && object.custom) {
        const model = await loadCustomModel(object.custom.hash).catch(() => undefined);
        sources.set(object.id, model ? { geometry: model.geometry, materials: model.materials } : null);
      } else {
        sources.set(object.id, { geometry: bundledGeometry(object.model) });
      }
    }),
  );
  return (object) => sources.get(object.id) ?? null;
}
