// A removed mesh's look is disposed a moment later, so the meshes that take its place inherit its
// shader programs (render/object-look.ts); a look whose mesh comes back is kept.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import type { LatticeBox } from '../../src/engine/ffd';
import { bundledLook, disposeLookSoon, keepLook, type ObjectLook } from '../../src/render/object-look';

const box: LatticeBox = { min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] };

function disposals(look: ObjectLook): () => number {
  let count = 0;
  for (const material of [...look.surfaces, look.depth]) material.addEventListener('dispose', () => count++);
  return () => count;
}

describe('disposeLookSoon', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('disposes every material of the look a second later, not at once', () => {
    const look = bundledLook(box, '#e8412c');
    const disposed = disposals(look);
    disposeLookSoon(look);
    vi.advanceTimersByTime(999);
    expect(disposed()).toBe(0);
    vi.advanceTimersByTime(1);
    expect(disposed()).toBe(2);
    vi.advanceTimersByTime(5000);
    expect(disposed()).toBe(2);
  });

  it('keeps a look whose mesh came back (a remount), and disposes it at its next removal', () => {
    const look = bundledLook(box, '#3d8fd6');
    const disposed = disposals(look);
    disposeLookSoon(look);
    vi.advanceTimersByTime(500);
    keepLook(look);
    vi.advanceTimersByTime(5000);
    expect(disposed()).toBe(0);
    disposeLookSoon(look);
    disposeLookSoon(look); // twice removed, once disposed
    vi.advanceTimersByTime(1000);
    expect(disposed()).toBe(2);
  });
});
