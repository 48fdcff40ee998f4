// `npm run bench:frames`: what each animated step costs per frame, beside a plain three.js page
// measured the same way in the same run. Builds the app and the reference page
// (bench/frames/reference.html: one lit torus knot turning, six CSS2D labels, OrbitControls,
// setAnimationLoop) into a temporary folder, serves both, and for every case below opens the page at
// 1280x720 in headless Chromium, starts its animation, lets it warm up, then for `--seconds` records:
//
// - bytes allocated per frame: Chromium's sampling heap profiler with the objects collected by minor
//   and major GC included (so garbage counts, not only what is retained), divided by the frames drawn;
// - median and 95th-percentile frame time: the intervals between animation frames in which WebGL drew;
// - draw calls and triangles per frame, counted by wrapping the WebGL2 draw calls (the same wrapper on
//   every page, with fixed arity, so it allocates nothing itself).
//
// A motion that ends by itself (a few seconds from a click) runs in code that V8 has barely seen, in
// its first tiers, where every arithmetic result is a new heap number; the reference, measured after a
// second of animation for four seconds, runs warm. So each such motion's first play is also measured
// beside the reference measured the same way: the reference page opened afresh, its window opening as
// long after its first frame as the motion's does after the click, and as long (the "cold" reference).
// Its goal is checked against that one; `--second-play` measures the motion with its code warm, against
// the warm reference. Both ratios are printed.
//
// Speed on this machine is software WebGL on 2 cores: compare within one run only, as ratios. This is
// a measurement, not a test: `--check` exits 1 when a case is over 1.25x its reference's bytes per
// frame or 1.5x its median frame time (the goals of the frame budget).
//
//   node scripts/bench-frames.mjs [--seconds 4] [--only slerp] [--json out.json] [--check] [--dist built-app]
//     [--top N] [--callers N] [--warmup MS] [--size WxH] [--profiles DIR] [--second-play]
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';
import { serveStatic } from './static-server.mjs';

const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && args[i + 1] ? args[i + 1] : fallback;
};
const seconds = Math.max(1, Number(opt('seconds', 4)));
const only = opt('only', '');
const jsonOut = opt('json', '');
const check = args.includes('--check');
/** `--top N`: also print each case's N largest allocators (function, script:line), bytes per frame. */
const top = Math.max(0, Number(opt('top', 0)));
/** `--callers N`: name each allocator with its N callers (a native one always with one). */
const callers = Math.max(0, Number(opt('callers', 0)));
/** `--profiles DIR`: also save each case's sampling profile there (a .heapprofile opens in DevTools). */
const profilesDir = opt('profiles', '');
/** `--warmup MS`: how long a case runs before its window (1000; a motion that ends by itself: 600). */
const warmupOpt = Number(opt('warmup', 0)) || 0;
/**
 * `--second-play`: a motion that ends by itself is played through once, then started again, and
 * measured in its second play. Its first play runs much of its per-frame code in V8's first tiers
 * (where every arithmetic result is a new heap number), as a lecturer's first click does; the
 * second shows what the same frames cost once that code is optimised. Continuous cases are as ever.
 */
const secondPlay = args.includes('--second-play');
/** `--size WxH`: the page's size (1280x720, the issue's). */
const [sizeW, sizeH] = opt('size', '1280x720').split('x').map(Number);
const SIZE = { width: sizeW || 1280, height: sizeH || 720 };
const ALLOC_GOAL = 1.25;
const FRAME_GOAL = 1.5;

/**
 * The animated steps. `url` opens the step; `start` (optional) is the accessible name of the button
 * that starts its animation (a RegExp), clicked once the scene is ready. A case whose animation
 * draws no frames in the window is reported as such, never as a zero cost.
 *
 * `runMs`: the animation ends by itself after that long (the scene's own duration constant). Such a
 * case is measured inside its run (a shorter warm-up, and the window closes before the motion ends):
 * what the scene does once when the motion ends (the state committed, the URL, the whole derivation
 * typeset) is not a frame, and the idle time after it would add bytes but no frames. A window that
 * still saw the motion end is flagged in the table.
 */
