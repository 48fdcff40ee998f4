import { resolve } from 'node:path';
import { defineConfig } from 'vite';

// Builds the frame benchmark's reference page (bench/frames/reference.html) on its own.
export default defineConfig({
  root: resolve(import.meta.dirname),
  base: './',
  logLevel: 'warn',
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 2000,
    rollupOptions: { input: resolve(import.meta.dirname, 'reference.html') },
  },
});
