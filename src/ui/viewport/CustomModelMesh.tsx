// An object whose model the user brought: its file comes from IndexedDB (by content hash) and is
// merged into one mesh with its own materials, each patched with the FFD chunk. Until it is there,
// or when this browser does not have it, a grey box of the model's size stands in, deforming with
// the same lattice, so the animation still reads.
import type { ThreeEvent } from '@react-three/fiber';
import { useEffect, useMemo, useState } from 'react';
import type { BufferGeometry } from 'three';
import { objectBox } from '../../engine/model-box';
import type { SceneObject } from '../../engine/schema';
import type { ImportedModel } from '../../io/model-import';
import { useUi } from '../../store/ui-store';
import { loadCustomModel } from '../../render/custom-models';
import { placeholderGeometry } from '../../render/models';
import { customLook } from '../../render/object-look';
import { LatticeCage } from './LatticeCage';
import { TrailMesh } from './TrailMesh';
import type { MeshRegistry } from '../../render/mesh-registry';
import { gizmoEngaged } from './TransformGizmo';
import { useLookLifetime } from './useLookLifetime';

const CLICK_SLOP_PX = 4;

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
  const { geometry, surfaces, depth, uniforms, look, placeholder } = useMemo(() => {
    const ready = model !== null && model !== 'missing';
    const look = customLook(box, ready ? model : null);
    const geometry: BufferGeometry = ready ? model.geometry : placeholderGeometry(box);
    return { ...look, look, geometry, placeholder: !ready };
  }, [model, box]);
  const showLattice = useUi((state) => state.showLattice);

  useEffect(() => {
    for (const surface of surfaces) surface.emissive.set(selected ? '#0f1d3a' : '#000000');
  }, [surfaces, selected]);
  useLookLifetime(look);
  useEffect(() => () => {
    if (placeholder) geometry.dispose();
  }, [geometry, placeholder]);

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
