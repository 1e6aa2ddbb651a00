import { useLoader, type ThreeEvent } from '@react-three/fiber';
import { useEffect, useMemo } from 'react';
import type { Mesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { modelBox } from '../../engine/compile';
import modelCatalog from '../../engine/model-catalog.json';
import type { SceneObject } from '../../engine/schema';
import { useUi } from '../../store/ui-store';
import { createFfdMaterials } from './ffd-material';
import { LatticeCage } from './LatticeCage';
import { TrailMesh } from './TrailMesh';
import type { MeshRegistry } from './mesh-registry';
import { gizmoEngaged } from './TransformGizmo';

const CLICK_SLOP_PX = 4;

export function modelUrl(model: string): string {
  const file = (modelCatalog as Record<string, { file: string }>)[model]?.file ?? `models/${model}.glb`;
  return `${import.meta.env.BASE_URL}${file}`;
}

interface Props {
  object: SceneObject;
  selected: boolean;
  registry: MeshRegistry;
}

export function ObjectMesh({ object, selected, registry }: Props) {
  const gltf = useLoader(GLTFLoader, modelUrl(object.model));
  const geometry = useMemo(() => (gltf.scene.getObjectByName(object.model) as Mesh).geometry, [gltf, object.model]);
  const box = useMemo(() => modelBox(object.model), [object.model]);
  const materials = useMemo(() => createFfdMaterials(box, object.color), [box]);
  const showLattice = useUi((state) => state.showLattice);
  const isFloor = object.model === 'floor';

  useEffect(() => {
    materials.surface.color.set(object.color);
  }, [materials, object.color]);
  useEffect(() => {
    materials.surface.emissive.set(selected ? '#0f1d3a' : '#000000');
  }, [materials, selected]);
  useEffect(() => () => {
    materials.surface.dispose();
    materials.depth.dispose();
  }, [materials]);

  const onClick = (event: ThreeEvent<MouseEvent>) => {
    if (event.delta > CLICK_SLOP_PX || gizmoEngaged()) return; // an orbit drag, not a click
    event.stopPropagation();
    useUi.getState().selectObject(object.id, event.shiftKey);
  };

  return (
    <mesh
      name={object.name}
      ref={(mesh) => registry.attach(object.id, mesh, materials.uniforms)}
      geometry={geometry}
      material={materials.surface}
      customDepthMaterial={materials.depth}
      castShadow={!isFloor}
      receiveShadow
      onClick={onClick}
      visible={!object.hidden}
    >
      {selected && showLattice && <LatticeCage box={box} uniforms={materials.uniforms} />}
      {!isFloor && <TrailMesh objectId={object.id} geometry={geometry} ffd={materials.uniforms} registry={registry} />}
    </mesh>
  );
}
