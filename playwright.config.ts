import { defineConfig } from '@playwright/test';
import { chromiumPath, CHROMIUM_ARGS } from './scripts/chromium.mjs';

// Browser tests run against the built page (`vite preview` on port 4173), in Debian's Chromium on
// SwiftShader (software WebGL). See ../shared/browser-testing.md for the flags.
// QLAB_PORT and QLAB_DIST let several builds be tested side by side (each its own port and folder).
const port = Number(process.env.QLAB_PORT ?? 4173);
const dist = process.env.QLAB_DIST ?? 'dist';

export default defineConfig({
  testDir: 'tests/e2e',
  workers: 1,
  timeout: 60_000,
  expect: { timeout: 10_000 },
  reporter: [['list']],
  outputDir: `test-results/${port}`,
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    viewport: { width: 1280, height: 720 },
    // The built site is a PWA: no test but pwa.spec.ts needs its service worker, and each fresh
    // context would otherwise download the whole precache in the background.
    serviceWorkers: 'block',
    launchOptions: { executablePath: chromiumPath() ?? undefined, args: CHROMIUM_ARGS },
  },
  webServer: {
    command: `npx vite preview --host 127.0.0.1 --port ${port} --strictPort --bypass-lock --outDir ${dist}`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
