/**
 * Browser tests of the `slerp` scene (lecture 2.2). Derived values are checked against src/math
 * computed here, in the test process; the frame loop is checked for a flat heap while playing and
 * for stopping when paused.
 */
import { expect, test } from '@playwright/test';
import { fromAxisAngle, normalize, sameRotation, slerp, type Quat } from '../../src/math';
import { PARAMS as SLERP_PARAMS } from '../../src/scenes/slerp/params';
import {
  expectAsTypeset,
  expectDrawn,
  expectFormulas,
  framesDrawn,
  getState,
  heapGrowthPerWindow,
  maxAbsDiff,
  openScene,
  readDerivation,
  setState,
  watchConsole,
} from './helpers';

type Speeds = { slerp: number; nlerp: number; euler: number };

/** A seeded generator, so that the "random" pairs are the same on every run. */
function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 4294967296;
  };
}

function randomUnit(r: () => number): number[] {
  for (;;) {
    const q = [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1, r() * 2 - 1];
    if (Math.hypot(...q) > 0.2) return [...normalize(q as unknown as Quat)];
  }
}

function finiteDeep(x: unknown, path = '$'): string[] {
  if (typeof x === 'number') return Number.isFinite(x) ? [] : [path];
  if (x === null) return [path]; // JSON turns NaN and ±Infinity into null
  if (Array.isArray(x)) return x.flatMap((v, i) => finiteDeep(v, `${path}[${i}]`));
  if (typeof x === 'object')
    return Object.entries(x as object).flatMap(([k, v]) => finiteDeep(v, `${path}.${k}`));
  return [];
}

test('URL state: draws, renders formulas, derived.quaternion is slerp, no console error', async ({
  page,
}) => {
  const con = watchConsole(page);
  const qs = [0.3, -0.2, 0.9, 0.1];
  const qf = [-0.1, 0.7, 0.2, -0.5];
  await openScene(page, `scene=slerp&qs=${qs}&qf=${qf}&t=0.3`, 'slerp');
  await expectDrawn(page);
  await expectFormulas(page);
  await expect(page.locator('.slerp-speed svg polyline[data-series="slerp"]')).toHaveCount(1);
  await expect(page.locator('.slerp-circle svg [data-arc="slerp"]')).toHaveCount(1);
  const st = await getState(page);
  expect(st.scene).toBe('slerp');
  const nqs = [...normalize(qs as unknown as Quat)];
  const nqf = [...normalize(qf as unknown as Quat)];
  expect(maxAbsDiff(st.params.qs as number[], nqs)).toBeLessThan(1e-12);
  expect(st.params.t).toBe(0.3);
  const expected = slerp(nqs as unknown as Quat, nqf as unknown as Quat, 0.3);
  expect(maxAbsDiff(st.derived.quaternion as number[], [...expected])).toBeLessThan(1e-12);
  expect(finiteDeep(st.derived)).toEqual([]);
  con.expectNone();
});

