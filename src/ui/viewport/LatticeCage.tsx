// Draws the selected object's 4×4×4 FFD lattice (paper Figure 4a) as control points joined along
// the grid, following the deformation: each frame reads the offsets the pose driver wrote into the
// object's lattice uniforms. Allocation-free per frame.
import { useFrame } from '@react-three/fiber';
import { useEffect, useMemo } from 'react';
import { BufferAttribute, BufferGeometry, LineBasicMaterial, PointsMaterial } from 'three';
import { LATTICE_FLOATS, LATTICE_POINTS, latticeIndex, restCoordinate, type LatticeBox } from '../../engine/ffd';
import type { FfdUniforms } from '../../render/ffd-material';

const noRaycast = () => null;

function cageEdges(): number[] {
  const edges: number[] = [];
  for (let k = 0; k < 4; k++)
    for (let j = 0; j < 4; j++)
      for (let i = 0; i < 4; i++) {
        const here = latticeIndex(i, j, k);
        if (i < 3) edges.push(here, latticeIndex(i + 1, j, k));
        if (j < 3) edges.push(here, latticeIndex(i, j + 1, k));
        if (k < 3) edges.push(here, latticeIndex(i, j, k + 1));
      }
  return edges;
}

export function LatticeCage({ box, uniforms }: { box: LatticeBox; uniforms: FfdUniforms }) {
  const { geometry, rest, points, lines } = useMemo(() => {
    const rest = new Float32Array(LATTICE_FLOATS);
    for (let p = 0; p < LATTICE_POINTS; p++) for (let a = 0; a < 3; a++) rest[3 * p + a] = restCoordinate(box, p, a);
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(rest.slice(), 3));
    geometry.setIndex(cageEdges());
    // Amber: apart from the scene's colours and from the pixel classes the e2e tests read.
    const style = { color: '#f0a020', transparent: true, depthTest: false };
    return { geometry, rest, points: new PointsMaterial({ ...style, size: 6, sizeAttenuation: false }), lines: new LineBasicMaterial({ ...style, opacity: 0.45 }) };
  }, [box]);
  useEffect(() => () => {
    geometry.dispose();
    points.dispose();
    lines.dispose();
  }, [geometry, points, lines]);

  useFrame(() => {
    const position = geometry.getAttribute('position') as BufferAttribute;
    const target = position.array as Float32Array;
    const offsets = uniforms.ffdOffsets.value;
    for (let i = 0; i < LATTICE_FLOATS; i++) target[i] = rest[i]! + offsets[i]!;
    position.needsUpdate = true;
  });

  return (
    <>
      <lineSegments geometry={geometry} material={lines} raycast={noRaycast} renderOrder={10} frustumCulled={false} />
      <points geometry={geometry} material={points} raycast={noRaycast} renderOrder={11} frustumCulled={false} />
    </>
  );
}
