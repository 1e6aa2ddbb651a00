// A bounding volume hierarchy over a proxy's triangles: built once from the rest shape, then refit
// (never rebuilt) to wherever the vertices moved, in place. Flat typed arrays, nodes in depth-first
// order (a node's left child follows it, so children always come after their parent).
/** The most triangles a leaf holds. */
export const LEAF_SIZE = 4;

export class TriangleBVH {
  /** Per node: min xyz, max xyz. */
  readonly bounds: Float64Array;
  /** Per node: its right child, or −1 for a leaf (the left child is the next node). */
  readonly right: Int32Array;
  /** Per leaf: where its triangles start in `order`, and how many. */
  readonly first: Int32Array;
  readonly count: Int32Array;
  /** Triangle numbers, leaf by leaf. */
  readonly order: Int32Array;
  /** Per triangle: its box (min xyz, max xyz), as of the last refit. */
  readonly triangleBounds: Float64Array;
  readonly nodeCount: number;
  /** The longest path from the root to a leaf, in nodes. */
  readonly depth: number;

  constructor(positions: ArrayLike<number>, private readonly indices: ArrayLike<number>) {
    const triangles = indices.length / 3;
    const capacity = Math.max(1, 2 * triangles);
    this.bounds = new Float64Array(6 * capacity);
    this.right = new Int32Array(capacity);
    this.first = new Int32Array(capacity);
    this.count = new Int32Array(capacity);
    this.order = Int32Array.from({ length: triangles }, (_, t) => t);
    this.triangleBounds = new Float64Array(6 * triangles);
    const centroids = new Float64Array(3 * triangles);
    for (let t = 0; t < triangles; t++) {
      for (let axis = 0; axis < 3; axis++) {
        centroids[3 * t + axis] = (positions[3 * indices[3 * t]! + axis]! + positions[3 * indices[3 * t + 1]! + axis]! + positions[3 * indices[3 * t + 2]! + axis]!) / 3;
      }
    }
    let nodes = 0, depth = 0;
    // Median split along the widest axis of the triangles' centroids.
    const build = (start: number, end: number, level: number): void => {
      const node = nodes++;
      depth = Math.max(depth, level);
      if (end - start <= LEAF_SIZE) {
        this.right[node] = -1;
        this.first[node] = start;
        this.count[node] = end - start;
        return;
      }
      let axis = 0, widest = -1;
      for (let a = 0; a < 3; a++) {
        let lo = Infinity, hi = -Infinity;
        for (let i = start; i < end; i++) {
          const c = centroids[3 * this.order[i]! + a]!;
          lo = Math.min(lo, c);
          hi = Math.max(hi, c);
        }
        if (hi - lo > widest) (widest = hi - lo), (axis = a);
      }
      const sorted = Array.from(this.order.subarray(start, end)).sort((p, q) => centroids[3 * p + axis]! - centroids[3 * q + axis]! || p - q);
      this.order.set(sorted, start);
      const middle = (start + end) >> 1;
      build(start, middle, level + 1);
      this.right[node] = nodes;
      build(middle, end, level + 1);
    };
    build(0, triangles, 1);
    this.nodeCount = nodes;
    this.depth = depth;
    this.refit(positions);
  }

  isLeaf(node: number): boolean {
    return this.right[node]! < 0;
  }

  /** Recomputes every triangle's and node's box from `positions` (the same vertices, moved). */
  refit(positions: ArrayLike<number>): void {
    const triangles = this.triangleBounds, indices = this.indices;
    for (let t = 0; t < indices.length / 3; t++) {
      const a = 3 * indices[3 * t]!, b = 3 * indices[3 * t + 1]!, c = 3 * indices[3 * t + 2]!;
      for (let axis = 0; axis < 3; axis++) {
        const pa = positions[a + axis]!, pb = positions[b + axis]!, pc = positions[c + axis]!;
        triangles[6 * t + axis] = pa < pb ? (pa < pc ? pa : pc) : pb < pc ? pb : pc;
        triangles[6 * t + 3 + axis] = pa > pb ? (pa > pc ? pa : pc) : pb > pc ? pb : pc;
      }
    }
    const bounds = this.bounds;
    for (let node = this.nodeCount - 1; node >= 0; node--) {
      const b = 6 * node;
      const right = this.right[node]!;
      if (right >= 0) {
        unite(bounds, b, bounds, b + 6, bounds, 6 * right);
        continue;
      }
      const first = this.first[node]!, end = first + this.count[node]!;
      for (let i = 0; i < 6; i++) bounds[b + i] = triangles[6 * this.order[first]! + i]!;
      for (let n = first + 1; n < end; n++) unite(bounds, b, bounds, b, triangles, 6 * this.order[n]!);
    }
  }
}

/** Writes the union of boxes p (at i) and q (at j) to out (at o). */
function unite(out: Float64Array, o: number, p: Float64Array, i: number, q: Float64Array, j: number): void {
  for (let axis = 0; axis < 3; axis++) {
    out[o + axis] = Math.min(p[i + axis]!, q[j + axis]!);
    out[o + 3 + axis] = Math.max(p[i + 3 + axis]!, q[j + 3 + axis]!);
  }
}

/** Whether node i of p is to be opened before node j of q: its box is the larger (by the sum of its sides). */
export function opensFirst(p: TriangleBVH, i: number, q: TriangleBVH, j: number): boolean {
  const a = p.bounds, b = q.bounds, o = 6 * i, r = 6 * j;
  return a[o + 3]! - a[o]! + a[o + 4]! - a[o + 1]! + a[o + 5]! - a[o + 2]! >= b[r + 3]! - b[r]! + b[r + 4]! - b[r + 1]! + b[r + 5]! - b[r + 2]!;
}
