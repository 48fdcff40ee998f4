/**
 * Scene `double-cover`, issue 12 in a real Chromium: each step opened by a URL with only `step=N`
 * shows its figure (the state says so), its labels do not pile up, its objects fill the view and
 * are not cut by the canvas edge; while the loop plays, the panel, the derivation and `qlab:state`
 * follow the frame on screen; no slider is narrower than 96 px.
 */
import { expect, test, type Page } from '@playwright/test';
import { getState, watchConsole } from './helpers';

test.use({ viewport: { width: 1280, height: 720 } });

/** Opens `./?query` and waits until the scene is mounted and drawn (patient: a loaded machine is slow). */
async function openScene(page: Page, query: string, sceneId: string): Promise<void> {
  await page.goto(`./?${query}`);
  await page.waitForFunction((id) => document.documentElement.dataset.qlabReady === id, sceneId, {
    timeout: 120_000,
  });
}

/** What each step claims, in `derived`. */
const CLAIMS: Record<number, { angleDeg: number; untwist: number; quaternion?: number[] }> = {
  1: { angleDeg: 120, untwist: 0 },
  2: { angleDeg: 120, untwist: 0 },
  3: { angleDeg: 360, untwist: 0, quaternion: [-1, 0, 0, 0] },
  4: { angleDeg: 720, untwist: 0, quaternion: [1, 0, 0, 0] },
  5: { angleDeg: 720, untwist: 1, quaternion: [1, 0, 0, 0] },
  6: { angleDeg: 120, untwist: 0 },
};

/** The boxes of the labels one can see over the view. */
async function labelBoxes(
  page: Page,
): Promise<{ text: string; x: number; y: number; w: number; h: number }[]> {
  return page.evaluate(() => {
    const canvas = document.querySelector('canvas.qlab-canvas')!.getBoundingClientRect();
    return [...document.querySelectorAll<HTMLElement>('.qlab-label')]
      .filter((el) => {
        const s = getComputedStyle(el);
        const r = el.getBoundingClientRect();
        return (
          el.textContent!.trim() !== '' &&
          s.display !== 'none' &&
          s.visibility !== 'hidden' &&
          r.width > 0 &&
          r.right > canvas.left &&
          r.left < canvas.right &&
          r.bottom > canvas.top &&
          r.top < canvas.bottom
        );
      })
      .map((el) => {
        const r = el.getBoundingClientRect();
        return { text: el.textContent!, x: r.left, y: r.top, w: r.width, h: r.height };
      });
  });
}

/** The bounding box of the canvas pixels that differ from its background, and the canvas size. */
async function drawnBox(
  page: Page,
): Promise<{ x0: number; y0: number; x1: number; y1: number; w: number; h: number }> {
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
    // The background is the most common colour; a frame of EDGE pixels (the view's rounded border)
    // is left out of the scan.
    const counts = new Map<number, number>();
    for (let i = 0; i < d.length; i += 4) {
      const key = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
    let bgKey = 0;
    let best = -1;
    for (const [k, n] of counts) if (n > best) [bgKey, best] = [k, n];
    const bg = [(bgKey >> 16) & 255, (bgKey >> 8) & 255, bgKey & 255];
    const EDGE = 4;
    let x0 = c.width;
    let y0 = c.height;
    let x1 = -1;
    let y1 = -1;
    for (let y = EDGE; y < c.height - EDGE; y++)
      for (let x = EDGE; x < c.width - EDGE; x++) {
        const i = 4 * (y * c.width + x);
        if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 30) {
          if (x < x0) x0 = x;
          if (x > x1) x1 = x;
          if (y < y0) y0 = y;
          if (y > y1) y1 = y;
        }
      }
    return { x0, y0, x1, y1, w: c.width, h: c.height };
  }, png.toString('base64'));
}

for (const step of [1, 2, 3, 4, 5, 6]) {
  test(`step ${step} opened by URL shows its figure, framed, labels apart`, async ({ page }) => {
    const consoleWatch = watchConsole(page);
    await openScene(page, `scene=double-cover&step=${step}&lang=en`, 'double-cover');
    const s = await getState(page);
    const claim = CLAIMS[step];
    expect(s.params.step).toBe(step);
    expect(s.derived.angleDeg, `step ${step}'s angle`).toBe(claim.angleDeg);
    expect(s.derived.untwist).toBe(claim.untwist);
    if (claim.quaternion) expect(s.derived.quaternion).toEqual(claim.quaternion);

    // Labels: no two of them overlap by more than 20 % of the smaller.
    const boxes = await labelBoxes(page);
    expect(boxes.length).toBeGreaterThan(4);
    for (let i = 0; i < boxes.length; i++)
      for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i];
        const b = boxes[j];
        const ox = Math.max(0, Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x));
        const oy = Math.max(0, Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y));
        const smaller = Math.min(a.w * a.h, b.w * b.h);
        expect(ox * oy, `“${a.text}” over “${b.text}” at step ${step}`).toBeLessThanOrEqual(0.2 * smaller);
      }

    // The step's objects fill at least half of the view's shorter side, and nothing touches the edge.
    const box = await drawnBox(page);
    const shorter = Math.min(box.w, box.h);
    expect(Math.max(box.x1 - box.x0, box.y1 - box.y0)).toBeGreaterThanOrEqual(0.5 * shorter);
    expect(box.x0, 'cut at the left edge').toBeGreaterThan(4);
    expect(box.y0, 'cut at the top edge').toBeGreaterThan(4);
    expect(box.x1, 'cut at the right edge').toBeLessThan(box.w - 5);
    expect(box.y1, 'cut at the bottom edge').toBeLessThan(box.h - 5);
    consoleWatch.expectNone();
  });
}

test('while the loop plays, the panel, the derivation and qlab:state follow the frame', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=double-cover&angle=0&lang=en', 'double-cover');
  await page.getByRole('button', { name: /Play θ/ }).click();
  await page.waitForFunction(() => /θ = [1-9]/.test(document.querySelector('.dc-live')?.textContent ?? ''));
  // Read everything in one task: the panel's angle and q, and the derivation's θ (its TeX source).
  const read = () =>
    page.evaluate(() => {
      const live = document.querySelector('.dc-live')!.textContent!;
      const qRow = document.querySelector('.dc-rowQ td')!.textContent!;
      const tex = [...document.querySelectorAll('annotation')].map((a) => a.textContent ?? '').join(' ');
      const m = /\\theta = (-?[\d.]+)\^\\circ/.exec(tex);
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
    await openScene(page, 'scene=double-cover&lang=en', 'double-cover');
    const widths = await page
      .locator('input[type="range"]')
      .evaluateAll((els) =>
        els.filter((e) => (e as HTMLElement).offsetParent).map((e) => e.getBoundingClientRect().width),
      );
    expect(widths.length).toBeGreaterThan(0);
    for (const w of widths) expect(w, `a slider at ${size.width}x${size.height}`).toBeGreaterThanOrEqual(96);
  }
});
