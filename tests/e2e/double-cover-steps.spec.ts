/**
 * Scene `double-cover`, issue 12 in a real Chromium: each step opened by a URL with only `step=N`
 * shows its figure (the state says so), its labels do not pile up, its objects fill the view and
 * are not cut by the canvas edge; while the loop plays, the panel, the derivation and `qlab:state`
 * follow the frame on screen; no slider is narrower than 96 px; at 1280x720 the projected S³'s sphere
 * spans at least 40 % of the view's shorter side at every step.
 */
import { expect, test, type Page } from '@playwright/test';
import {
  drawnPixels,
  expectAsTypeset,
  expectFramed,
  expectLabelsApart,
  getState,
  openScene,
  readDerivation,
  sliderWidths,
  visibleLabelBoxes,
  watchConsole,
} from './helpers';

test.use({ viewport: { width: 1280, height: 720 } });

/** A loaded machine is slow: wait up to 2 min for the scene. */
const PATIENT = { timeout: 120_000 };

/** What each step claims, in `derived`. */
const CLAIMS: Record<number, { angleDeg: number; untwist: number; quaternion?: number[] }> = {
  1: { angleDeg: 120, untwist: 0 },
  2: { angleDeg: 120, untwist: 0 },
  3: { angleDeg: 360, untwist: 0, quaternion: [-1, 0, 0, 0] },
  4: { angleDeg: 720, untwist: 0, quaternion: [1, 0, 0, 0] },
  5: { angleDeg: 720, untwist: 1, quaternion: [1, 0, 0, 0] },
  6: { angleDeg: 120, untwist: 0 },
};

for (const step of [1, 2, 3, 4, 5, 6]) {
  test(`step ${step} opened by URL shows its figure, framed, labels apart`, async ({ page }) => {
    const consoleWatch = watchConsole(page);
    await openScene(page, `scene=double-cover&step=${step}&lang=en`, 'double-cover', PATIENT);
    const s = await getState(page);
    const claim = CLAIMS[step];
    expect(s.params.step).toBe(step);
    expect(s.derived.angleDeg, `step ${step}'s angle`).toBe(claim.angleDeg);
    expect(s.derived.untwist).toBe(claim.untwist);
    if (claim.quaternion) expect(s.derived.quaternion).toEqual(claim.quaternion);

    // Labels: no two of them overlap by more than 20 % of the smaller.
    const boxes = await visibleLabelBoxes(page);
    expect(boxes.length).toBeGreaterThan(4);
    expectLabelsApart(boxes, `step ${step}`);

    // The step's objects fill at least half of the view's shorter side, and nothing touches the edge.
    expectFramed(await drawnPixels(page));
    consoleWatch.expectNone();
  });
}

test('while the loop plays, a derivation line out of view waits, and is brought up to date when scrolled into view', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=double-cover&step=4&angle=0&lang=en', 'double-cover', PATIENT);
  // The θ of each line that shows it (the theorem's first, scrolled out of view above the loop's).
  const lines = () =>
    page.evaluate(() => {
      const side = document.querySelector('.side')!.getBoundingClientRect();
      return [...document.querySelectorAll<HTMLElement>('.deriv-line')].map((li) => {
        const r = li.getBoundingClientRect();
        const tex = li.querySelector('annotation')?.textContent ?? '';
        const m = /\\theta = \{(-?[\d.]+)\}\^\\circ/.exec(tex);
        return {
          inView: r.bottom > side.top && r.top < side.bottom,
          current: li.classList.contains('is-current'),
          deg: m ? Number(m[1]) : NaN,
        };
      });
    });
  const before = await lines();
  const theorem = before.findIndex((l) => Number.isFinite(l.deg));
  expect(theorem).toBeGreaterThanOrEqual(0);
  expect(before[theorem]).toMatchObject({ inView: false, current: false, deg: 0 });
  await page.getByRole('button', { name: /Play θ/ }).click();
  const liveDeg = async () =>
    Number(/θ = ([\d.]+)°/.exec((await page.locator('.dc-live').textContent()) ?? '')?.[1] ?? NaN);
  await expect.poll(liveDeg, PATIENT).toBeGreaterThan(40);
  // Out of view and not the step's: still the θ of before the loop, its TeX never built.
  expect((await lines())[theorem].deg).toBe(0);
  // Scrolled into view, it shows the frame's θ within a frame or two (the loop turns 80°/s).
  await page
    .locator('.deriv-line')
    .nth(theorem)
    .evaluate((li) => li.scrollIntoView({ block: 'center' }));
  await expect.poll(async () => (await lines())[theorem].deg).toBeGreaterThan(40);
  const shown = (await lines())[theorem].deg;
  expect(Math.abs(shown - (await liveDeg()))).toBeLessThanOrEqual(0.15 * 80 + 8);
  expectAsTypeset(await readDerivation(page));
  // Paused, every line (in view or not) has the stored angle.
  await page.getByRole('button', { name: 'Pause', exact: true }).first().click();
  await expect.poll(async () => (await getState(page)).params.angle).toBeGreaterThan(0);
  const stored = (await getState(page)).params.angle as number;
  await expect.poll(async () => (await lines())[theorem].deg).toBeCloseTo(stored, 1);
  expectAsTypeset(await readDerivation(page));
  consoleWatch.expectNone();
});

