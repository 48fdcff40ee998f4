/**
 * Scene `gimbal` in a real Chromium: each step opened by a URL with only `step=N` shows
 * its figure (the state says so: step 3 near the lock, step 4 at it), its labels do not pile up, its
 * objects fill the view and are not cut by the canvas edge; while "Go to the lock" plays, the panel,
 * the derivation and `qlab:state` show the frame's middle angle; no slider is narrower than 96 px
 * and the order menu stays inside the side panel.
 */
import { expect, test } from '@playwright/test';
import {
  drawnPixels,
  expectFramed,
  expectLabelsApart,
  getState,
  openScene,
  sliderWidths,
  visibleLabelBoxes,
  watchConsole,
} from './helpers';

test.use({ viewport: { width: 1280, height: 720 } });

/** A loaded machine is slow: wait up to 2 min for the scene. */
const PATIENT = { timeout: 120_000 };

/** What each step claims, in `derived`. */
const CLAIMS: Record<number, { pitch: number; gimbalLock: boolean; nearLock: boolean }> = {
  1: { pitch: 40, gimbalLock: false, nearLock: false },
  2: { pitch: 40, gimbalLock: false, nearLock: false },
  3: { pitch: 82, gimbalLock: false, nearLock: true },
  4: { pitch: 90, gimbalLock: true, nearLock: true },
  5: { pitch: 90, gimbalLock: true, nearLock: true },
};

for (const step of [1, 2, 3, 4, 5]) {
  test(`step ${step} opened by URL shows its figure, framed, labels apart`, async ({ page }) => {
    const consoleWatch = watchConsole(page);
    await openScene(page, `scene=gimbal&step=${step}&lang=en`, 'gimbal', PATIENT);
    const s = await getState(page);
    const claim = CLAIMS[step];
    expect(s.params.step).toBe(step);
    expect((s.derived.anglesDeg as number[])[1], `step ${step}'s middle angle`).toBe(claim.pitch);
    expect(s.derived.gimbalLock).toBe(claim.gimbalLock);
    expect(s.derived.nearLock).toBe(claim.nearLock);
    if (claim.gimbalLock) {
      // The lost axis is named in the panel, and a rotation about the outer axis z is still reached.
      await expect(page.getByTestId('gimbal-lost')).toContainText('Lost axis ℓ = (−0.94, −0.34, 0)');
      expect((s.derived.ratesPerUnitOmega as Record<string, number[]>).z.map(Math.abs)).toEqual([0, 0, 1]);
    }

    // Labels: no two of them overlap by more than 20 % of the smaller.
    const boxes = await visibleLabelBoxes(page);
    expect(boxes.length).toBeGreaterThan(5);
    expectLabelsApart(boxes, `step ${step}`);

    // The step's objects fill at least half of the view's shorter side, and nothing touches the edge.
    expectFramed(await drawnPixels(page));
    consoleWatch.expectNone();
  });
}

test('while "Go to the lock" plays, the panel, the derivation and qlab:state show the frame', async ({
  page,
}) => {
  test.setTimeout(300_000);
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=gimbal&yaw=10&pitch=0&roll=-40&lang=en', 'gimbal', PATIENT);
  await page.locator('canvas.qlab-canvas').scrollIntoViewIfNeeded();
  await page.getByRole('button', { name: /Go to the lock/ }).click();
  // Read the panel's and the derivation's middle angle in one task, then the state.
  const read = () =>
    page.evaluate(() => {
      const status = document.querySelector('[data-testid="gimbal-status"]')!.textContent!;
      const tex = [...document.querySelectorAll('annotation')].map((a) => a.textContent ?? '').join(' ');
      const p = /Middle angle φ = (−?[\d.]+)°/.exec(status);
      const d = /\\varphi = \{(-?[\d.]+)\}\^\\circ/.exec(tex);
      return {
        panelDeg: p ? Number(p[1].replace('−', '-')) : NaN,
        derivationDeg: d ? Number(d[1]) : NaN,
      };
    });
  // Wait for a frame in the middle of the glide (0° → 90°): the panel follows it.
  await page.waitForFunction(
    () => {
      const m = /Middle angle φ = ([\d.]+)°/.exec(
        document.querySelector('[data-testid="gimbal-status"]')?.textContent ?? '',
      );
      return m !== null && Number(m[1]) > 5 && Number(m[1]) < 85;
    },
    undefined,
    { timeout: 120_000, polling: 20 },
  );
  const mid = await read();
  // The glide's top speed is 1.5 × 90° / 1.6 s ≈ 85°/s: one throttle period (at most 150 ms) of it,
  // plus one slow frame (the view's dt is capped at 100 ms) between the reads.
  const slack = 0.25 * 85;
  expect(mid.panelDeg).toBeGreaterThan(0);
  expect(mid.panelDeg).toBeLessThan(90);
  expect(mid.derivationDeg).toBeGreaterThan(0);
  expect(Math.abs(mid.derivationDeg - mid.panelDeg)).toBeLessThanOrEqual(slack);
  // qlab:get-state answers with the frame's values too (the shell's live values).
  const stateDeg = ((await getState(page)).derived.anglesDeg as number[])[1];
  expect(stateDeg).toBeGreaterThan(0);
  expect(Math.abs(stateDeg - mid.panelDeg)).toBeLessThanOrEqual(2 * slack + 90 * 0.1);
  // At the end all three say 90° and the lock.
  await expect.poll(async () => (await getState(page)).derived.gimbalLock, { timeout: 120_000 }).toBe(true);
  await expect.poll(async () => (await read()).panelDeg, { timeout: 30_000 }).toBe(90);
  await expect.poll(async () => (await read()).derivationDeg, { timeout: 30_000 }).toBe(90);
  consoleWatch.expectNone();
});

