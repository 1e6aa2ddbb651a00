import { describe, expect, it } from 'vitest';
import { sceneFileName } from '../../src/io/files';
import { loadDemoScene } from '../../src/io/demo';

describe('scene files', () => {
  it('are named <scene name>.sway.json, less what file systems refuse', () => {
    const demo = loadDemoScene();
    expect(sceneFileName(demo)).toBe('Bouncing ball (paper Figure 2 e–h).sway.json');
    expect(sceneFileName({ ...demo, name: 'a/b: c?*' })).toBe('a b c.sway.json');
    expect(sceneFileName({ ...demo, name: ' .. ' })).toBe('Untitled.sway.json');
  });
});
