// The player's build entry must not drag the editor in (issue 23, DESIGN.md): walk the import
// graph of src/player/index.ts as the bundler would (relative imports followed, packages listed)
// and check that no React, React Flow or zustand, and no file of the editor's ui/ or store/, is reached.
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(__dirname, '../..');

function resolveLocal(from: string, specifier: string): string | null {
  // An asset import (`…png?inline`) is a leaf: the file itself, whatever its query.
  const base = resolve(dirname(from), specifier.replace(/\?.*$/, ''));
  for (const candidate of [base, `${base}.ts`, `${base}.tsx`, join(base, 'index.ts')]) {
    if (existsSync(candidate) && /\.(ts|tsx|json|png)$/.test(candidate)) return candidate;
  }
  return null;
}

function importGraph(entry: string): { files: Set<string>; packages: Set<string> } {
  const files = new Set<string>();
  const packages = new Set<string>();
  const queue = [entry];
  while (queue.length) {
    const file = queue.pop()!;
    if (files.has(file)) continue;
    files.add(file);
    if (!/\.tsx?$/.test(file)) continue; // JSON and images import nothing
    // Type-only imports vanish from the bundle: preProcessFile lists them too, so drop `import type` lines first.
    const source = readFileSync(file, 'utf8').replace(/^\s*(import|export) type [^;]*;/gm, '');
    for (const { fileName } of ts.preProcessFile(source, true, true).importedFiles) {
      if (fileName.startsWith('.')) {
        const next = resolveLocal(file, fileName);
        if (!next) throw new Error(`${relative(ROOT, file)} imports ${fileName}, which does not resolve`);
        queue.push(next);
      } else {
        packages.add(fileName.startsWith('@') ? fileName.split('/').slice(0, 2).join('/') : fileName.split('/')[0]!);
      }
    }
  }
  return { files, packages };
}

describe('the player entry (src/player/index.ts)', () => {
  const { files, packages } = importGraph(join(ROOT, 'src/player/index.ts'));

  it('imports no React, React Flow, react-three-fiber or zustand', () => {
    for (const forbidden of ['react', 'react-dom', '@xyflow/react', '@react-three/fiber', 'zustand']) expect(packages).not.toContain(forbidden);
    expect(packages).toContain('three');
  });

  it('reaches none of the editor (src/ui, src/store), only the engine, io, render and player', () => {
    const reached = [...files].map((f) => relative(ROOT, f));
    expect(reached.filter((f) => /^src\/(ui|store)\//.test(f))).toEqual([]);
    expect(reached).toContain('src/render/scene-renderer.ts');
    expect(reached).toContain('src/io/restore.ts');
  });

  it('would notice an editor import (the walk follows re-exports and dynamic imports)', () => {
    const editor = importGraph(join(ROOT, 'src/ui/export/ExportMenu.tsx'));
    expect(editor.packages).toContain('react');
  });
});
