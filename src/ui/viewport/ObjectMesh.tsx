import type { ThreeEvent } from '@react-three/fiber';
import { useEffect, useMemo } from 'react';
import { modelBox } from '../../engine/compile';
import type { SceneObject } from '../../engine/schema';
import { useUi } from '../../store/ui-store';
import { bundledGeometry } from '../../render/built-models';
import { bundledLook } from '../../render/object-look';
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

export function ObjectMesh({ object, selected, registry }: Props) {
  const geometry = useMemo(() => bundledGeometry(object.model), [object.model]);
  const box = useMemo(() => modelBox(object.model), [object.model]);
  const look = useMemo(() => bundledLook(box, object.color), [box]); // eslint-disable-line react-hooks/exhaustive-deps
  const surface = look.surfaces[0]!;
  const showLattice = useUi((state) => state.showLattice);
  const isFloor = object.model === 'floor';

  useEffect(() => {
    surface.color.set(object.color);
  }, [surface, object.color]);
  useEffect(() => {
    surface.emissive.set(selected ? '#0f1d3a' : '#000000');
  }, [surface, selected]);
  useLookLifetime(look);

  const onClick = (event: ThreeEvent<MouseEvent>) => {
    if (event.delta > CLICK_SLOP_PX || gizmoEngaged()) return; // an orbit drag, not a click
    event.stopPropagation();
    useUi.getState().selectObject(object.id, event.shiftKey);
  };

  return (
    <mesh
      name={object.name}
      ref={(mesh) => registry.attach(object.id, mesh, look.uniforms)}
      geometry={geometry}
      material={surface}
      customDepthMaterial={look.depth}
      castShadow={!isFloor}
      receiveShadow
      onClick={onClick}
      visible={!object.hidden}
    >
      {selected && showLattice && <LatticeCage box={box} uniforms={look.uniforms} />}
      {!isFloor && <TrailMesh objectId={object.id} geometry={geometry} ffd={look.uniforms} registry={registry} />}
    </mesh>
  );
}
