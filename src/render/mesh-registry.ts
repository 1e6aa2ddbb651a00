// The viewport's map from object id to the three.js mesh and lattice uniforms that show it, so the
// per-frame pose driver writes poses straight into them without going through React.
import { Quaternion, type Mesh } from 'three';
import type { Pose } from '../engine/compile';
import type { TrailAppearance } from '../engine/pose';
import type { FfdUniforms } from './ffd-material';
import { trailTexture, type TrailUniforms } from './trail-material';

interface Entry {
  mesh: Mesh;
  uniforms: FfdUniforms;
}

interface TrailEntry {
  mesh: Mesh;
  uniforms: TrailUniforms;
  /** The look last written into the uniforms (poses point at one prepared per staging clip). */
  appearance: TrailAppearance | null;
}

const inverse = new Quaternion();

export class MeshRegistry {
  private readonly entries = new Map<string, Entry>();
  private readonly trails = new Map<string, TrailEntry>();

  attach(objectId: string, mesh: Mesh | null, uniforms: FfdUniforms): void {
    if (mesh) this.entries.set(objectId, { mesh, uniforms });
    else this.entries.delete(objectId);
  }

  /** The staging trail's mesh of an object (a child of its mesh, so it shares its transform). */
  attachTrail(objectId: string, mesh: Mesh | null, uniforms: TrailUniforms): void {
    if (mesh) this.trails.set(objectId, { mesh, uniforms, appearance: null });
    else this.trails.delete(objectId);
  }

  /** Writes the poses at scene time `time` (the trail's noise is seeded by it). */
  applyPoses(poses: readonly Pose[], time: number): void {
    for (let i = 0; i < poses.length; i++) {
      const pose = poses[i]!;
      const entry = this.entries.get(pose.objectId);
      if (!entry) continue;
      entry.mesh.position.copy(pose.position);
      entry.mesh.quaternion.copy(pose.quaternion);
      entry.mesh.scale.copy(pose.scale);
      entry.uniforms.ffdOffsets.value.set(pose.lattice);
      const trail = this.trails.get(pose.objectId);
      if (trail) applyTrail(trail, pose, time);
    }
  }
}

function applyTrail(entry: TrailEntry, pose: Pose, time: number): void {
  const { length, direction, appearance } = pose.trail;
  entry.mesh.visible = length > 0 && appearance !== null;
  if (!entry.mesh.visible) return;
  const u = entry.uniforms;
  // Direction × length is a world vector; the shader extrudes in model space.
  u.trailOffset.value.copy(direction).multiplyScalar(length).applyQuaternion(inverse.copy(pose.quaternion).invert()).divide(pose.scale);
  u.trailTime.value = time;
  if (appearance === entry.appearance) return;
  entry.appearance = appearance;
  u.trailColor.value.set(appearance!.color);
  u.trailOpacity.value = appearance!.opacity;
  const map = trailTexture(appearance!.texture);
  u.trailMapOn.value = map ? 1 : 0;
  if (map) u.trailMap.value = map;
}