test('printed mid-loop, the derivation lines out of view show the frame too', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=double-cover&step=4&angle=0&lang=en', 'double-cover', PATIENT);
  // The theorem line's θ (out of view above the loop's line at this step).
  const theoremDeg = () =>
    page.evaluate(() => {
      const tex = document.querySelector('.deriv-line annotation')?.textContent ?? '';
      const m = /\\theta = \{(-?[\d.]+)\}\^\\circ/.exec(tex);
      return m ? Number(m[1]) : NaN;
    });
  expect(await theoremDeg()).toBe(0);
  await page.getByRole('button', { name: /Play θ/ }).click();
  await expect
    .poll(
      async () => Number(/θ = ([\d.]+)°/.exec((await page.locator('.dc-live').textContent()) ?? '')?.[1]),
      PATIENT,
    )
    .toBeGreaterThan(40);
  expect(await theoremDeg()).toBe(0);
  // Printing starts (beforeprint, then the page is laid out for paper at once, before any frame):
  // every line is written as it is now, in that same task.
  const printed = await page.evaluate(() => {
    window.dispatchEvent(new Event('beforeprint'));
    const tex = document.querySelector('.deriv-line annotation')?.textContent ?? '';
    const m = /\\theta = \{(-?[\d.]+)\}\^\\circ/.exec(tex);
    return m ? Number(m[1]) : NaN;
  });
  expect(printed).toBeGreaterThan(40);
  expectAsTypeset(await readDerivation(page));
  consoleWatch.expectNone();
});

test('while the loop plays, the panel, the derivation and qlab:state follow the frame', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=double-cover&angle=0&lang=en', 'double-cover', PATIENT);
  await page.getByRole('button', { name: /Play θ/ }).click();
  await page.waitForFunction(() => /θ = [1-9]/.test(document.querySelector('.dc-live')?.textContent ?? ''));
  // Read everything in one task: the panel's angle and q, and the derivation's θ (its TeX source).
  const read = () =>
    page.evaluate(() => {
      const live = document.querySelector('.dc-live')!.textContent!;
      const qRow = document.querySelector('.dc-rowQ td')!.textContent!;
      const tex = [...document.querySelectorAll('annotation')].map((a) => a.textContent ?? '').join(' ');
      const m = /\\theta = \{(-?[\d.]+)\}\^\\circ/.exec(tex);
      return { live, qRow, derivationDeg: m ? Number(m[1]) : NaN };
    });
  const first = await read();
  const panelDeg = Number(/θ = ([\d.]+)°/.exec(first.live)![1]);
  const state = await getState(page);
  // One throttle period (100 ms, at most 150 ms) of the loop's 80°/s, plus one frame's step (≤ 8°).
  const slack = 0.15 * 80 + 8;
  expect(Math.abs(first.derivationDeg - panelDeg)).toBeLessThanOrEqual(slack);
  expect(Math.abs((state.derived.angleDeg as number) - panelDeg)).toBeLessThanOrEqual(slack + 0.5 * 80);
  // The panel's q is the q of the panel's θ (not a stale one): q = (cos θ/2, 0, 0, sin θ/2).
  const q = /\(([^,]+), ([^,]+), ([^,]+), ([^)]+)\)/
    .exec(first.qRow)!
    .slice(1)
    .map((x) => Number(x.replace('−', '-')));
  const half = (panelDeg * Math.PI) / 360;
  expect(Math.abs(q[0] - Math.cos(half))).toBeLessThan(0.002);
  expect(Math.abs(q[3] - Math.sin(half))).toBeLessThan(0.002);

  // The loop turns signs over (q's and R_q's entries): the numbers written in place, signs included,
  // read as KaTeX typesets each line's TeX.
  for (let i = 0; i < 4; i++) {
    expectAsTypeset(await readDerivation(page));
    await page.waitForTimeout(350);
  }

  // Paused, all three say the same angle.
  await page.getByRole('button', { name: 'Pause', exact: true }).first().click();
  await expect.poll(async () => (await getState(page)).params.angle).toBeGreaterThan(0);
  const stored = (await getState(page)).params.angle as number;
  await expect.poll(async () => (await read()).derivationDeg).toBeCloseTo(stored, 1);
  await expect(page.locator('.dc-live')).toHaveText(new RegExp(`θ = ${Math.round(stored * 10) / 10}°`));
  consoleWatch.expectNone();
});

