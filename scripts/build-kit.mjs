// Builds what authors put beside the app: `embed.js` (src/embed/kit.ts, with its types as
// `embed.d.ts`) and the reveal.js plugin `reveal-qlab.js` (src/embed/reveal.ts), each one
// self-contained IIFE in the app's build folder. `npm run build` runs it after `vite build`.
//
//   node scripts/build-kit.mjs [--outDir dist]
import { mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';
import ts from 'typescript';

const args = process.argv.slice(2);
const i = args.indexOf('--outDir');
const outDir = resolve(i >= 0 && args[i + 1] ? args[i + 1] : 'dist');
const KIT_BUDGET_BYTES = 5 * 1024;

const entries = [
  { entry: 'src/embed/kit.ts', file: 'embed.js', name: 'QuaternionLabKit' },
  { entry: 'src/embed/reveal.ts', file: 'reveal-qlab.js', name: 'RevealQlabModule' },
];
for (const e of entries) {
  await build({
    configFile: false,
    logLevel: 'warn',
    build: {
      target: 'es2020',
      outDir,
      emptyOutDir: false,
      minify: true,
      copyPublicDir: false,
      lib: { entry: resolve(e.entry), formats: ['iife'], name: e.name, fileName: () => e.file },
    },
  });
}

// embed.d.ts: the declarations of kit.ts, emitted by the TypeScript compiler.
const tmp = mkdtempSync(join(tmpdir(), 'qlab-kit-'));
const program = ts.createProgram([resolve('src/embed/kit.ts')], {
  declaration: true,
  emitDeclarationOnly: true,
  outDir: tmp,
  target: ts.ScriptTarget.ES2020,
  module: ts.ModuleKind.ESNext,
  moduleResolution: ts.ModuleResolutionKind.Bundler,
  lib: ['lib.es2020.d.ts', 'lib.dom.d.ts'],
  strict: true,
  skipLibCheck: true,
});
const emitted = program.emit();
if (emitted.emitSkipped) {
  console.error('build-kit: could not emit embed.d.ts');
  process.exit(1);
}
const dts = readFileSync(join(tmp, 'kit.d.ts'), 'utf8');
writeFileSync(
  join(outDir, 'embed.d.ts'),
  `// Types of embed.js (Quaternion Lab's embed kit): window.QuaternionLab.\n${dts}`,
);
rmSync(tmp, { recursive: true, force: true });

for (const e of entries) {
  const body = readFileSync(join(outDir, e.file));
  const gz = gzipSync(body, { level: 9 }).length;
  console.log(`${e.file}: ${statSync(join(outDir, e.file)).size} bytes, ${gz} gzipped`);
  if (e.file === 'embed.js' && gz > KIT_BUDGET_BYTES) {
    console.error(`embed.js is ${gz} bytes gzipped, over its ${KIT_BUDGET_BYTES}-byte budget`);
    process.exit(1);
  }
}
