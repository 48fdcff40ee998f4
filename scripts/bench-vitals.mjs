// `npm run bench:vitals`: each scene opened cold in headless Chromium, at 1280x720 and as a 700x450
// embed, measured with the browser's own Web Vitals APIs: the largest contentful paint (LCP), the
// cumulative layout shift (CLS, Google's definition: the largest session window of shifts not caused
// by input), and the Event Timing duration of each press (keydown or pointerdown to the next frame
// painted: what INP counts) of a set of presses a lecturer and a student make first: the step key
// three times, the step button, the projector key (twice), the language menu, a slider's first move.
// Each cold open is repeated (`--runs`, default 3) and the median reported.
//
//   node scripts/bench-vitals.mjs [--dist <built folder>] [--runs 3] [--only <scene>] [--json out.json]
//                                 [--check] [--cls 0.02] [--press-ms 200] [--lcp-ms 1500] [--shifts]
//
// `--check` exits 1 when a median breaks a budget: CLS above `--cls`, any press above `--press-ms`,
// LCP above `--lcp-ms`. `--shifts` lists what moved in each layout shift (its node and rectangles).
// Times come from software WebGL on a shared machine: compare them within one run, and rerun a
// budget that fails by a little before believing it.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';
import { serveStatic } from './static-server.mjs';

const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && args[i + 1] && !args[i + 1].startsWith('--') ? args[i + 1] : fallback;
};
const flag = (name) => args.includes(`--${name}`);
const runs = Math.max(1, Number(opt('runs', 3)));
const only = opt('only', '');
const budget = {
  cls: Number(opt('cls', 0.02)),
  pressMs: Number(opt('press-ms', 200)),
  lcpMs: Number(opt('lcp-ms', 1500)),
};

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
  tmp = mkdtempSync(join(tmpdir(), 'qlab-vitals-'));
  dist = tmp;
  const r = spawnSync('npx', ['vite', 'build', '--outDir', dist, '--emptyOutDir', '--logLevel', 'warn'], {
    stdio: 'inherit',
  });
  if (r.status !== 0) process.exit(r.status ?? 1);
}

const { server, base } = await serveStatic(dist);
const browser = await chromium.launch({ executablePath: exe, args: CHROMIUM_ARGS });

/** Installed before any script of the page: collects LCP, layout shifts and event timings. */
function observeVitals() {
  const v = { lcp: 0, shifts: [], events: [] };
  window.__vitals = v;
  const describe = (node) => {
    if (!node || !node.nodeType) return '?';
    if (node.nodeType !== 1) return node.parentElement ? describe(node.parentElement) : '#text';
    const cls =
      typeof node.className === 'string' && node.className
        ? `.${node.className.trim().split(/\s+/).join('.')}`
        : '';
    return `${node.localName}${cls}`;
  };
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) v.lcp = Math.max(v.lcp, e.renderTime || e.loadTime || e.startTime);
  }).observe({ type: 'largest-contentful-paint', buffered: true });
  new PerformanceObserver((list) => {
    for (const e of list.getEntries())
      v.shifts.push({
        t: e.startTime,
        value: e.value,
        input: e.hadRecentInput,
        sources: (e.sources ?? []).map((s) => ({
          node: describe(s.node),
          from: [s.previousRect.x, s.previousRect.y, s.previousRect.width, s.previousRect.height].map(
            Math.round,
          ),
          to: [s.currentRect.x, s.currentRect.y, s.currentRect.width, s.currentRect.height].map(Math.round),
        })),
      });
  }).observe({ type: 'layout-shift', buffered: true });
  new PerformanceObserver((list) => {
    for (const e of list.getEntries())
      if (e.interactionId)
        v.events.push({ id: e.interactionId, name: e.name, t: e.startTime, duration: e.duration });
  }).observe({ type: 'event', buffered: true, durationThreshold: 16 });
}

/** CLS as Google defines it: the largest sum over a session window (gaps < 1 s, at most 5 s long). */
function clsOf(shifts) {
  let best = 0;
  let sum = 0;
  let start = -Infinity;
  let last = -Infinity;
  for (const s of shifts) {
    if (s.input) continue;
    if (s.t - last >= 1000 || s.t - start >= 5000) {
      sum = 0;
      start = s.t;
    }
    sum += s.value;
    last = s.t;
    best = Math.max(best, sum);
  }
  return best;
}

const settle = (page, ms = 1200) => page.waitForTimeout(ms);

/** The presses, in order: [label, action]. Each waits for the page to settle before the next. */
const PRESSES = [
  ['step key 1', (p) => p.keyboard.press('ArrowRight')],
  ['step key 2', (p) => p.keyboard.press('ArrowRight')],
  ['step key 3', (p) => p.keyboard.press('ArrowRight')],
  [
    'step button',
    async (p) => {
      const button = p.locator('.step-button[data-step="prev"]:visible').first();
      if ((await button.count()) === 0) return false;
      await button.click();
      return true;
    },
  ],
  ['projector on', (p) => p.keyboard.press('p')],
  ['projector off', (p) => p.keyboard.press('p')],
  [
    'language',
    async (p) => {
      const sel = p.locator('select[data-tool="lang"]:visible').first();
      if ((await sel.count()) === 0) return false;
      await sel.focus();
      await p.keyboard.press('ArrowDown');
      return true;
    },
  ],
  [
    'slider',
    async (p) => {
      const range = p.locator('.controls input[type="range"]:visible').first();
      if ((await range.count()) === 0) return false;
      await range.focus();
      await p.keyboard.press('ArrowRight');
      return true;
    },
  ],
];

