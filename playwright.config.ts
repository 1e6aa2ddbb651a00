import { defineConfig } from '@playwright/test';

// Debian's Chromium, never a downloaded browser; WebGL2 through SwiftShader (see shared/DESIGN.md).
// The page is composited in software, as Chromium does on a machine without a GPU: composited
// through SwiftShader's GL instead, every frame of the page waited 50-300 ms on these two cores
// (a curve drag's frame came 90 ms after the pointer; 6 ms composited in software).
const PORT = Number(process.env.SWAY_E2E_PORT ?? 4319);
// Which build to serve (two people testing at once can build to separate folders).
const DIST = process.env.SWAY_DIST ?? 'dist';
// Chromium's headless mode opens a window per browser context, and with it preloads the address
// bar's popup (a WebUI page in a renderer of its own): about a second of CPU per test, on two
// cores, spent beside the app. The three features below stop it. Chromium reads only the last
// --disable-features switch, so this one repeats the features Playwright disables itself
// (playwright-core's chromiumSwitches.ts, at the version package-lock.json pins).
const PLAYWRIGHT_DISABLED_FEATURES = [
  'AvoidUnnecessaryBeforeUnloadCheckSync', 'DestroyProfileOnBrowserClose', 'HttpsUpgrades', 'HttpsFirstBalancedModeAutoEnable',
  'LensOverlay', 'MediaRouter', 'PaintHolding', 'SuppressFullscreenFromUnfocusedView', 'ThirdPartyStoragePartitioning',
  'AvoidCorsURLLoaderRestartOnRedirect', 'TcpPortRandomizationWin', 'OptimizationHints', 'NetworkTimeServiceQuerying',
  'AimEnabled', 'PreconnectToSearch', 'msForceBrowserSignIn', 'msEdgeUpdateLaunchServicesPreferredVersion',
];
const DISABLED_FEATURES = [...PLAYWRIGHT_DISABLED_FEATURES, 'PreloadTopChromeWebUI', 'WebUIOmniboxPopup', 'WebUIOmniboxAimPopup'];
// Specs whose tests are spread over both workers, each test on its own (the rest go a file per
// worker, in order).
const PAGE_SPECS = ['keep-work.spec.ts', 'model-edges.spec.ts', 'panel-boundary.spec.ts', 'layout.spec.ts', 'keyboard.spec.ts', 'accessibility.spec.ts', 'export.spec.ts', 'player.spec.ts'];

// The specs that measure answer times (a frame after a pointer event, Play within a second): they
// run last, alone on one worker, so nothing else competes for the two cores while they measure.
const TIMING_SPECS = ['open-file.spec.ts', 'scrub-figures.spec.ts', 'curve-drag-figures.spec.ts'];

export default defineConfig({
  testDir: 'tests/e2e',
  timeout: 60_000,
  expect: { timeout: 10_000 },
  // Two workers, one per core: the suite is bound by CPU (SwiftShader draws every frame on it),
  // so more would only slow each test down.
  workers: 2,
  projects: [
    { name: 'pages', testMatch: PAGE_SPECS, fullyParallel: true },
    { name: 'canvas', testIgnore: [...PAGE_SPECS, ...TIMING_SPECS] },
    { name: 'timing', testMatch: TIMING_SPECS, workers: 1, dependencies: ['pages', 'canvas'] },
  ],
  retries: 0,
  reporter: process.env.CI ? [['list']] : [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 1280, height: 900 },
    launchOptions: {
      executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
      args: [
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
        '--disable-quic',
        '--no-sandbox',
        '--disable-gpu-compositing',
        `--disable-features=${DISABLED_FEATURES.join(',')}`,
      ],
    },
  },
  webServer: {
    command: `npx vite preview --host 127.0.0.1 --port ${PORT} --strictPort --outDir ${DIST} --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: false,
    timeout: 60_000,
  },
});
