import { defineConfig } from 'vitest/config';
import type { Plugin } from 'vite';
import react from '@vitejs/plugin-react';
import { createHash } from 'node:crypto';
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

// react-three-fiber's Canvas extends its JSX catalogue with the whole `three` namespace, so no class
// of three could be left out of the page's first load. In the build, fiber's `three` is a module of
// the classes Sway uses (src/ui/viewport/three-for-fiber.ts); the dev server keeps the whole one.
const fiberThree: Plugin = {
  name: 'sway-fiber-three',
  apply: 'build',
  enforce: 'pre',
  resolveId(source, importer) {
    if (source === 'three' && importer?.includes('/node_modules/@react-three/fiber/')) return here('./src/ui/viewport/three-for-fiber.ts');
    return null;
  },
};

/**
 * The page's Content-Security-Policy: only its own scripts (no inline script, no eval); models,
 * textures and share-link data come as blob: and data: URLs. The build carries it as a <meta>; the
 * dev server sends it as a header, with the one exception it needs (devPolicy).
 */
const POLICY: Record<string, string[]> = {
  'default-src': ["'self'"],
  'script-src': ["'self'"],
  'style-src': ["'self'", "'unsafe-inline'"],
  'img-src': ["'self'", 'data:', 'blob:'],
  'connect-src': ["'self'", 'data:', 'blob:'],
  'worker-src': ["'self'", 'blob:'],
  'object-src': ["'none'"],
  'base-uri': ["'self'"],
  'form-action': ["'none'"],
};

const policyText = (policy: Record<string, string[]>) => Object.entries(policy).map((directive) => directive.flat().join(' ')).join('; ');

/**
 * The dev server's policy: React fast refresh's preamble is an inline <script> the dev server
 * adds to the page, allowed by its hash (not by 'unsafe-inline', so no other inline script runs).
 * HMR's websocket is same-origin, which connect-src 'self' already allows.
 */
function devPolicy(base: string): string {
  const preamble = createHash('sha256').update(react.preambleCode.replace('__BASE__', base)).digest('base64');
  return policyText({ ...POLICY, 'script-src': [...POLICY['script-src']!, `'sha256-${preamble}'`] });
}

const contentSecurityPolicy: Plugin = {
  name: 'sway-content-security-policy',
  transformIndexHtml(_html, context) {
    if (context.server) return;
    return [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: policyText(POLICY) }, injectTo: 'head-prepend' }];
  },
  configureServer(server) {
    const policy = devPolicy(server.config.base);
    server.middlewares.use((request, response, next) => {
      // Pages only, as the build's <meta> (a worker's own script would otherwise bring it a policy).
      const path = new URL(request.url ?? '/', 'http://dev').pathname;
      if (path.endsWith('/') || path.endsWith('.html')) response.setHeader('Content-Security-Policy', policy);
      next();
    });
  },
};

export default defineConfig({
  plugins: [react(), timerClock, fiberThree, contentSecurityPolicy],
  optimizeDeps: { rolldownOptions: { plugins: [timerClock] } },
  base: './',
  build: {
    // three.js alone is ~600 kB minified; the app is one page, so one chunk is fine.
    chunkSizeWarningLimit: 1600,
    rollupOptions: {
      input: {
        app: here('./index.html'),
        // A shared link played full-window, without the editor (issue 23).
        player: here('./player.html'),
        // Test harness: renders a known lattice with the real shader chunk and compares with the CPU FFD.
        ffdCheck: here('./tests/harness/ffd-check.html'),
        // Test harness: the panels' error boundary around a panel that breaks.
        panelBoundary: here('./tests/harness/panel-boundary.html'),
        // Test harness: reads exported videos (mediabunny) and GLBs (GLTFLoader) back in the browser.
        exportCheck: here('./tests/harness/export-check.html'),
      },
    },
  },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
