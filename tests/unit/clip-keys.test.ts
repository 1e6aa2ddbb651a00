// Clips edited from the keyboard (issue 24, store/clip-keys.ts): the mouse's rules, one document each.
import { describe, expect, it } from 'vitest';
import { clipKeyEdit } from '../../src/store/clip-keys';
import { findClip } from '../../src/store/edits';
import { linearClip, object, rawScene, restore, track } from './helpers/scene';

const doc = () => restore(rawScene({
  settings: { fps: 30, duration: 4 },
  objects: [object('ball', 'ball')],
  tracks: [track('t', 'scale', 'ball', [linearClip('a', 0, 1, {}), linearClip('b', 1.5, 1, {})])],
}));
const span = (d: ReturnType<typeof doc>, id: string) => {
  const { clip } = findClip(d, id)!;
  return [+clip.start.toFixed(6), +(clip.start + clip.duration).toFixed(6)];
};
const none = { shift: false, alt: false };

describe('clip keys', () => {
  it('← / → move a clip by a frame, Shift by a second, and say where it went', () => {
    const right = clipKeyEdit(doc(), 'b', 'ArrowRight', none, 'Scale »')!;
    expect(span(right.doc, 'b')).toEqual([+(1.5 + 1 / 30).toFixed(6), +(2.5 + 1 / 30).toFixed(6)]);
    expect(right.message).toBe('Scale » moved to 1.53 s.');
    const second = clipKeyEdit(doc(), 'b', 'ArrowRight', { shift: true, alt: false }, 'Scale »')!;
    expect(span(second.doc, 'b')).toEqual([2.5, 3.5]);
    expect(second.label).toBe('move clip');
  });

  it('refuses to overlap a neighbour or start before 0, leaving the document as it was', () => {
    const base = doc();
    const into = clipKeyEdit(base, 'b', 'ArrowLeft', { shift: true, alt: false }, 'Scale »')!;
    expect(into.doc).toBe(base);
    expect(into.message).toMatch(/can’t overlap/);
    const before = clipKeyEdit(base, 'a', 'ArrowLeft', none, 'Scale »')!;
    expect(before.doc).toBe(base);
    expect(before.message).toBe('Scale » already starts at 0 s.');
  });

  it('Alt trims the start by a frame, Alt + Shift the end, keeping a frame and the neighbours', () => {
    const start = clipKeyEdit(doc(), 'b', 'ArrowLeft', { shift: false, alt: true }, 'Scale »')!;
    expect(span(start.doc, 'b')).toEqual([+(1.5 - 1 / 30).toFixed(6), 2.5]);
    expect(start.message).toBe('Scale » starts at 1.47 s.');
    const end = clipKeyEdit(doc(), 'a', 'ArrowRight', { shift: true, alt: true }, 'Scale »')!;
    expect(span(end.doc, 'a')).toEqual([0, +(1 + 1 / 30).toFixed(6)]);
    expect(end.message).toBe('Scale » ends at 1.03 s.');
    expect(end.label).toBe('trim clip');
  });
});
