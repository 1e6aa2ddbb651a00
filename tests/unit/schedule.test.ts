// The clip schedule of one track (paper §4.1 timeline sequencer, §4.2.1 Clip Direction).
import { describe, expect, it } from 'vitest';
import { sampleSchedule, type ClipTiming, type ScheduleSample } from '../../src/engine/schedule';
import { mulberry32, uniform, integer } from './helpers/random';

const clip = (start: number, duration: number, reverse = false): ClipTiming => ({ start, duration, reverse });

function at(clips: readonly ClipTiming[], t: number, cursor = { index: 0 }): ScheduleSample {
  const out = { clip: -1, local: -1 };
  expect(sampleSchedule(clips, t, cursor, out)).toBe(true);
  return out;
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

  it('holds the first clip at local 0 before it starts', () => {
    expect(at(clips, 0)).toEqual({ clip: 0, local: 0 });
    expect(at(clips, -10)).toEqual({ clip: 0, local: 0 });
    // A Reverse first clip starts at its end, so it holds local 1.
    expect(at([clip(1, 2, true)], 0)).toEqual({ clip: 0, local: 1 });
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
    const out = { clip: 7, local: 0.5 };
    expect(sampleSchedule([], 1, { index: 0 }, out)).toBe(false);
    expect(out).toEqual({ clip: 7, local: 0.5 });
  });

  it('copes with a cursor left past the end of a shorter list', () => {
    expect(at(clips, 2, { index: 99 })).toEqual({ clip: 0, local: 0.5 });
  });
});

/** Oracle: linear scan for the last clip starting at or before t, else the first. */
function bruteForce(list: readonly ClipTiming[], t: number): ScheduleSample {
  let i = 0;
  for (let k = 0; k < list.length; k++) if (list[k]!.start <= t) i = k;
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
          const cached = at(list, t, cursor);
          expect(cached).toEqual(at(list, t, { index: 0 }));
          expect(cached.clip).toBe(bruteForce(list, t).clip);
          expect(cached.local).toBeCloseTo(bruteForce(list, t).local, 12);
          expect(cursor.index).toBe(cached.clip);
        }
      }
    });
  }
});
