/// <reference types="vitest/config" />
import { defineConfig, mergeConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

// One config for the dev server, the build and Vitest (unit and property tests; `npm run bench`).
// `shared` is everything but the PWA: vite.offline.config.ts builds on it (the single file runs from
// file://, where no service worker can run).
export const shared = defineConfig({
  base: './',
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
  build: {
    target: 'es2022',
    sourcemap: false,
    chunkSizeWarningLimit: 800,
  },
  test: {
    include: ['tests/**/*.test.ts'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
    environment: 'node',
    benchmark: { include: ['bench/**/*.bench.ts'] },
  },
});

// The hosted build is a PWA: a web app manifest with icons, and a generated service worker
// (sw.js) that precaches every scene's chunks, the CSS, the KaTeX fonts in their woff2 form (the only
// form a browser that runs the lab asks for), index.html and embedding.html, so a lab opened once
// works with no network. src/app/pwa.ts registers it (not on file://, not in embeds).
//
// Updates: a new worker installs in the background and WAITS (no skipWaiting): it takes over when
// the lab is next opened, never in the middle of a lecture, and the page is never reloaded for it
// nor asked to. clientsClaim only matters at the very first install (the page that installed it is
// served from the cache from then on). A waiting worker must not take over a running page: the old
// page's lazy scene chunks would be gone from the cache.
const pwa = VitePWA({
  injectRegister: false,
  manifestFilename: 'manifest.webmanifest',
  // The icons and favicon are in the precache through globPatterns: not listed a second time.
  includeManifestIcons: false,
  manifest: {
    id: './',
    name: 'Quaternion Lab',
    short_name: 'Quaternions',
    description:
      'An interactive visualiser for the lecture “Quaternions and Rigid Movements in 3D”: quaternion algebra, reflections, Euler angles and gimbal lock, the double cover, SLERP and the stereographic view of S³.',
    lang: 'en',
    start_url: './',
    scope: './',
    display: 'standalone',
    background_color: '#15171b',
    theme_color: '#15171b',
    icons: [
      { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png', purpose: 'any' },
      { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any' },
      { src: 'icons/maskable-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
    ],
  },
  workbox: {
    globPatterns: ['**/*.{js,css,html,woff2,svg,png}'],
    // The kit's demo pages are for authors, not for the lecture room.
    globIgnores: ['embed-example.*'],
    // Workbox silently leaves out files over its 2 MiB default; the shell chunk is 0.65 MiB today.
    maximumFileSizeToCacheInBytes: 5 * 1024 * 1024,
    skipWaiting: false,
    clientsClaim: true,
    cleanupOutdatedCaches: true,
    navigateFallback: 'index.html',
    // Only the lab's own address (the folder or index.html, any query) is answered with index.html:
    // another page hosted beside the lab (a reveal.js deck, the embed example) is left to the network.
    navigateFallbackAllowlist: [/^[^?]*\/(index\.html)?(\?.*)?$/],
    // embed.js, reveal-qlab.js and embed.d.ts are built after `vite build` (scripts/build-kit.mjs),
    // so they are not in the precache list: cached when first used, refreshed in the background.
    runtimeCaching: [
      {
        urlPattern: ({ url, sameOrigin }) =>
          sameOrigin && /\/(embed|reveal-qlab)\.js$|\/embed\.d\.ts$/.test(url.pathname),
        handler: 'StaleWhileRevalidate',
        options: { cacheName: 'qlab-kit' },
      },
    ],
  },
});

export default mergeConfig(shared, defineConfig({ plugins: [pwa] }));
