// The clip schedule of one track (paper §4.1 timeline sequencer, §4.2.1 Clip Direction) and its
// hold policies (registry/types.ts HoldPolicy).
import { describe, expect, it } from 'vitest';
import { packTimings, sampleSchedule as samplePacked, type ClipTiming, type ScheduleSample } from '../../src/engine/schedule';
import { HOLD_END, type HoldPolicy } from '../../src/engine/registry/types';
import { mulberry32, uniform, integer } from './helpers/random';

const clip = (start: number, duration: number, reverse = false): ClipTiming => ({ start, duration, reverse });
const REST: HoldPolicy = { after: 'rest' };

/**
 * sampleSchedule on a list of clips, packed after another track's two clips (as compile packs a
 * scene's tracks in a row), with a cursor of just the index.
 */
const OTHER_TRACK = [clip(0, 1), clip(9, 1)];
function sampleSchedule(list: readonly ClipTiming[], t: number, cursor: { index: number }, out: ScheduleSample, hold: HoldPolicy): boolean {
  const own = { first: OTHER_TRACK.length, count: list.length, index: cursor.index };
  const found = samplePacked(packTimings([...OTHER_TRACK, ...list]), t, own, out, hold);
  cursor.index = own.index;
  return found;
}

/** The clip and local time at t (the rate is checked on its own). */
function at(clips: readonly ClipTiming[], t: number, cursor = { index: 0 }, hold = HOLD_END): Omit<ScheduleSample, 'localRate'> {
  const out = { clip: -1, local: -1, localRate: NaN };
  expect(sampleSchedule(clips, t, cursor, out, hold)).toBe(true);
  return { clip: out.clip, local: out.local };
}

const contributes = (clips: readonly ClipTiming[], t: number, hold = HOLD_END) =>
  sampleSchedule(clips, t, { index: 0 }, { clip: -1, local: -1, localRate: 0 }, hold);

function rateAt(clips: readonly ClipTiming[], t: number): number {
  const out = { clip: -1, local: -1, localRate: NaN };
  sampleSchedule(clips, t, { index: 0 }, out, HOLD_END);
  return out.localRate;
}

// [1, 3)  gap  [4, 5)  [5, 7) reversed
const clips = [clip(1, 2), clip(4, 1), clip(5, 2, true)];

describe('sampleSchedule', () => {
  it('finds the active clip and its local time', () => {
    expect(at(clips, 1)).toEqual({ clip: 0, local: 0 });
    expect(at(clips, 2.5)).toEqual({ clip: 0, local: 0.75 });
    expect(at(clips, 4.25)).toEqual({ clip: 1, local: 0.25 });
  });

  it('flips local time for a Reverse clip', () => {
    expect(at(clips, 5.5)).toEqual({ clip: 2, local: 0.75 });
    expect(at(clips, 6.5)).toEqual({ clip: 2, local: 0.25 });
  });

  it('contributes nothing before the first clip starts, Forward or Reverse', () => {
    expect(contributes(clips, 0)).toBe(false);
    expect(contributes(clips, -10)).toBe(false);
    expect(contributes(clips, 0.999)).toBe(false);
    expect(contributes([clip(2, 1, true)], 0)).toBe(false);
    expect(at(clips, 1)).toEqual({ clip: 0, local: 0 });
  });

  it('gives d local / dt: 1 / duration inside a clip, negative for Reverse, 0 while an end is held', () => {
    expect(rateAt(clips, 2)).toBeCloseTo(0.5, 12);
    expect(rateAt(clips, 6)).toBeCloseTo(-0.5, 12);
    expect(rateAt(clips, 3.5)).toBe(0);
    expect(rateAt(clips, 100)).toBe(0);
  });

  it("with the 'rest' policy contributes nothing after a clip ends, until the next starts", () => {
    expect(contributes(clips, 3.5, REST)).toBe(false);
    expect(contributes(clips, 100, REST)).toBe(false);
    expect(at(clips, 2.5, { index: 0 }, REST)).toEqual({ clip: 0, local: 0.75 });
    expect(at(clips, 4, { index: 0 }, REST)).toEqual({ clip: 1, local: 0 });
  });

  it('holds the end of the previous clip between two clips', () => {
    expect(at(clips, 3)).toEqual({ clip: 0, local: 1 });
    expect(at(clips, 3.9)).toEqual({ clip: 0, local: 1 });
  });

  it('hands over to the next clip exactly at its start when clips touch', () => {
    expect(at(clips, 5)).toEqual({ clip: 2, local: 1 });
    expect(at(clips, 4.999)).toEqual({ clip: 1, local: expect.closeTo(0.999, 12) });
  });

  it('holds the end of the last clip after it (local 0 for a Reverse clip)', () => {
    expect(at(clips, 7)).toEqual({ clip: 2, local: 0 });
    expect(at(clips, 100)).toEqual({ clip: 2, local: 0 });
    expect(at([clip(0, 1)], 100)).toEqual({ clip: 0, local: 1 });
  });

  it('returns false and leaves the output alone when the track has no clips', () => {
    const out = { clip: 7, local: 0.5, localRate: 2 };
    expect(sampleSchedule([], 1, { index: 0 }, out, HOLD_END)).toBe(false);
    expect(out).toEqual({ clip: 7, local: 0.5, localRate: 2 });
  });

  it('copes with a cursor left past the end of a shorter list', () => {
    expect(at(clips, 2, { index: 99 })).toEqual({ clip: 0, local: 0.5 });
  });
});