test('qlab:set-state: random pairs (dot < 0, nearly equal, antipodal, the tie) match slerp; the SLERP speed is flat', async ({
  page,
}) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=slerp', 'slerp');
  const r = rng(7);
  const pairs: [number[], number[], boolean][] = [];
  for (let i = 0; i < 4; i++) pairs.push([randomUnit(r), randomUnit(r), r() < 0.5]);
  const a = randomUnit(r);
  const negA = a.map((x) => -x);
  const nearA = [...normalize([a[0] + 1e-9, a[1] - 1e-9, a[2], a[3]] as unknown as Quat)];
  const perpA = [-a[1], a[0], a[3], -a[2]]; // a·i: a·qf = 0
  const b = randomUnit(r);
  const bNeg = a.reduce((s2, x, i) => s2 + x * b[i], 0) > 0 ? b.map((x) => -x) : b;
  pairs.push([a, bNeg, true], [a, bNeg, false]); // dot < 0: the short arc (flipped) and the long one
  pairs.push([a, nearA, true], [a, negA, true], [a, negA, false], [a, perpA, true]);
  const dots = pairs.map(([p, q]) => p.reduce((s, x, i) => s + x * q[i], 0));
  expect(dots.some((d) => d < 0)).toBe(true);
  for (const [k, [qs, qf, shortest]] of pairs.entries()) {
    // The speed is checked flat at several t for a random pair, dot < 0, nearly equal and antipodal
    // ends; one t for the others (keeps the test short).
    const ts = [0, 4, 6, 8].includes(k) ? [0, 0.27, 0.81, 1] : [0.37];
    const speeds: number[] = [];
    for (const t of ts) {
      const st = await setState(page, { qs, qf, t, shortest });
      const expected = slerp(qs as unknown as Quat, qf as unknown as Quat, t, { shortestArc: shortest });
      expect(
        maxAbsDiff(st.derived.quaternion as number[], [...expected]),
        `${qs} ${qf} ${shortest} t=${t}`,
      ).toBeLessThan(1e-12);
      expect(finiteDeep(st.derived), `${qs} ${qf} ${shortest}`).toEqual([]);
      speeds.push((st.derived.speeds as Speeds).slerp);
    }
    expect(Math.max(...speeds) - Math.min(...speeds)).toBeLessThan(1e-9);
  }
  // The view survived every one of them.
  await expectDrawn(page);
  // Strings as the URL writes them are accepted too.
  const st = await setState(page, { qs: '1,0,0,0', qf: '0,0,0,1', t: '0.5' });
  expect(maxAbsDiff(st.derived.quaternion as number[], [Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBeLessThan(
    1e-15,
  );
  await expectFormulas(page);
  con.expectNone();
});

test('a zero quaternion from the URL falls back to the default with a notice', async ({ page }) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=slerp&qs=0,0,0,0&qf=0,0,0,0', 'slerp');
  const st = await getState(page);
  expect(st.params.qs).toEqual([...(SLERP_PARAMS.qs.default as readonly number[])]);
  expect(st.params.qf).toEqual([...(SLERP_PARAMS.qf.default as readonly number[])]);
  await expect(page.locator('.notices .notice')).not.toHaveCount(0);
  await expect(page.locator('.notices')).toContainText('qs');
  expect(finiteDeep(st.derived)).toEqual([]);
  con.expectNone();
});

test('while playing the frame loop keeps the heap flat (600 frames); pausing stops the frames', async ({
  page,
}) => {
  test.setTimeout(150_000);
  const con = watchConsole(page);
  await page.setViewportSize({ width: 480, height: 320 });
  await openScene(page, 'scene=slerp&play=1&speed=4', 'slerp');
  await expect(page.locator('.slerp-play')).toHaveAttribute('aria-pressed', 'true');
  // Warm up first: the first few hundred frames grow the heap once by about 250 KiB (JIT, first
  // uploads, caches), after which it stays flat (measured: ±20 KiB per further 600 frames). Two
  // windows of 600 frames: a per-frame leak grows both, a late one-off growth only one.
  const growth = await heapGrowthPerWindow(page, { warmup: 400, frames: 600 });
  // Tolerance: 128 KiB over 600 frames (a per-frame leak of 250 bytes would exceed it).
  expect(Math.min(...growth)).toBeLessThan(128 * 1024);
  // Pause from the keyboard: the play button is focusable and Enter toggles it.
  await page.locator('.slerp-play').focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('.slerp-play')).toHaveAttribute('aria-pressed', 'false');
  const st = await getState(page);
  expect(st.params.play).toBe(false);
  expect(st.params.t as number).toBeGreaterThanOrEqual(0);
  expect(st.params.t as number).toBeLessThanOrEqual(1);
  await page.waitForTimeout(300); // the last requested frame
  const f0 = await framesDrawn(page);
  await page.waitForTimeout(1000);
  expect(await framesDrawn(page)).toBe(f0);
  // Reduced motion: play is a step to t = 1.
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.locator('.slerp-play').click();
  await expect.poll(async () => (await getState(page)).params.t).toBe(1);
  expect((await getState(page)).params.play).toBe(false);
  con.expectNone();
});