/** Opens one scene cold and measures it. */
async function measure(sceneId, embed) {
  const size = embed ? { width: 700, height: 450 } : { width: 1280, height: 720 };
  const context = await browser.newContext({ viewport: size, serviceWorkers: 'block' });
  await context.addInitScript(observeVitals);
  const page = await context.newPage();
  await page.goto(`${base}?scene=${sceneId}&lang=en&theme=light${embed ? '&embed=1' : ''}`);
  await page.waitForFunction((id) => document.documentElement.dataset.qlabReady === id, sceneId, {
    timeout: 60_000,
  });
  await settle(page, 2500);
  const load = await page.evaluate(() => ({
    lcp: window.__vitals.lcp,
    shifts: window.__vitals.shifts.slice(),
  }));
  // Focus the page itself (not a control) before the keys, as a lecturer's first click on the page does.
  await page.mouse.click(size.width - 5, Math.round(size.height / 2));
  await settle(page, 300);
  const presses = {};
  for (const [label, act] of PRESSES) {
    if (embed && label === 'language') continue;
    const before = await page.evaluate(() => window.__vitals.events.length);
    if ((await act(page)) === false) continue;
    await settle(page);
    const evs = await page.evaluate((n) => window.__vitals.events.slice(n), before);
    // An interaction's duration: the longest of its events (what INP takes).
    const byId = new Map();
    for (const e of evs) byId.set(e.id, Math.max(byId.get(e.id) ?? 0, e.duration));
    presses[label] = byId.size ? Math.max(...byId.values()) : 0;
    if (label === 'step button') await page.mouse.click(size.width - 5, Math.round(size.height / 2));
  }
  await context.close();
  return { lcp: load.lcp, cls: clsOf(load.shifts), shifts: load.shifts, presses };
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
};

const failures = [];
const report = [];
try {
  const probe = await browser.newPage();
  await probe.goto(`${base}?lang=en`);
  const ids = await probe
    .locator('.scene-menu a[data-scene]')
    .evaluateAll((as) => as.map((a) => a.dataset.scene));
  await probe.close();
  const labels = PRESSES.map(([l]) => l);
  for (const embed of [false, true]) {
    const where = embed ? '700x450 embed' : '1280x720';
    console.log(`\n### ${where}, median of ${runs} cold opens\n`);
    console.log(`| scene | LCP (ms) | CLS | ${labels.join(' | ')} |`);
    console.log(`|---|---:|---:|${labels.map(() => '---:').join('|')}|`);
    for (const id of ids) {
      if (only && id !== only) continue;
      const ms = [];
      for (let i = 0; i < runs; i++) ms.push(await measure(id, embed));
      const row = {
        scene: id,
        where,
        lcp: median(ms.map((m) => m.lcp)),
        cls: median(ms.map((m) => m.cls)),
        presses: Object.fromEntries(
          labels
            .filter((l) => ms[0].presses[l] !== undefined)
            .map((l) => [l, median(ms.map((m) => m.presses[l] ?? 0))]),
        ),
      };
      report.push({ ...row, runs: ms });
      const cells = labels.map((l) =>
        row.presses[l] === undefined ? '–' : String(Math.round(row.presses[l])),
      );
      console.log(`| ${id} | ${Math.round(row.lcp)} | ${row.cls.toFixed(3)} | ${cells.join(' | ')} |`);
      if (row.cls > budget.cls) failures.push(`${id} (${where}): CLS ${row.cls.toFixed(3)} > ${budget.cls}`);
      if (row.lcp > budget.lcpMs)
        failures.push(`${id} (${where}): LCP ${Math.round(row.lcp)} ms > ${budget.lcpMs}`);
      for (const [l, d] of Object.entries(row.presses))
        if (d > budget.pressMs)
          failures.push(`${id} (${where}): ${l} ${Math.round(d)} ms > ${budget.pressMs}`);
      if (flag('shifts'))
        for (const m of ms.slice(0, 1))
          for (const s of m.shifts.filter((x) => !x.input))
            console.log(
              `    shift ${s.value.toFixed(4)} at ${Math.round(s.t)} ms: ${s.sources.map((x) => `${x.node} ${x.from}→${x.to}`).join('; ')}`,
            );
    }
  }
  console.log(
    `\nBudgets: CLS ≤ ${budget.cls}, each press ≤ ${budget.pressMs} ms (Event Timing duration), LCP ≤ ${budget.lcpMs} ms.`,
  );
  if (failures.length) console.log(`Over budget:\n  ${failures.join('\n  ')}`);
  else console.log('Every scene within its budgets.');
  const json = opt('json', '');
  if (json) writeFileSync(json, JSON.stringify(report, null, 2));
  if (flag('check') && failures.length) process.exitCode = 1;
} finally {
  await browser.close();
  server.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
}