/** Oracle: linear scan for the last clip starting at or before t; null before the first. */
function bruteForce(list: readonly ClipTiming[], t: number): Omit<ScheduleSample, 'localRate'> | null {
  let i = -1;
  for (let k = 0; k < list.length; k++) if (list[k]!.start <= t) i = k;
  if (i < 0) return null;
  const c = list[i]!;
  const local = Math.min(1, Math.max(0, (t - c.start) / c.duration));
  return { clip: i, local: c.reverse ? 1 - local : local };
}

function randomClips(random: () => number): ClipTiming[] {
  const list: ClipTiming[] = [];
  let time = uniform(random, 0, 2);
  const count = integer(random, 1, 12);
  for (let k = 0; k < count; k++) {
    const duration = uniform(random, 0.05, 2);
    list.push(clip(time, duration, random() < 0.3));
    // Sometimes the next clip touches this one, sometimes a gap follows.
    time += duration + (random() < 0.4 ? 0 : uniform(random, 0, 1.5));
  }
  return list;
}

describe('the schedule cursor cache (seeded oracle)', () => {
  for (const seed of [1, 42, 2024, 90210]) {
    it(`gives the same answers as a fresh cursor and a linear scan for random time sequences (seed ${seed})`, () => {
      const random = mulberry32(seed);
      for (let round = 0; round < 40; round++) {
        const list = randomClips(random);
        const end = list[list.length - 1]!.start + list[list.length - 1]!.duration;
        const cursor = { index: 0 };
        let t = uniform(random, -1, end + 1);
        for (let step = 0; step < 60; step++) {
          // Mostly small steps forward and back (playback, scrubbing), sometimes a jump anywhere.
          t = random() < 0.2 ? uniform(random, -1, end + 1) : t + uniform(random, -0.3, 0.6);
          const want = bruteForce(list, t);
          if (!want) {
            expect(sampleSchedule(list, t, cursor, { clip: -1, local: -1, localRate: 0 }, HOLD_END)).toBe(false);
            continue;
          }
          const cached = at(list, t, cursor);
          expect(cached).toEqual(at(list, t, { index: 0 }));
          expect(cached.clip).toBe(want.clip);
          expect(cached.local).toBeCloseTo(want.local, 12);
          expect(cursor.index).toBe(cached.clip);
        }
      }
    });
  }
});
