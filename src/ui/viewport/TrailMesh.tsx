// paper §4.2.3 staging: the motion trail of one object, drawn over its own geometry by the trail
// shader. Hidden until a staging clip gives the object a trail; the pose driver shows it.
import { useEffect, useMemo } from 'react';
import type { BufferGeometry } from 'three';
import type { FfdUniforms } from '../../render/ffd-material';
import type { MeshRegistry } from '../../render/mesh-registry';
import { createTrailMaterial } from '../../render/trail-material';

const noRaycast = () => {};

export function TrailMesh({ objectId, geometry, ffd, registry }: { objectId: string; geometry: BufferGeometry; ffd: FfdUniforms; registry: MeshRegistry }) {
  const { material, uniforms } = useMemo(() => createTrailMaterial(ffd), [ffd]);
  useEffect(() => () => material.dispose(), [material]);
  return (
    <mesh
      ref={(mesh) => registry.attachTrail(objectId, mesh, uniforms)}
      geometry={geometry}
      material={material}
      visible={false}
      // The trail reaches beyond the object's bounds, and clicks go to the object.
      frustumCulled={false}
      raycast={noRaycast}
      renderOrder={1}
    />
  );
}
