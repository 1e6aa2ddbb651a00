// The build gives react-three-fiber a `three` of the classes Sway uses (vite.config.ts, fiberThree),
// while the dev server gives it the whole namespace: a JSX element or a class fiber reads that the
// module lacks would break only the built app. This holds the module complete.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import * as fiberThree from '../../src/ui/viewport/three-for-fiber';

const pascal = (name: string) => name[0]!.toUpperCase() + name.slice(1);

function sourceFiles(folder: string): string[] {
  return readdirSync(folder, { withFileTypes: true }).flatMap((entry) => {
    const path = join(folder, entry.name);
    return entry.isDirectory() ? sourceFiles(path) : path.endsWith('.tsx') ? [path] : [];
  });
}

describe('three-for-fiber', () => {
  it('has the class of every lowercase three element Sway’s JSX names', () => {
    // The scene graph's components live in ui/viewport (elsewhere <line> and <path> are SVG's).
    const elements = new Set<string>();
    for (const file of sourceFiles('src/ui/viewport')) {
      for (const match of readFileSync(file, 'utf8').matchAll(/<([a-z][A-Za-z0-9]*)[\s/>]/g)) {
        const name = pascal(match[1]!);
        if (name !== 'Primitive' && typeof (THREE as Record<string, unknown>)[name] === 'function') elements.add(name);
      }
    }
    expect(elements.size).toBeGreaterThan(0);
    for (const name of elements) expect(fiberThree, `<${name[0]!.toLowerCase()}${name.slice(1)}>`).toHaveProperty(name);
  });

  it('has every class and constant fiber itself reads from three', () => {
    const dist = 'node_modules/@react-three/fiber/dist';
    const read = new Set<string>();
    for (const file of readdirSync(dist).filter((name) => name.endsWith('.esm.js'))) {
      for (const match of readFileSync(join(dist, file), 'utf8').matchAll(/\bTHREE\.([A-Z][A-Za-z0-9]*)/g)) read.add(match[1]!);
    }
    expect(read.size).toBeGreaterThan(10);
    for (const name of read) expect(fiberThree, `THREE.${name}`).toHaveProperty(name);
  });
});