test('no slider narrower than 96 px; the order menu stays inside the side panel', async ({ page }) => {
  test.setTimeout(300_000);
  for (const size of [
    { width: 1280, height: 720 },
    { width: 1024, height: 768 },
    { width: 390, height: 844 },
  ]) {
    await page.setViewportSize(size);
    await openScene(page, 'scene=gimbal&lang=en', 'gimbal', PATIENT);
    const widths = await sliderWidths(page);
    expect(widths.length).toBeGreaterThanOrEqual(3);
    for (const w of widths) expect(w, `a slider at ${size.width}x${size.height}`).toBeGreaterThanOrEqual(96);
    const overflow = await page.locator('select').evaluateAll((els) =>
      els
        .filter((e) => (e as HTMLElement).offsetParent)
        .map((e) => {
          const r = e.getBoundingClientRect();
          const box = (e.closest('aside, .side, section') ?? document.body).getBoundingClientRect();
          return r.right - box.right;
        }),
    );
    for (const o of overflow)
      expect(o, `a menu past its panel at ${size.width}x${size.height}`).toBeLessThanOrEqual(1);
  }
});

test('at 1280x720 in the desktop layout no display formula of the side panel needs sideways scrolling', async ({
  page,
}) => {
  test.setTimeout(400_000);
  const failures: string[] = [];
  const queries = [
    ...[1, 2, 3, 4, 5].map((step) => `step=${step}`),
    'step=2&order=ZXZ',
    'step=4&order=ZXZ&pitch=0',
    'step=5&order=yzx&pitch=-90',
  ];
  for (const lang of ['en', 'es'])
    for (const q of queries) {
      await openScene(page, `scene=gimbal&lang=${lang}&${q}`, 'gimbal', PATIENT);
      const wide = await page.$$eval('.deriv-math .katex-display, .scene-panel .katex-display', (els) =>
        els
          .filter((e) => e.scrollWidth > e.clientWidth + 1)
          .map(
            (e) => `${e.scrollWidth - e.clientWidth}px: ${e.querySelector('annotation')?.textContent ?? ''}`,
          ),
      );
      for (const f of wide) failures.push(`${lang} ${q}: ${f}`);
    }
  expect(failures).toEqual([]);
});

test('at the lock in stage mode (1920x1080, projector) the labels stand apart, inside the view', async ({
  page,
}) => {
  test.setTimeout(200_000);
  await page.setViewportSize({ width: 1920, height: 1080 });
  for (const lang of ['en', 'es']) {
    await openScene(page, `scene=gimbal&step=4&lang=${lang}&theme=projector&layout=stage`, 'gimbal', PATIENT);
    await page.waitForTimeout(500);
    const boxes = await visibleLabelBoxes(page);
    const canvas = (await page.locator('canvas.qlab-canvas').boundingBox())!;
    const names = boxes.map((b) => b.text);
    // The ones that crowded at the lock are all there.
    for (const want of lang === 'en'
      ? ['aligned axes', 'φ (y) middle', 'ψ (z) outer', 'θ (x) inner']
      : ['ejes alineados', 'φ (y) medio', 'ψ (z) exterior', 'θ (x) interior'])
      expect(names, lang).toContain(want);
    // No two labels touch (not even a little), and none runs off the view.
    for (let i = 0; i < boxes.length; i++) {
      const a = boxes[i];
      expect(a.x, `${a.text} inside the view`).toBeGreaterThanOrEqual(canvas.x);
      expect(a.y, `${a.text} inside the view`).toBeGreaterThanOrEqual(canvas.y);
      expect(a.x + a.w, `${a.text} inside the view`).toBeLessThanOrEqual(canvas.x + canvas.width);
      expect(a.y + a.h, `${a.text} inside the view`).toBeLessThanOrEqual(canvas.y + canvas.height);
      for (let j = i + 1; j < boxes.length; j++) {
        const b = boxes[j];
        const ox = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
        const oy = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
        expect(ox > 1 && oy > 1, `“${a.text}” over “${b.text}” (${lang})`).toBe(false);
      }
    }
    // The rings' names stand as a column left of the rig, the aligned axes' name above it.
    const ring = boxes.filter((b) => /^[ψφθ] \(/.test(b.text));
    const aligned = boxes.find((b) => /aligned axes|ejes alineados/.test(b.text))!;
    expect(ring.length).toBe(3);
    for (const b of ring) expect(b.x + b.w, b.text).toBeLessThan(aligned.x);
    expect(ring.map((b) => b.y)).toEqual([...ring.map((b) => b.y)].sort((p, q) => p - q));
  }
});
