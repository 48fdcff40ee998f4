/**
 * The slerp scene's steps: each step opened by URL with only `step=N` shows its own figure
 * (its preset; the S³ in a panel of the view at steps 2 and 4, at least 40 % of the view's height;
 * the step's chart in the view at steps 3 and 5, visible without scrolling at 1280x720); the drawn
 * bodies fill at least half of their part's shorter side; labels do not overlap; while playing, the
 * panel and the derivation show the frame's t.
 */
import { expect, test, type Page } from '@playwright/test';
import { PARAMS, STEPS } from '../../src/scenes/slerp/params';
import { drawnPixels, getState, openScene, watchConsole } from './helpers';

type Box = { x: number; y: number; width: number; height: number };

/** Bounding box (in page pixels) of the pixels of `rect` that differ from the background colour. */
async function drawnBox(page: Page, rect: Box): Promise<Box | null> {
  const p = await drawnPixels(page, { clip: rect, background: 'corner', threshold: 40, edge: 0 });
  return p.x1 < p.x0
    ? null
    : { x: rect.x + p.x0, y: rect.y + p.y0, width: p.x1 - p.x0 + 1, height: p.y1 - p.y0 + 1 };
}

/** The visible labels' boxes, and the worst overlap of two of them as a share of the smaller. */
async function worstLabelOverlap(page: Page): Promise<number> {
  const boxes = await page.$$eval('.qlab-label', (els) =>
    els
      .filter((e) => getComputedStyle(e).visibility !== 'hidden' && (e as HTMLElement).offsetWidth > 0)
      .map((e) => {
        const r = e.getBoundingClientRect();
        return { x: r.x, y: r.y, w: r.width, h: r.height };
      })
      .filter((r) => r.w > 0 && r.h > 0),
  );
  let worst = 0;
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i];
      const b = boxes[j];
      const ox = Math.max(0, Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x));
      const oy = Math.max(0, Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y));
      worst = Math.max(worst, (ox * oy) / Math.min(a.w * a.h, b.w * b.h));
    }
  return worst;
}

for (const [i, spec] of STEPS.entries()) {
  const step = i + 1;
  test(`step ${step} opened by URL with only step=${step} shows its own figure`, async ({ page }) => {
    test.setTimeout(180_000);
    const con = watchConsole(page);
    await page.setViewportSize({ width: 1280, height: 720 });
    await openScene(page, `scene=slerp&step=${step}`, 'slerp');
    await page.waitForTimeout(1500);
    const st = await getState(page);
    for (const [name, value] of Object.entries(spec.preset ?? {}))
      expect(st.params[name], name).toEqual(value);
    expect(st.derived.s3Panel).toBe(step === 2 || step === 4);
    expect(st.derived.chart).toBe(['none', 'circle', 'speed', 'circle', 'precision'][i]);
    const view = (await page.locator('.view').boundingBox())!;
    const region = page.locator('.slerp-region');
    let bodies: Box = view;
    if (step === 1) await expect(region).toBeHidden();
    else {
      await expect(region).toBeVisible();
      const r = (await region.boundingBox())!;
      expect(r.height).toBeGreaterThanOrEqual(0.4 * view.height - 1);
      await expect(region).toHaveAttribute('data-mode', step === 2 || step === 4 ? 's3' : 'chart');
      if (step === 3 || step === 5) {
        // The step's chart, in the view: all of it on screen without scrolling.
        const chart = region.locator(
          step === 3 ? '.slerp-speed svg.qlab-plot-svg' : '.slerp-precision svg.qlab-plot-svg',
        );
        const c = (await chart.boundingBox())!;
        expect(c.height).toBeGreaterThan(100);
        expect(c.y).toBeGreaterThanOrEqual(0);
        expect(c.y + c.height).toBeLessThanOrEqual(720);
        // The legend at the body text's size, not larger.
        const legend = await region
          .locator('.qlab-plot-legend li')
          .first()
          .evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
        const body = await page.evaluate(() => parseFloat(getComputedStyle(document.body).fontSize));
        expect(legend).toBeLessThanOrEqual(body);
      } else {
        // The S³'s labels are in the panel of the S³ (its point 1; the panel leaves out "−1 at
        // infinity", which SLERP never reaches).
        await expect(region.locator('.qlab-label', { hasText: /^1$/ })).toBeVisible();
      }
      // The bodies' part of the view: the rest.
      bodies =
        r.x > view.x + 1
          ? { x: view.x, y: view.y, width: r.x - view.x, height: view.height }
          : { x: view.x, y: view.y, width: view.width, height: r.y - view.y };
    }
    // The bodies fill at least half of their part's shorter side.
    const drawn = (await drawnBox(page, {
      x: bodies.x + 2,
      y: bodies.y + 2,
      width: bodies.width - 4,
      height: bodies.height - 4,
    }))!;
    expect(Math.max(drawn.width, drawn.height)).toBeGreaterThanOrEqual(
      0.5 * Math.min(bodies.width, bodies.height),
    );
    expect(await worstLabelOverlap(page)).toBeLessThanOrEqual(0.2);
    // No slider of the page narrower than 96 px.
    const widths = await page.$$eval('.side input[type="range"]', (els) =>
      els.filter((e) => (e as HTMLElement).offsetParent !== null).map((e) => e.getBoundingClientRect().width),
    );
    for (const w of widths) expect(w).toBeGreaterThanOrEqual(96);
    con.expectNone();
  });
}

test('while playing, the panel, the derivation and qlab:state show the frame on screen', async ({ page }) => {
  test.setTimeout(180_000);
  const con = watchConsole(page);
  await page.setViewportSize({ width: 1280, height: 720 });
  await openScene(page, 'scene=slerp&step=3&t=0&compare=all&play=1&speed=0.5', 'slerp');
  // Read the panel's t and the derivation's t in one go, several times while it plays.
  let checked = 0;
  for (let k = 0; k < 6; k++) {
    await page.waitForTimeout(700);
    const [panelT, derivT] = await page.evaluate(() => {
      const p = document.querySelector('.slerp-t')?.textContent ?? '';
      const d = document.querySelector('.derivation')?.textContent ?? '';
      const m = /Angular speed at t = ([\d.]+)/.exec(d);
      return [Number(p.replace('t = ', '')), m ? Number(m[1]) : NaN];
    });
    expect(Number.isFinite(panelT)).toBe(true);
    // The derivation follows within one throttle period (150 ms at 0.125 per second: 0.02 in t),
    // plus the rounding of both readouts (0.005 each) and the time between two frames here.
    expect(Math.abs(panelT - derivT), `${panelT} ${derivT}`).toBeLessThanOrEqual(0.06);
    if (panelT > 0) checked++;
  }
  expect(checked).toBeGreaterThan(0);
  // Paused: qlab:state holds the frame's t, as the panel shows it.
  await page.locator('.slerp-play').click();
  await expect(page.locator('.slerp-play')).toHaveAttribute('aria-pressed', 'false');
  const st = await getState(page);
  const panelT = Number((await page.locator('.slerp-t').textContent())!.replace('t = ', ''));
  expect(Math.abs((st.params.t as number) - panelT)).toBeLessThanOrEqual(0.006);
  expect(st.params.play).toBe(false);
  expect(PARAMS.t.max).toBe(1);
  con.expectNone();
});
