// A coarse mesh's vertices lie on the surface it samples and its faces are chords: on a convex
// surface every face sits inside it. Moving each vertex out along its normal by half the sag of
// its faces makes the mesh straddle the surface instead, half as far from it at worst.
import type { ProxyMesh } from './model-proxies';

/**
 * Moves the vertices of `mesh` in place. A face's sag is estimated from its corners' normals: an
 * edge's middle lies (pj − pi)·(nj − ni) / 8 inside a circular arc through its ends, and a face's
 * middle 4/9 of its edges' sum inside (as on a sphere); negative where the surface is concave. A
 * vertex takes half the sag of its most-bent face; vertices at one position (a crease's two sides)
 * move together, so the crease does not open.
 */
export function straddle(mesh: ProxyMesh): void {
  const { positions: p, normals: n, indices } = mesh;
  const vertexCount = p.length / 3;
  const sag = new Float64Array(vertexCount);
  for (let t = 0; t < indices.length; t += 3) {
    let edges = 0;
    for (let e = 0; e < 3; e++) {
      const i = 3 * indices[t + e]!, j = 3 * indices[t + ((e + 1) % 3)]!;
      edges += (p[j]! - p[i]!) * (n[j]! - n[i]!) + (p[j + 1]! - p[i + 1]!) * (n[j + 1]! - n[i + 1]!) + (p[j + 2]! - p[i + 2]!) * (n[j + 2]! - n[i + 2]!);
    }
    const face = (4 / 9) * (edges / 8);
    for (let e = 0; e < 3; e++) {
      const v = indices[t + e]!;
      if (Math.abs(face) > Math.abs(sag[v]!)) sag[v] = face;
    }
  }
  const groups = new Map<string, number[]>();
  for (let v = 0; v < vertexCount; v++) {
    const key = `${p[3 * v]!.toFixed(6)},${p[3 * v + 1]!.toFixed(6)},${p[3 * v + 2]!.toFixed(6)}`;
    const group = groups.get(key);
    if (group) group.push(v);
    else groups.set(key, [v]);
  }
  for (const group of groups.values()) {
    let dx = 0, dy = 0, dz = 0;
    for (const v of group) {
      const push = sag[v]! / 2;
      dx += push * n[3 * v]!;
      dy += push * n[3 * v + 1]!;
      dz += push * n[3 * v + 2]!;
    }
    for (const v of group) {
      p[3 * v] = p[3 * v]! + dx / group.length;
      p[3 * v + 1] = p[3 * v + 1]! + dy / group.length;
      p[3 * v + 2] = p[3 * v + 2]! + dz / group.length;
    }
  }
}