const CASES = [
  { name: 'slerp, playing (step 1)', url: '?scene=slerp&step=1&play=1' },
  { name: 'slerp, playing with the S³ (step 2)', url: '?scene=slerp&step=2&play=1' },
  {
    name: 'double-cover, the 720° loop (step 4)',
    url: '?scene=double-cover&step=4',
    start: /^(play|loop|▶)/i,
  },
  {
    name: 'double-cover, the belt trick (step 5)',
    url: '?scene=double-cover&step=5',
    start: /belt|untwist|play/i,
  },
  // reflections/scene.ts PLAY_MS and PLAY_MS_SCREW; gimbal/scene.ts DURATION_MS.sweep.
  {
    name: 'reflections, the rotation (step 2)',
    url: '?scene=reflections&step=2',
    start: /^(play|▶)/i,
    runMs: 2600,
  },
  {
    name: 'reflections, the screw (step 5)',
    url: '?scene=reflections&step=5',
    start: /^(play|▶)/i,
    runMs: 3400,
  },
  {
    name: 'gimbal, the sweep at the lock (step 4)',
    url: '?scene=gimbal&step=4',
    start: /sweep/i,
    runMs: 3200,
  },
  {
    name: 'stereographic, the rotation as a Möbius map (step 3)',
    url: '?scene=stereographic&step=3',
    start: /^(play|▶)/i,
    runMs: 3000, // stereographic/scene.ts DURATION_MS.q
  },
  {
    // Its other animation (step 2 is the same glide on S²; step 5, the Hopf fibres, does not move).
    name: 'stereographic, the circle onto the line (step 1)',
    url: '?scene=stereographic&step=1',
    start: /^(play|▶)/i,
    runMs: 2500, // DURATION_MS.angle
  },
  { name: 'screw, ScLERP with its speed chart (step 4)', url: '?scene=screw&step=4&play=1' },
  { name: 'screw, the short and the long way (step 5)', url: '?scene=screw&step=5&play=1' },
];

const exe = chromiumPath();
if (!exe) {
  console.error(
    'No Chromium found: install one with `sudo apt-get install -y chromium` (or set CHROMIUM_PATH).',
  );
  process.exit(1);
}

const tmp = mkdtempSync(join(tmpdir(), 'qlab-frames-'));
const appDist = opt('dist', '') || join(tmp, 'app');
const refDist = join(tmp, 'ref');
function build(extra) {
  const r = spawnSync('npx', ['vite', 'build', '--emptyOutDir', '--logLevel', 'warn', ...extra], {
    stdio: 'inherit',
  });
  if (r.status !== 0) process.exit(r.status ?? 1);
}
if (!opt('dist', '')) build(['--outDir', appDist]);
build(['--config', 'bench/frames/vite.config.ts', '--outDir', refDist]);

// Runs in every page before its own scripts: counts draw calls, triangles and the frames that drew.
const COUNTERS = `(() => {
  const st = { calls: 0, tris: 0, frames: 0, n: 0, times: new Float64Array(1 << 16), seen: 0 };
  window.__bench = st;
  const P = WebGL2RenderingContext.prototype;
  const add = (mode, count, inst) => {
    st.calls++;
    if (mode === 4) st.tris += (count / 3) * inst;
    else if (mode === 5 || mode === 6) st.tris += Math.max(0, count - 2) * inst;
  };
  const dE = P.drawElements, dA = P.drawArrays, dEI = P.drawElementsInstanced, dAI = P.drawArraysInstanced;
  P.drawElements = function (m, c, t, o) { add(m, c, 1); return dE.call(this, m, c, t, o); };
  P.drawArrays = function (m, f, c) { add(m, c, 1); return dA.call(this, m, f, c); };
  P.drawElementsInstanced = function (m, c, t, o, i) { add(m, c, i); return dEI.call(this, m, c, t, o, i); };
  P.drawArraysInstanced = function (m, f, c, i) { add(m, c, i); return dAI.call(this, m, f, c, i); };
  const tick = (t) => {
    if (st.calls !== st.seen) {
      st.seen = st.calls;
      st.frames++;
      if (st.n < st.times.length) st.times[st.n++] = t;
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
})();`;

