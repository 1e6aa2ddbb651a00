import { describe, expect, it } from 'vitest';
import { snapCandidates, snapSpan, snapTime } from '../../src/store/snap';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

describe('snapping', () => {
  it('snaps to the nearest candidate within the threshold, else to a whole frame', () => {
    expect(snapTime(1.96, [2, 3], 0.05, 30)).toEqual({ time: 2, target: 2 });
    expect(snapTime(2.04, [2, 2.06], 0.05, 30)).toEqual({ time: 2.06, target: 2.06 });
    const framed = snapTime(1.51, [2], 0.05, 30);
    expect(framed.target).toBeNull();
    expect(framed.time * 30).toBeCloseTo(Math.round(1.51 * 30), 9);
  });

  it('snaps a moving span by whichever edge is nearer a candidate', () => {
    expect(snapSpan(0.97, 1, [3], 0.05, 30)).toEqual({ time: 29 / 30, target: null });
    expect(snapSpan(1.97, 1, [3], 0.05, 30)).toEqual({ time: 2, target: 3 });
    expect(snapSpan(2.99, 1, [3], 0.05, 30)).toEqual({ time: 3, target: 3 });
  });

  it('collects other clips’ edges, the playhead and markers, not the moving clips’', () => {
    const doc = restore(rawScene({ objects: [object('o')], tracks: [track('t', 'scale', 'o', [linearClip('a', 0, 1, {}), linearClip('b', 2, 1.5, {})])] }));
    const candidates = snapCandidates(doc, new Set(['a']), 1.25, [5]);
    expect(candidates).toEqual(expect.arrayContaining([2, 3.5, 1.25, 5]));
    expect(candidates).not.toContain(1);
  });
});
