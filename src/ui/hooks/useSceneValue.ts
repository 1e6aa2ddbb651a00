// A value derived from the document, for a component that draws only part of it: it re-renders
// when the value changes in substance, not whenever the document does. (A curve drag changes the
// document at every pointer move; the timeline, the library and most of the inspector need not follow.)
import { useStoreWithEqualityFn } from 'zustand/traditional';
import type { SceneDoc } from '../../engine/schema';
import { useScene } from '../../store/scene-store';

/** Structural equality for plain data (primitives, arrays, plain objects); the same object is equal at once. */
export function sameValue(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a)) return Array.isArray(b) && a.length === b.length && a.every((item, i) => sameValue(item, b[i]));
  if (Array.isArray(b) || Object.getPrototypeOf(a) !== Object.getPrototypeOf(b)) return false;
  const keys = Object.keys(a);
  if (keys.length !== Object.keys(b).length) return false;
  return keys.every((key) => Object.prototype.hasOwnProperty.call(b, key) && sameValue((a as Record<string, unknown>)[key], (b as Record<string, unknown>)[key]));
}

/** `derive(doc)`, kept while a new document derives the same value (by `sameValue`). */
export function useSceneValue<T>(derive: (doc: SceneDoc) => T): T {
  return useStoreWithEqualityFn(useScene, (state) => derive(state.doc), sameValue);
}
