// `npm run bench:load`: the transfer size of each scene (JS, gzipped) and the time to its first
// rendered frame in headless Chromium (software WebGL here, so times are only comparable within a
// run). Builds into a temporary folder (never dist/, which others may be testing), serves it with a
// tiny static server, opens every registered scene cold (a fresh browser context each time) and
// records the JS it fetched and when <html data-qlab-ready> appeared.
//
//   node scripts/measure-load.mjs [--dist <built folder>] [--runs 3] [--budget 250]
//
// Exit code 1 when the first load of the first scene (shell + scene, JS gzipped) exceeds the budget.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';
import { serveStatic } from './static-server.mjs';

const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && args[i + 1] ? args[i + 1] : fallback;
};
const runs = Math.max(1, Number(opt('runs', 3)));
const budgetKb = Number(opt('budget', 250));

const exe = chromiumPath();
if (!exe) {
  console.error(
    'No Chromium found: install one with `sudo apt-get install -y chromium` (or set CHROMIUM_PATH).',
  );
  process.exit(1);
}

let dist = opt('dist', '');
let tmp = '';
if (!dist) {
  tmp = mkdtempSync(join(tmpdir(), 'qlab-measure-'));
  dist = tmp;
  const r = spawnSync('npx', ['vite', 'build', '--outDir', dist, '--emptyOutDir', '--logLevel', 'warn'], {
    stdio: 'inherit',
  });
  if (r.status !== 0) process.exit(r.status ?? 1);
}

const gzCache = new Map();
/** gzip -9 size of a built file, in bytes. */
function gzSize(rel) {
  if (!gzCache.has(rel)) gzCache.set(rel, gzipSync(readFileSync(join(dist, rel)), { level: 9 }).length);
  return gzCache.get(rel);
}

const { server, base } = await serveStatic(dist);

const browser = await chromium.launch({ executablePath: exe, args: CHROMIUM_ARGS });

/** Opens a scene cold; returns the JS files it fetched and the time to its first frame. */
async function measure(sceneId) {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 720 },
    serviceWorkers: 'block',
  });
  const page = await context.newPage();
  const js = new Set();
  page.on('request', (r) => {
    const u = new URL(r.url());
    if (u.origin === new URL(base).origin && u.pathname.endsWith('.js')) js.add(u.pathname.slice(1));
  });
  await page.goto(`${base}?scene=${sceneId}&lang=en`);
  await page.waitForFunction((id) => document.documentElement.dataset.qlabReady === id, sceneId, {
    timeout: 60_000,
  });
  // The shell marks `qlab-ready:<id>` when the scene's first frame is drawn and its formulas typeset.
  const firstFrameMs = await page.evaluate(
    (id) => performance.getEntriesByName(`qlab-ready:${id}`)[0]?.startTime,
    sceneId,
  );
  const ids =
    sceneId === ''
      ? []
      : await page.locator('.scene-menu a[data-scene]').evaluateAll((as) => as.map((a) => a.dataset.scene));
  await context.close();
  return { js: [...js].sort(), firstFrameMs, ids };
}

try {
  const probe = await measure('algebra');
  const ids = probe.ids;
  const results = [];
  for (const id of ids) {
    const times = [];
    let files = [];
    for (let i = 0; i < runs; i++) {
      const m = await measure(id);
      times.push(m.firstFrameMs);
      files = m.js;
    }
    times.sort((a, b) => a - b);
    results.push({ id, files, medianMs: times[Math.floor(times.length / 2)], times });
  }
  // What every scene loads is the shell; the rest of a scene's files is its own.
  const shared = results.reduce((acc, r) => acc.filter((f) => r.files.includes(f)), results[0].files);
  const kb = (bytes) => (bytes / 1000).toFixed(1);
  const sum = (list) => list.reduce((s, f) => s + gzSize(f), 0);
  console.log(`\nShell (JS every scene loads): ${kb(sum(shared))} kB gzipped in ${shared.length} file(s)`);
  for (const f of shared) console.log(`  ${f.padEnd(44)} ${kb(gzSize(f)).padStart(7)} kB`);
  console.log(
    `\n| scene | first load, JS gz (kB) | scene's own chunks gz (kB) | time to first frame, median of ${runs} (ms) |`,
  );
  console.log('|---|---:|---:|---:|');
  for (const r of results) {
    const own = r.files.filter((f) => !shared.includes(f));
    console.log(`| ${r.id} | ${kb(sum(r.files))} | ${kb(sum(own))} | ${Math.round(r.medianMs)} |`);
  }
  const first = results[0];
  const firstKb = sum(first.files) / 1000;
  const ok = firstKb <= budgetKb;
  console.log(
    `\nFirst load (${first.id}): ${firstKb.toFixed(1)} kB of JS gzipped; budget ${budgetKb} kB: ${ok ? 'within' : 'OVER'}.`,
  );
  console.log(
    'Times are from headless Chromium with software WebGL (SwiftShader); compare them within one run only.',
  );
  process.exitCode = ok ? 0 : 1;
} finally {
  await browser.close();
  server.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
}
