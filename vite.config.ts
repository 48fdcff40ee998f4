/// <reference types="vitest/config" />
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defineConfig, mergeConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

// KaTeX as the lab uses it, built from the package's own source (node_modules/katex/src, the same
// version as its dist/): `import katex from 'katex'` gets renderToString alone (no DOM renderer, no
// __parse and the like), the TeX functions that the derivations use (KATEX_UNUSED lists the ones left
// out: no derivation writes \href, \verb, \includegraphics, a commutative diagram…, and trust stays
// off besides), and the font metrics of the fonts they use. About 12 kB gzipped off the first load.
// Tests, the build and the offline file all get this KaTeX (the unit tests typeset every step of
// every scene with throwOnError): a template that needs a function or a font left out fails there
// with "Undefined control sequence" or "Font metrics not found"; take it out of KATEX_UNUSED, or add
// the font to KATEX_FONTS.
const KATEX_SRC = fileURLToPath(new URL('./node_modules/katex/src/', import.meta.url));
const KATEX_FUNCTIONS = [
  'accent',
  'accentunder',
  'arrow',
  'pmb',
  '../environments/cd',
  'char',
  'color',
  'cr',
  'def',
  'delimsizing',
  'enclose',
  'environment',
  'font',
  'genfrac',
  'horizBrace',
  'href',
  'hbox',
  'html',
  'htmlmathml',
  'includegraphics',
  'kern',
  'lap',
  'math',
  'mathchoice',
  'mclass',
  'op',
  'operatorname',
  'ordgroup',
  'overline',
  'phantom',
  'raisebox',
  'reflectbox',
  'relax',
  'rule',
  'sizing',
  'smash',
  'sqrt',
  'styling',
  'supsub',
  'symbolsOp',
  'symbolsOrd',
  'symbolsSpacing',
  'tag',
  'text',
  'underline',
  'vcenter',
  'verb',
];
const KATEX_UNUSED = [
  '../environments/cd',
  'accentunder',
  'arrow',
  'def',
  'hbox',
  'href',
  'html',
  'includegraphics',
  'mathchoice',
  'phantom',
  'pmb',
  'raisebox',
  'reflectbox',
  'rule',
  'sizing',
  'smash',
  'tag',
  'underline',
  'vcenter',
  'verb',
];
const KATEX_FONTS = [
  'AMS-Regular',
  'Main-Bold',
  'Main-Regular',
  'Math-Italic',
  'SansSerif-Regular',
  'Size1-Regular',
  'Size2-Regular',
  'Size3-Regular',
  'Size4-Regular',
];

function katexLite(): Plugin {
  // A path of its own beside KaTeX's sources (no such file: `load` makes it), so the chunk is "katex".
  const ENTRY = fileURLToPath(new URL('./node_modules/katex/katex.lite.js', import.meta.url));
  const FUNCTIONS = '\0qlab:katex-functions';
  const METRICS = '\0qlab:katex-metrics';
  const src = (file: string): string => JSON.stringify(KATEX_SRC + file);
  return {
    name: 'qlab:katex-lite',
    enforce: 'pre',
    resolveId(id, importer) {
      // `katex`, and the entry's own address when the dev server is asked for it.
      if (id === 'katex' || id.endsWith('/katex/katex.lite.js')) return ENTRY;
      if (!importer?.startsWith(KATEX_SRC)) return null;
      if (id === './functions') return FUNCTIONS;
      if (id === './fontMetricsData') return METRICS;
      return null;
    },
    async load(id) {
      if (id === ENTRY)
        // KaTeX's own renderToString and renderError (katex.ts), without the rest of its entry.
        return `import ParseError from ${src('ParseError.ts')};
import Settings from ${src('Settings.ts')};
import { buildTree } from ${src('buildTree.ts')};
import parseTree from ${src('parseTree.ts')};
import { makeSpan } from ${src('buildCommon.ts')};
import { SymbolNode } from ${src('domTree.ts')};
export function renderToString(expression, options) {
  const settings = new Settings(options);
  try {
    return buildTree(parseTree(expression, settings), expression, settings).toMarkup();
  } catch (error) {
    if (settings.throwOnError || !(error instanceof ParseError)) throw error;
    const node = makeSpan(['katex-error'], [new SymbolNode(expression)]);
    node.setAttribute('title', error.toString());
    node.setAttribute('style', 'color:' + settings.errorColor);
    return node.toMarkup();
  }
}
export { ParseError };
export default { renderToString, ParseError };`;
      if (id === FUNCTIONS)
        return [
          `import { _functions } from ${src('defineFunction.ts')};`,
          ...KATEX_FUNCTIONS.filter((f) => !KATEX_UNUSED.includes(f)).map(
            (f) => `import ${src(`functions/${f}.ts`)};`,
          ),
          'export default _functions;',
        ].join('\n');
      // KaTeX's two CommonJS files (its own build evaluates them), as ES modules for the dev server too.
      const file = id.split('?')[0];
      if (file === `${KATEX_SRC}unicodeAccents.js` || file === `${KATEX_SRC}unicodeSymbols.js`)
        return readFileSync(file, 'utf8')
          .replace(
            "const accents = require('./unicodeAccents');",
            "import accents from './unicodeAccents.js';",
          )
          .replace(/module\.exports\s*=/, 'export default');
      if (id === METRICS) {
        const all = (await import(KATEX_SRC + 'fontMetricsData.js')).default as Record<string, unknown>;
        const kept = Object.fromEntries(KATEX_FONTS.map((f) => [f, all[f]]));
        return `export default ${JSON.stringify(kept)};`;
      }
      return null;
    },
  };
}

// One config for the dev server, the build and Vitest (unit and property tests; `npm run bench`).
// `shared` is everything but the PWA: vite.offline.config.ts builds on it (the single file runs from
// file://, where no service worker can run).
export const shared = defineConfig({
  base: './',
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
  plugins: [katexLite()],
  // The dev server takes KaTeX from katexLite too, not from a pre-bundled dist/.
  optimizeDeps: { exclude: ['katex'] },
  build: {
    target: 'es2022',
    sourcemap: false,
    chunkSizeWarningLimit: 800,
    modulePreload: { polyfill: false },
  },
  test: {
    include: ['tests/**/*.test.ts'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
    environment: 'node',
    benchmark: { include: ['bench/**/*.bench.ts'] },
    // KaTeX's TypeScript source (katexLite) is transformed like ours, not loaded by Node as is.
    server: { deps: { inline: [/node_modules\/katex\//] } },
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