function sumSelf(node) {
  let s = node.selfSize;
  for (const c of node.children) s += sumSelf(c);
  return s;
}

/**
 * Self sizes summed by allocating function (name, script, line), largest first. A native function
 * (a string's `replace`, an array's `join`) is named with its caller, which is what to look at.
 */
function allocators(head) {
  const by = new Map();
  const where = (cf) => {
    const file = (cf.url || '').split('/').pop() || '(native)';
    return `${cf.functionName || '(anonymous)'} ${file}:${cf.lineNumber + 1}:${cf.columnNumber + 1}`;
  };
  const walk = (node, stack) => {
    const cf = node.callFrame;
    const here = where(cf);
    const n = cf.url ? callers : Math.max(1, callers);
    const key = [here, ...stack.slice(-n).reverse()].join(' ← ');
    by.set(key, (by.get(key) ?? 0) + node.selfSize);
    for (const c of node.children) walk(c, [...stack, here]);
  };
  walk(head, []);
  return [...by.entries()].sort((a, b) => b[1] - a[1]);
}

function quantile(sorted, q) {
  if (sorted.length === 0) return NaN;
  const i = Math.min(sorted.length - 1, Math.max(0, Math.round(q * (sorted.length - 1))));
  return sorted[i];
}

/** Warm-up and window of a case: 1 s and `--seconds`, or inside a motion that ends after `runMs`. */
function windowOf(runMs) {
  if (!runMs) return { warmupMs: warmupOpt || 1000, windowMs: seconds * 1000 };
  const warmupMs = Math.min(warmupOpt || 600, runMs / 2);
  return { warmupMs, windowMs: Math.min(seconds * 1000, runMs - warmupMs - 300) };
}

async function measure(browser, url, { ready, start, runMs, timing }) {
  const { warmupMs, windowMs } = timing ?? windowOf(runMs);
  const context = await browser.newContext({
    viewport: SIZE,
    serviceWorkers: 'block',
  });
  await context.addInitScript(COUNTERS);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(ready.fn, ready.arg, { timeout: 30_000 });
  if (start) {
    const button = page.getByRole('button', { name: start }).first();
    if ((await button.count()) === 0) {
      await context.close();
      return { error: `no button named ${start}` };
    }
    await button.click();
    if (secondPlay && runMs) {
      await page.waitForTimeout(runMs + 800); // the first play, to its end
      await button.click();
    }
  }
  await page.waitForTimeout(warmupMs); // warm-up: the JIT and the caches settle
  const cdp = await context.newCDPSession(page);
  await cdp.send('HeapProfiler.enable');
  await cdp.send('HeapProfiler.collectGarbage');
  await page.evaluate(() => {
    const st = window.__bench;
    st.calls = 0;
    st.tris = 0;
    st.frames = 0;
    st.n = 0;
    st.seen = 0;
  });
  await cdp.send('HeapProfiler.startSampling', {
    samplingInterval: 1024,
    includeObjectsCollectedByMajorGC: true,
    includeObjectsCollectedByMinorGC: true,
  });
  const t0 = await page.evaluate(() => performance.now());
  await page.waitForTimeout(windowMs);
  const counters = await page.evaluate(() => {
    const st = window.__bench;
    return {
      now: performance.now(),
      calls: st.calls,
      tris: st.tris,
      frames: st.frames,
      times: Array.from(st.times.subarray(0, st.n)),
    };
  });
  const { profile } = await cdp.send('HeapProfiler.stopSampling');
  await context.close();
  if (profilesDir) {
    mkdirSync(profilesDir, { recursive: true });
    const file = `${url.replace(/^.*[?/]/, '').replace(/[^\w=]+/g, '_') || 'page'}.heapprofile`;
    writeFileSync(join(profilesDir, file), JSON.stringify({ ...profile, frames: counters.frames }));
  }
  const bytes = sumSelf(profile.head);
  const gaps = [];
  for (let i = 1; i < counters.times.length; i++) gaps.push(counters.times[i] - counters.times[i - 1]);
  gaps.sort((a, b) => a - b);
  const f = Math.max(counters.frames, 1);
  // The motion ended inside the window when no frame drew in its last 300 ms.
  const lastFrame = counters.times[counters.times.length - 1] ?? t0;
  return {
    warmupMs,
    windowMs,
    endedEarly: counters.now - lastFrame > 300,
    frames: counters.frames,
    bytesPerFrame: counters.frames > 0 ? bytes / f : NaN,
    medianMs: quantile(gaps, 0.5),
    p95Ms: quantile(gaps, 0.95),
    drawCalls: counters.calls / f,
    triangles: counters.tris / f,
    top:
      top > 0
        ? allocators(profile.head)
            .slice(0, top)
            .map(([k, b]) => [k, b / f])
        : [],
    errors,
  };
}

