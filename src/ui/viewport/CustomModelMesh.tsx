// An object whose model the user brought: its file comes from IndexedDB (by content hash) and is
// merged into one mesh with its own materials, each patched with the FFD chunk. Until it is there,
// or when this browser does not have it, a grey box of the model's size stands in, deforming with
// the same lattice, so the animation still reads.
import type { ThreeEvent } from '@react-three/fiber';
import { useEffect, useMemo, useState } from 'react';
import { BoxGeometry, MeshDepthMaterial, MeshStandardMaterial, RGBADepthPacking, type BufferGeometry } from 'three';
import { boxSize } from '../../engine/ffd';
import { objectBox } from '../../engine/model-box';
import type { SceneObject } from '../../engine/schema';
import type { ImportedModel } from '../../io/model-import';
import { useUi } from '../../store/ui-store';
import { loadCustomModel } from './custom-models';
import { createFfdUniforms, patch } from './ffd-material';
import { LatticeCage } from './LatticeCage';
import { TrailMesh } from './TrailMesh';
import type { MeshRegistry } from './mesh-registry';
import { gizmoEngaged } from './TransformGizmo';

const CLICK_SLOP_PX = 4;
export const PLACEHOLDER_COLOR = '#9ea3ab';

interface Props {
  object: SceneObject;
  selected: boolean;
  registry: MeshRegistry;
}

export function CustomModelMesh({ object, selected, registry }: Props) {
  const custom = object.custom!;
  const [model, setModel] = useState<ImportedModel | 'missing' | null>(null);
  useEffect(() => {
    let live = true;
    setModel(null);
    loadCustomModel(custom.hash).then((loaded) => live && setModel(loaded ?? 'missing'), () => live && setModel('missing'));
    return () => {
      live = false;
    };
  }, [custom.hash]);

  const box = useMemo(() => objectBox(object), [custom]); // eslint-disable-line react-hooks/exhaustive-deps
  const { geometry, surfaces, depth, uniforms, placeholder } = useMemo(() => {
    const uniforms = createFfdUniforms(box);
    const ready = model !== null && model !== 'missing';
    const surfaces = ready
      ? model.materials.map((m) => m.clone() as MeshStandardMaterial)
      : [new MeshStandardMaterial({ color: PLACEHOLDER_COLOR, roughness: 0.8, transparent: true, opacity: 0.85 })];
    for (const surface of surfaces) patch(surface, uniforms, true);
    const depth = new MeshDepthMaterial({ depthPacking: RGBADepthPacking });
    patch(depth, uniforms, false);
    const geometry: BufferGeometry = ready ? model.geometry : placeholderGeometry(box);
    return { geometry, surfaces, depth, uniforms, placeholder: !ready };
  }, [model, box]);
  const showLattice = useUi((state) => state.showLattice);

  useEffect(() => {
    for (const surface of surfaces) surface.emissive.set(selected ? '#0f1d3a' : '#000000');
  }, [surfaces, selected]);
  useEffect(() => () => {
    for (const surface of surfaces) surface.dispose();
    depth.dispose();
    if (placeholder) geometry.dispose();
  }, [surfaces, depth, geometry, placeholder]);

  const onClick = (event: ThreeEvent<MouseEvent>) => {
    if (event.delta > CLICK_SLOP_PX || gizmoEngaged()) return;
    event.stopPropagation();
    useUi.getState().selectObject(object.id, event.shiftKey);
  };

  return (
    <mesh
      name={object.name}
      ref={(mesh) => registry.attach(object.id, mesh, uniforms)}
      geometry={geometry}
      material={surfaces.length === 1 ? surfaces[0] : surfaces}
      customDepthMaterial={depth}
      castShadow
      receiveShadow
      onClick={onClick}
      visible={!object.hidden}
      userData={{ placeholder }}
    >
      {selected && showLattice && <LatticeCage box={box} uniforms={uniforms} />}
      <TrailMesh objectId={object.id} geometry={geometry} ffd={uniforms} registry={registry} />
    </mesh>
  );
}

/** A box of the model's size, subdivided so the lattice bends it visibly. */
function placeholderGeometry(box: ReturnType<typeof objectBox>): BufferGeometry {
  const geometry = new BoxGeometry(boxSize(box, 0), boxSize(box, 1), boxSize(box, 2), 6, 6, 6);
  geometry.translate((box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2);
  return geometry;
}
