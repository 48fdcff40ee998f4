/// <reference types="vitest/config" />
import { readFileSync } from 'node:fs';
import { defineConfig, mergeConfig, type Plugin } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { shared as base } from './vite.config';

// `npm run build:offline`: the whole lab as ONE self-contained file, dist-offline/quaternion-lab.html,
// that runs from file:// with no network (a USB stick, the classroom PC, a Moodle file resource).
// Every chunk is inlined (no code splitting), the CSS too, and the KaTeX fonts as data: URLs (only
// their woff2 form: every browser that runs the lab reads it, and the woff/ttf copies would triple
// the file). The page's Content-Security-Policy allows its own inline code, and nothing else.

/** KaTeX's @font-face rules list woff2, woff and ttf: keep the woff2 source only. */
function woff2Only(): Plugin {
  return {
    name: 'qlab:katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return null;
      return code
        .replace(/,\s*url\([^)]*\.woff\)\s*format\(["']woff["']\)/g, '')
        .replace(/,\s*url\([^)]*\.ttf\)\s*format\(["']truetype["']\)/g, '');
    },
  };
}

/** The offline page's head: an inline CSP for inline code, and the favicon as a data: URL. */
function offlineHead(): Plugin {
  return {
    name: 'qlab:offline-head',
    transformIndexHtml(html) {
      const icon = readFileSync(new URL('./public/favicon.svg', import.meta.url));
      return html
        .replace(/script-src 'self'/, "script-src 'unsafe-inline'")
        .replace(/default-src 'self'/, "default-src 'none'")
        .replace(/connect-src 'self'/, "connect-src 'none'")
        .replace(/frame-src 'self'/, "frame-src 'none'")
        .replace(/img-src 'self'/, 'img-src')
        .replace(/font-src 'self'/, 'font-src')
        .replace(/style-src 'self'/, 'style-src')
        .replace('href="./favicon.svg"', `href="data:image/svg+xml;base64,${icon.toString('base64')}"`);
    },
    writeBundle(options, bundle) {
      for (const [name, file] of Object.entries(bundle)) {
        if (!name.endsWith('.html') || file.type !== 'asset') continue;
        const bytes =
          typeof file.source === 'string' ? Buffer.byteLength(file.source) : file.source.byteLength;
        console.log(`offline file: ${options.dir}/${name}, ${(bytes / 1024 / 1024).toFixed(2)} MiB`);
      }
    },
  };
}

export default mergeConfig(
  base,
  defineConfig({
    plugins: [
      woff2Only(),
      offlineHead(),
      viteSingleFile({ removeViteModuleLoader: true, outputFileName: 'quaternion-lab.html' }),
    ],
    build: { outDir: 'dist-offline', emptyOutDir: true, copyPublicDir: false, modulePreload: false },
  }),
);