test('no slider of the page is narrower than 96 px', async ({ page }) => {
  for (const size of [
    { width: 1280, height: 720 },
    { width: 1024, height: 768 },
    { width: 390, height: 844 },
  ]) {
    await page.setViewportSize(size);
    await openScene(page, 'scene=double-cover&lang=en', 'double-cover', PATIENT);
    const widths = await sliderWidths(page);
    expect(widths.length).toBeGreaterThan(0);
    for (const w of widths) expect(w, `a slider at ${size.width}x${size.height}`).toBeGreaterThanOrEqual(96);
  }
});

/**
 * The width of the sphere of pure unit quaternions as drawn, in canvas pixels: the widest row of its
 * fill (neutral pixels a little darker than the background, over the left 70 % of the canvas, where
 * the frame stands; the bench on the right is left out), the labels hidden, the canvas's edge left
 * out. The coloured axes do not count, nor the sphere's outline, far darker than its fill.
 */
async function sphereWidth(page: Page): Promise<{ width: number; shorter: number }> {
  await page.addStyleTag({ content: '.qlab-labels { visibility: hidden !important; }' });
  const png = await page.locator('canvas.qlab-canvas').first().screenshot();
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d', { willReadFrequently: true })!;
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    // The view's border and its shade run round the canvas's edge: the background is read inside.
    const EDGE = 6;
    const k = 4 * (2 * EDGE * c.width + 2 * EDGE);
    const bg = (d[k] + d[k + 1] + d[k + 2]) / 3;
    let widest = 0;
    for (let y = EDGE; y < c.height - EDGE; y++) {
      let first = -1;
      let last = -1;
      for (let x = EDGE; x < 0.7 * c.width; x++) {
        const i = 4 * (y * c.width + x);
        const hi = Math.max(d[i], d[i + 1], d[i + 2]);
        const lo = Math.min(d[i], d[i + 1], d[i + 2]);
        const darker = bg - (d[i] + d[i + 1] + d[i + 2]) / 3;
        if (hi - lo < 12 && darker >= 4 && darker <= 60) {
          if (first < 0) first = x;
          last = x;
        }
      }
      if (first >= 0) widest = Math.max(widest, last - first + 1);
    }
    return { width: widest, shorter: Math.min(c.width, c.height) };
  }, png.toString('base64'));
}

test('at 1280x720 the sphere of the projected S³ spans at least 40 % of the view’s shorter side, at every step', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  for (const step of [1, 2, 3, 4, 5, 6]) {
    await openScene(page, `scene=double-cover&step=${step}&lang=en&theme=light`, 'double-cover', PATIENT);
    const { width, shorter } = await sphereWidth(page);
    expect(width / shorter, `step ${step}: ${width} of ${shorter} px`).toBeGreaterThanOrEqual(0.4);
    // Not the whole view either: the measure finds the sphere, not a band across the canvas.
    expect(width / shorter, `step ${step}`).toBeLessThan(0.6);
  }
  consoleWatch.expectNone();
});

/** The side panel's display formulas that need sideways scrolling: `title: scrollWidth > clientWidth`. */
function overflowingFormulas(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.deriv-math .katex-display')]
      .filter((el) => el.scrollWidth > el.clientWidth + 1)
      .map(
        (el) =>
          `${el.closest('.deriv-line')?.querySelector('.deriv-title')?.textContent ?? ''}: ${el.scrollWidth} > ${el.clientWidth}`,
      ),
  );
}

test('at 1280x720 no display formula of the side panel needs sideways scrolling, in either language', async ({
  page,
}) => {
  test.setTimeout(600_000);
  const consoleWatch = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  // The steps' own figures, and an angle whose numbers are long (every matrix entry has digits).
  const queries = [1, 2, 3, 4, 5, 6].map((step) => `step=${step}`);
  queries.push('step=2&angle=137.37&axis=1,2,3', 'step=5&angle=720&untwist=0.37');
  for (const lang of ['en', 'es'])
    for (const q of queries) {
      await openScene(page, `scene=double-cover&${q}&lang=${lang}`, 'double-cover', PATIENT);
      expect(await overflowingFormulas(page), `${q} ${lang}`).toEqual([]);
    }
  consoleWatch.expectNone();
});
