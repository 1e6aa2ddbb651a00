import { defineConfig } from 'vitest/config';
import react from '@vitejs/plugin-react';
import { fileURLToPath } from 'node:url';

const here = (file: string) => fileURLToPath(new URL(file, import.meta.url));

export default defineConfig({
  plugins: [react()],
  base: './',
  build: {
    // three.js alone is ~600 kB minified; the app is one page, so one chunk is fine.
    chunkSizeWarningLimit: 1600,
    rollupOptions: {
      input: {
        app: here('./index.html'),
        // Test harness: renders a known lattice with the real shader chunk and compares with the CPU FFD.
        ffdCheck: here('./tests/harness/ffd-check.html'),
      },
    },
  },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