const app = await serveStatic(appDist);
const ref = await serveStatic(refDist);
const browser = await chromium.launch({ executablePath: exe, args: CHROMIUM_ARGS });
const appReady = (id) => ({ fn: (want) => document.documentElement.dataset.qlabReady === want, arg: id });
const refCase = { name: 'reference three.js page', url: `${ref.base}reference.html` };
const refOpts = { ready: { fn: () => window.__frames > 10, arg: null } };
/** The reference measured like a motion's first play: its window as long after its first frame. */
const coldRefOpts = (r) => ({
  ready: { fn: () => window.__frames >= 1, arg: null },
  timing: { warmupMs: r.warmupMs, windowMs: r.windowMs },
});

const rows = [];
try {
  const refA = await measure(browser, refCase.url, refOpts);
  for (const c of CASES) {
    if (only && !c.name.includes(only) && !c.url.includes(only)) continue;
    const id = new URLSearchParams(c.url.slice(1)).get('scene');
    try {
      const r = await measure(browser, `${app.base}${c.url}&lang=en`, {
        ready: appReady(id),
        start: c.start,
        runMs: c.runMs,
      });
      const row = { ...c, ...r };
      // (If the cold reference cannot be measured, the case is held to the warm one: the stricter.)
      if (c.runMs && !secondPlay && r.frames > 0)
        row.coldRef = await measure(browser, refCase.url, coldRefOpts(r)).catch(() => null);
      rows.push(row);
    } catch (err) {
      rows.push({ ...c, error: `did not open: ${String(err).split('\n')[0]}` });
    }
  }
  const refB = await measure(browser, refCase.url, refOpts);
  // The reference is measured first and last; the mean of the two is the yardstick.
  const reference = {
    ...refCase,
    frames: (refA.frames + refB.frames) / 2,
    bytesPerFrame: (refA.bytesPerFrame + refB.bytesPerFrame) / 2,
    medianMs: (refA.medianMs + refB.medianMs) / 2,
    p95Ms: (refA.p95Ms + refB.p95Ms) / 2,
    drawCalls: (refA.drawCalls + refB.drawCalls) / 2,
    triangles: (refA.triangles + refB.triangles) / 2,
  };
  const fmt = (x, d = 0) =>
    Number.isFinite(x)
      ? x.toLocaleString('en-US', { maximumFractionDigits: d, minimumFractionDigits: d })
      : '–';
  const lines = [
    `Frames at ${SIZE.width}x${SIZE.height}, ${seconds} s per case after a 1 s warm-up, or inside a motion that ends by itself${secondPlay ? ' (its second play)' : ''} (software WebGL; ratios to the reference of this run)`,
    '',
    '| page, while animating | frames | bytes / frame | × ref | × cold ref | median ms | p95 ms | × ref (median) | × cold ref (median) | draw calls | triangles |',
    '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
    `| ${reference.name} (mean of first and last run) | ${fmt(reference.frames)} | ${fmt(reference.bytesPerFrame)} | 1.00 | | ${fmt(reference.medianMs, 1)} | ${fmt(reference.p95Ms, 1)} | 1.00 | | ${fmt(reference.drawCalls)} | ${fmt(reference.triangles)} |`,
  ];
  let over = 0;
  for (const r of rows) {
    if (r.error || !(r.frames > 0)) {
      lines.push(`| ${r.name} | ${r.error ?? 'no frames drawn: not animating'} | | | | | | | | | |`);
      over++;
      continue;
    }
    const ra = r.bytesPerFrame / reference.bytesPerFrame;
    const rf = r.medianMs / reference.medianMs;
    const cold = r.coldRef?.frames > 0 ? r.coldRef : null;
    const rac = cold ? r.bytesPerFrame / cold.bytesPerFrame : NaN;
    const rfc = cold ? r.medianMs / cold.medianMs : NaN;
    r.ratios = { bytes: ra, median: rf, bytesCold: rac, medianCold: rfc };
    // A motion's first play against the reference measured the same way (cold); the rest warm.
    if ((cold ? rac : ra) > ALLOC_GOAL || (cold ? rfc : rf) > FRAME_GOAL) over++;
    const name = `${r.name}${r.runMs ? ` [${(r.windowMs / 1000).toFixed(1)} s]` : ''}${r.endedEarly ? ' (the motion ended inside the window)' : ''}`;
    lines.push(
      `| ${name} | ${fmt(r.frames)} | ${fmt(r.bytesPerFrame)} | ${fmt(ra, 2)} | ${cold ? fmt(rac, 2) : ''} | ${fmt(r.medianMs, 1)} | ${fmt(r.p95Ms, 1)} | ${fmt(rf, 2)} | ${cold ? fmt(rfc, 2) : ''} | ${fmt(r.drawCalls)} | ${fmt(r.triangles)} |`,
    );
    if (cold)
      lines.push(
        `|   the reference, cold (${(cold.warmupMs / 1000).toFixed(1)} s after its first frame) | ${fmt(cold.frames)} | ${fmt(cold.bytesPerFrame)} | ${fmt(cold.bytesPerFrame / reference.bytesPerFrame, 2)} | 1.00 | ${fmt(cold.medianMs, 1)} | ${fmt(cold.p95Ms, 1)} | ${fmt(cold.medianMs / reference.medianMs, 2)} | 1.00 | ${fmt(cold.drawCalls)} | ${fmt(cold.triangles)} |`,
      );
    for (const e of r.errors) lines.push(`  page error in ${r.name}: ${e}`);
  }
  if (top > 0) {
    for (const r of [{ ...refA, name: reference.name }, ...rows]) {
      if (!r.top?.length) continue;
      lines.push('', `Largest allocators, ${r.name} (bytes per frame):`);
      for (const [where, b] of r.top) lines.push(`  ${fmt(b).padStart(9)}  ${where}`);
    }
  }
  lines.push(
    '',
    `Goals: at most ${ALLOC_GOAL}x the reference's bytes per frame and ${FRAME_GOAL}x its median frame time: a motion's first play against the reference measured the same way (cold), the rest against the warm reference.`,
  );
  console.log(lines.join('\n'));
  if (jsonOut) writeFileSync(jsonOut, JSON.stringify({ seconds, reference, rows }, null, 2));
  if (check && over > 0) process.exitCode = 1;
} finally {
  await browser.close();
  app.server.close();
  ref.server.close();
  rmSync(tmp, { recursive: true, force: true });
}