test('while playing, the derivation’s numbers are written in place, and read as KaTeX would typeset them', async ({
  page,
}) => {
  const con = watchConsole(page);
  // In stage mode: its caption (a copy of step 3's line, the speeds at t) must follow the numbers too.
  await openScene(page, 'scene=slerp&step=3&play=1&layout=stage&lang=en', 'slerp');
  await expect(page.locator('.slerp-play')).toHaveAttribute('aria-pressed', 'true');
  const pair = () =>
    page.evaluate(() => ({
      caption: document.querySelector('.stage-caption .katex-html')?.textContent ?? '',
      line: document.querySelector('.deriv-line.is-current .katex-html')?.textContent ?? '',
    }));
  const seen = new Set<string>();
  // Each typeset formula is marked: a line whose digits are written in place keeps its mark.
  const first = await readDerivation(page);
  let kept = 0;
  let moved = 0;
  // Until some lines have moved (a slow machine draws few frames a second), at most 20 s.
  for (let i = 0; i < 50 && (kept < 3 || seen.size < 3); i++) {
    await page.waitForTimeout(400);
    const now = await readDerivation(page);
    expectAsTypeset(now);
    // The caption catches up within a frame.
    await expect
      .poll(async () => {
        const p = await pair();
        return p.caption !== '' && p.caption === p.line;
      })
      .toBe(true);
    seen.add((await pair()).caption);
    for (const [j, line] of now.entries()) {
      if (line.tex !== first[j].tex) {
        moved++;
        if (line.marked) kept++;
      }
    }
  }
  expect(moved, 'lines whose numbers moved while playing').toBeGreaterThan(0);
  expect(kept, 'of them, lines whose digits were written in place').toBeGreaterThan(0);
  expect(seen.size, 'captions seen while playing').toBeGreaterThanOrEqual(3);
  con.expectNone();
});

test('q_f by axis and angle: the panel form commits fromAxisAngle; a zero axis is refused inline', async ({
  page,
}) => {
  const con = watchConsole(page);
  await page.setViewportSize({ width: 1280, height: 720 });
  await openScene(page, 'scene=slerp', 'slerp');
  const details = page.locator('.slerp-panel details.slerp-aa');
  await expect(details).not.toHaveAttribute('open', /.*/);
  await details.locator('summary').click();
  await expect(details).toHaveAttribute('open', '');
  const form = details.locator('form[data-end="qf"]');
  // The fields show the current q_f as axis and angle.
  const before = await getState(page);
  const shown = await Promise.all(
    ['x', 'y', 'z', 'angle'].map(async (f) =>
      Number(await form.locator(`input[data-field="${f}"]`).inputValue()),
    ),
  );
  const fromFields = fromAxisAngle([shown[0], shown[1], shown[2]], (shown[3] * Math.PI) / 180);
  expect(sameRotation(fromFields, before.params.qf as unknown as Quat, 1e-5)).toBe(true);
  // Axis 0,0,1, angle 90°, typed from the keyboard and applied.
  await form.getByLabel('x', { exact: true }).fill('0');
  await form.getByLabel('y', { exact: true }).fill('0');
  await form.getByLabel('z', { exact: true }).fill('1');
  await form.getByLabel('Angle (°)').fill('90');
  await form.getByRole('button', { name: /Apply/ }).click();
  const expected = fromAxisAngle([0, 0, 1], Math.PI / 2);
  await expect
    .poll(async () => sameRotation((await getState(page)).params.qf as unknown as Quat, expected, 1e-9))
    .toBe(true);
  const st = await getState(page);
  const qf = st.params.qf as number[];
  const sign = qf[0] * expected[0] + qf[3] * expected[3] < 0 ? -1 : 1;
  expect(
    maxAbsDiff(
      qf.map((x) => sign * x),
      [...expected],
    ),
  ).toBeLessThan(1e-9);
  expect(maxAbsDiff(st.params.qs as number[], before.params.qs as number[])).toBe(0);
  await expect(form.getByRole('alert')).toBeHidden();
  // A zero axis: an inline alert, q_f unchanged.
  await form.getByLabel('z', { exact: true }).fill('0');
  await form.getByLabel('Angle (°)').press('Enter');
  await expect(form.getByRole('alert')).toBeVisible();
  await expect(form.getByRole('alert')).toContainText('axis');
  expect((await getState(page)).params.qf).toEqual(qf);
  // The fields being edited are kept while the state changes elsewhere.
  await setState(page, { t: 0.7 });
  await expect(form.locator('input[data-field="z"]')).toHaveValue('0');
  // Spanish labels.
  await setState(page, { lang: 'es' });
  await expect(details.locator('summary')).toHaveText('Fijar qs / qf por eje y ángulo');
  await expect(details.locator('summary sub')).toHaveCount(2);
  await expect(form.getByRole('button', { name: /Aplicar/ })).toBeVisible();
  con.expectNone();
});
