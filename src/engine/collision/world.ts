// A scene's colliders and the contacts between them at one time. Broad phase: the colliders'
// bounds (which hold their proxies however their lattices deform them) swept along x (sort and
// sweep; the order barely changes from frame to frame, so an insertion sort); narrow phase
// (narrow-phase.ts) only for pairs whose bounds, widened by the contact gap, overlap, and only
// when one of the two changed since the pair was last tested. So only those colliders are deformed
// and placed in a frame. Steady-state frames allocate nothing.
import { Vector3 } from 'three';
import { compiledSceneOf, evaluate } from '../evaluate';
import { objectBox } from '../model-box';
import type { Pose } from '../pose';
import type { SceneDoc, SceneObject } from '../schema';
import { Collider } from './collider';
import { CONTACT_GAP_SHARE, contactBetween, FrameTiming, type ContactGeometry } from './narrow-phase';
import { proxyMesh } from './proxy';

export interface Contact extends ContactGeometry {
  /** Object indices in the document, a < b. */
  a: number;
  b: number;
}

interface PairState {
  versionA: number;
  versionB: number;
  touching: boolean;
  contact: ContactGeometry;
}

/** Objects that collide: those marked as colliders, and drawn (a hidden object makes no contacts). */
export const collides = (object: SceneObject) => object.collider && !object.hidden;

export class CollisionWorld {
  private colliders: Collider[] = [];
  private order = new Int32Array(0);
  private readonly pairs = new Map<number, PairState>();
  private readonly pool: Contact[] = [];
  private count = 0;
  private objects: readonly SceneObject[] = [];
  private readonly timing = new FrameTiming();
  private objectCount = 0;

  /** Builds colliders for a document's objects, keeping those whose object is unchanged. */
  sync(doc: SceneDoc): void {
    // Apart from rebuild: a function with closures allocates their context on every call, returned early or not.
    if (doc.objects !== this.objects) this.rebuild(doc);
  }

  private rebuild(doc: SceneDoc): void {
    const kept = new Map(this.colliders.map((c) => [c.objectId, c]));
    const previous = new Map(this.objects.map((o) => [o.id, o]));
    this.colliders = [];
    doc.objects.forEach((object, index) => {
      if (!collides(object)) return;
      const old = kept.get(object.id);
      const before = previous.get(object.id);
      const sameShape = old && old.objectIndex === index && before?.model === object.model && before.custom?.hash === object.custom?.hash;
      this.colliders.push(sameShape ? old : new Collider(index, object.id, objectBox(object), proxyMesh(object)));
    });
    this.objects = doc.objects;
    this.objectCount = doc.objects.length;
    this.order = Int32Array.from(this.colliders.keys());
    this.pairs.clear();
  }

  /**
   * Updates the colliders from the poses evaluate(doc, t) returned (and the velocities it found),
   * and finds this frame's contacts; returns how many there are, read with contact(i) until the
   * next step. A frame is 1 / fps long: its contacts are those within half a frame of t.
   */
  step(doc: SceneDoc, poses: readonly Pose[]): number {
    this.sync(doc);
    const frames = compiledSceneOf(doc).frames;
    const colliders = this.colliders;
    let fastest = 0;
    for (let c = 0; c < colliders.length; c++) {
      const collider = colliders[c]!;
      collider.update(poses[collider.objectIndex]!, frames[collider.objectIndex]!.motion.velocity);
      if (collider.speed > fastest) fastest = collider.speed;
    }
    const halfFrame = (this.timing.halfFrame = 0.5 / doc.settings.fps);
    this.sortByMinX();
    this.count = 0;
    const order = this.order;
    for (let i = 0; i < order.length; i++) {
      const first = colliders[order[i]!]!;
      // The farthest along x that anything can still touch it: its gap with the largest, at the fastest's speed.
      const reach = first.bounds.max.x + CONTACT_GAP_SHARE * first.boundsExtent + (first.speed + fastest) * halfFrame;
      for (let j = i + 1; j < order.length; j++) {
        const second = colliders[order[j]!]!;
        if (second.bounds.min.x > reach) break;
        if (!this.boundsNear(first, second)) continue;
        if (first.objectIndex < second.objectIndex) this.testPair(first, second);
        else this.testPair(second, first);
      }
    }
    return this.count;
  }

  /** The i-th contact of the last step (a reused record). */
  contact(i: number): Contact {
    return this.pool[i]!;
  }

  get contactCount(): number {
    return this.count;
  }

  /** Evaluates the document at t and finds the contacts then: the live check of one frame. */
  stepAt(doc: SceneDoc, t: number): number {
    this.sync(doc);
    return this.step(doc, evaluate(doc, t));
  }

  /** Whether a's and b's bounds, widened by how near they may come and still touch, overlap. */
  private boundsNear(a: Collider, b: Collider): boolean {
    const p = a.bounds, q = b.bounds;
    const gap = CONTACT_GAP_SHARE * Math.min(a.boundsExtent, b.boundsExtent) + (a.speed + b.speed) * this.timing.halfFrame;
    return p.min.x <= q.max.x + gap && q.min.x <= p.max.x + gap && p.min.y <= q.max.y + gap && q.min.y <= p.max.y + gap && p.min.z <= q.max.z + gap && q.min.z <= p.max.z + gap;
  }

  private testPair(a: Collider, b: Collider): void {
    const key = a.objectIndex * this.objectCount + b.objectIndex;
    let state = this.pairs.get(key);
    if (!state) {
      state = { versionA: -1, versionB: -1, touching: false, contact: { point: new Vector3(), normal: new Vector3(), penetrating: false } };
      this.pairs.set(key, state);
    }
    if (state.versionA !== a.version || state.versionB !== b.version) {
      state.touching = contactBetween(a, b, state.contact, this.timing);
      state.versionA = a.version;
      state.versionB = b.version;
    }
    if (!state.touching) return;
    const contact = this.nextRecord();
    contact.a = a.objectIndex;
    contact.b = b.objectIndex;
    contact.point.copy(state.contact.point);
    contact.normal.copy(state.contact.normal);
    contact.penetrating = state.contact.penetrating;
  }

  private nextRecord(): Contact {
    let record = this.pool[this.count];
    if (!record) this.pool.push((record = { a: 0, b: 0, point: new Vector3(), normal: new Vector3(), penetrating: false }));
    this.count++;
    return record;
  }

  private sortByMinX(): void {
    const order = this.order, colliders = this.colliders;
    for (let i = 1; i < order.length; i++) {
      const item = order[i]!;
      const x = colliders[item]!.bounds.min.x;
      let j = i - 1;
      while (j >= 0 && colliders[order[j]!]!.bounds.min.x > x) {
        order[j + 1] = order[j]!;
        j--;
      }
      order[j + 1] = item;
    }
  }
}
