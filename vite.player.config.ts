// The player's own build (issue 23): one ES module, dist/player/sway-player.js, with three inside.
// `npm run build` runs it after the app's build, into the same dist/.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

export default defineConfig({
  publicDir: false,
  build: {
    outDir: 'dist/player',
    emptyOutDir: true,
    copyPublicDir: false,
    minify: true,
    sourcemap: !!process.env.SWAY_PLAYER_SOURCEMAP,
    lib: {
      entry: fileURLToPath(new URL('./src/player/index.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'sway-player.js',
    },
    // Vite keeps a library's whitespace in the es format; the player is a script to ship, so minify it all.
    rollupOptions: { output: { codeSplitting: false, minify: true } },
  },
});
