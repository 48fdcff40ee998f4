// The double-cover scene's allocation per animated frame, measured from outside with Chromium's
// sampling heap profiler (objects later collected by minor and major GC included), 1280x720, software
// WebGL. A quick measurement for the scene's own work (issue 16), not the frame benchmark:
//
//   node scripts/dc-alloc.mjs --dist dist-dc[,dist-other] [--seconds 4] [--warmup 3000] [--runs 2] [--top 12]
//
// Several builds (comma-separated) are measured in turn, run by run, so that they share the machine's
// conditions; on a loaded machine V8 optimises late, so warm up long enough before comparing.
//
// For each of the 720° loop and the belt trick it prints frames drawn, bytes allocated per frame,
// and the functions that allocated most (self size, by function and source position).
import { createServer } from 'node:http';
import { readFileSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';

const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && args[i + 1] ? args[i + 1] : fallback;
};
const dists = opt('dist', 'dist').split(',');
let dist = dists[0];
const warmupMs = Number(opt('warmup', 3000));
const seconds = Number(opt('seconds', 4));
const runs = Number(opt('runs', 2));
const top = Number(opt('top', 12));

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.woff2': 'font/woff2' };
const server = createServer((req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(
    /^(\.\.[/\\])+/,
    '',
  );
  const file = join(dist, path.endsWith('/') ? `${path}index.html` : path);
  try {
    const body = readFileSync(file);
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
    res.end(body);
  } catch {
    res.writeHead(404);
    res.end();
  }
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({ executablePath: chromiumPath() ?? undefined, args: CHROMIUM_ARGS });

/** Sums a sampling profile's self sizes by function. */
function tally(node, out) {
  const f = node.callFrame;
  const key = `${f.functionName || '(anonymous)'} ${f.url.split('/').pop()}:${f.lineNumber + 1}:${f.columnNumber + 1}`;
  out.set(key, (out.get(key) ?? 0) + node.selfSize);
  for (const c of node.children) tally(c, out);
  return out;
}

async function measure(label, query, start) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(`${base}?${query}`);
  await page.waitForFunction(() => document.documentElement.dataset.qlabReady === 'double-cover');
  await page.waitForTimeout(500);
  const cdp = await context.newCDPSession(page);
  await start(page);
  await page.waitForTimeout(warmupMs); // the first frames: shader compiles, first uploads, the JIT
  await cdp.send('HeapProfiler.collectGarbage');
  const f0 = await page.evaluate(() => window.__qlab.frames);
  await cdp.send('HeapProfiler.startSampling', {
    samplingInterval: 1024,
    includeObjectsCollectedByMajorGC: true,
    includeObjectsCollectedByMinorGC: true,
  });
  await page.waitForTimeout(seconds * 1000);
  const { profile } = await cdp.send('HeapProfiler.stopSampling');
  const f1 = await page.evaluate(() => window.__qlab.frames);
  const byFn = tally(profile.head, new Map());
  let total = 0;
  for (const v of byFn.values()) total += v;
  const frames = f1 - f0;
  const per = (v) => Math.round(v / Math.max(1, frames));
  // By chunk: the scene's own code (scene, s3-frame, the shared math/body chunk), three.js and the
  // shell (index), KaTeX (the derivation typeset again for live values), and the browser's own.
  const byChunk = new Map();
  for (const [k, v] of byFn) {
    const file = k.split(' ')[1] ?? '';
    const chunk = file.startsWith(':') ? '(native)' : file.split(/-|\.js/)[0];
    byChunk.set(chunk, (byChunk.get(chunk) ?? 0) + v);
  }
  console.log(
    `\n${label}: ${frames} frames in ${seconds} s, ${per(total)} bytes/frame, ${Math.round(total / seconds)} bytes/s`,
  );
  const chunks = [...byChunk].sort((a, b) => b[1] - a[1]).map(([c, v]) => `${c} ${per(v)}`);
  console.log(`  by chunk, bytes/frame: ${chunks.join(', ')}`);
  const rows = [...byFn.entries()].sort((a, b) => b[1] - a[1]).slice(0, top);
  for (const [k, v] of rows)
    console.log(`  ${String(Math.round(v / Math.max(1, frames))).padStart(7)}  ${k}`);
  await context.close();
  return total / Math.max(1, frames);
}

try {
  for (let r = 0; r < runs; r++)
    for (const d of dists) {
      dist = d;
      await measure(`${d}: the 720° loop`, 'scene=double-cover&angle=0&lang=en', (page) =>
        page.getByRole('button', { name: /Play θ/ }).click(),
      );
      await measure(`${d}: the belt trick`, 'scene=double-cover&angle=720&untwist=0&lang=en', (page) =>
        page.getByRole('button', { name: /Untwist the belt/ }).click(),
      );
    }
} finally {
  await browser.close();
  server.close();
}
