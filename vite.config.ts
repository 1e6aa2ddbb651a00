import { defineConfig } from 'vitest/config';
import type { Plugin } from 'vite';
import react from '@vitejs/plugin-react';
import { fileURLToPath } from 'node:url';

const here = (file: string) => fileURLToPath(new URL(file, import.meta.url));

// r3f 9 constructs THREE.Clock, deprecated since three r183 (a warning at every load): give it a
// clock on THREE.Timer instead (src/ui/viewport/timer-clock.ts). Both in the build and in dev's
// pre-bundled dependencies.
const R3F_CLOCK = 'new THREE.Clock()';
const timerClock = {
  name: 'sway-r3f-timer-clock',
  transform(code: string, id: string) {
    if (!id.includes('@react-three') || !code.includes(R3F_CLOCK)) return null;
    const clock = JSON.stringify(here('./src/ui/viewport/timer-clock.ts'));
    return { code: `import { TimerClock as __SwayTimerClock } from ${clock};\n${code.replaceAll(R3F_CLOCK, 'new __SwayTimerClock()')}`, map: null };
  },
};

/**
 * The built page's Content-Security-Policy: only its own scripts (no inline script, no eval);
 * models, textures and share-link data come as blob: and data: URLs. Only for the build: the dev
 * server injects an inline script for React's fast refresh.
 */
const contentSecurityPolicy: Plugin = {
  name: 'sway-content-security-policy',
  apply: 'build',
  transformIndexHtml: () => [
    {
      tag: 'meta',
      attrs: {
        'http-equiv': 'Content-Security-Policy',
        content: "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self' data: blob:; worker-src 'self' blob:; object-src 'none'; base-uri 'self'; form-action 'none'",
      },
      injectTo: 'head-prepend',
    },
  ],
};

export default defineConfig({
  plugins: [react(), timerClock, contentSecurityPolicy],
  optimizeDeps: { rolldownOptions: { plugins: [timerClock] } },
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
