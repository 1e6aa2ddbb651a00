// The viewport's map from object id to the three.js mesh and lattice uniforms that show it, so the
// per-frame pose driver writes poses straight into them without going through React.
import type { Mesh } from 'three';
import type { Pose } from '../../engine/compile';
import type { FfdUniforms } from './ffd-material';

interface Entry {
  mesh: Mesh;
  uniforms: FfdUniforms;
}

export class MeshRegistry {
  private readonly entries = new Map<string, Entry>();

  attach(objectId: string, mesh: Mesh | null, uniforms: FfdUniforms): void {
    if (mesh) this.entries.set(objectId, { mesh, uniforms });
    else this.entries.delete(objectId);
  }

  applyPoses(poses: readonly Pose[]): void {
    for (let i = 0; i < poses.length; i++) {
      const pose = poses[i]!;
      const entry = this.entries.get(pose.objectId);
      if (!entry) continue;
      entry.mesh.position.copy(pose.position);
      entry.mesh.quaternion.copy(pose.quaternion);
      entry.mesh.scale.copy(pose.scale);
      entry.uniforms.ffdOffsets.value.set(pose.lattice);
    }
  }
}
