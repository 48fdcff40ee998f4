/**
 * Scene `gimbal`, issue 12 in a real Chromium: each step opened by a URL with only `step=N` shows
 * its figure (the state says so: step 3 near the lock, step 4 at it), its labels do not pile up, its
 * objects fill the view and are not cut by the canvas edge; while "Go to the lock" plays, the panel,
 * the derivation and `qlab:state` show the frame's middle angle; no slider is narrower than 96 px
 * and the order menu stays inside the side panel.
 */
import { expect, test, type Page } from '@playwright/test';
import { getState, watchConsole } from './helpers';

test.use({ viewport: { width: 1280, height: 720 } });

/** Opens `./?query` and waits until the scene is mounted and drawn (patient: a loaded machine is slow). */
async function openScene(page: Page, query: string): Promise<void> {
  await page.goto(`./?${query}`);
  await page.waitForFunction(() => document.documentElement.dataset.qlabReady === 'gimbal', undefined, {
    timeout: 120_000,
  });
}

/** What each step claims, in `derived`. */
const CLAIMS: Record<number, { pitch: number; gimbalLock: boolean; nearLock: boolean }> = {
  1: { pitch: 40, gimbalLock: false, nearLock: false },
  2: { pitch: 40, gimbalLock: false, nearLock: false },
  3: { pitch: 82, gimbalLock: false, nearLock: true },
  4: { pitch: 90, gimbalLock: true, nearLock: true },
  5: { pitch: 90, gimbalLock: true, nearLock: true },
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

for (const step of [1, 2, 3, 4, 5]) {
  test(`step ${step} opened by URL shows its figure, framed, labels apart`, async ({ page }) => {
    const consoleWatch = watchConsole(page);
    await openScene(page, `scene=gimbal&step=${step}&lang=en`);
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
    const boxes = await labelBoxes(page);
    expect(boxes.length).toBeGreaterThan(5);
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

test('while "Go to the lock" plays, the panel, the derivation and qlab:state show the frame', async ({
  page,
}) => {
  test.setTimeout(300_000);
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=gimbal&yaw=10&pitch=0&roll=-40&lang=en');
  await page.locator('canvas.qlab-canvas').scrollIntoViewIfNeeded();
  await page.getByRole('button', { name: /Go to the lock/ }).click();
  // Read the panel's and the derivation's middle angle in one task, then the state.
  const read = () =>
    page.evaluate(() => {
      const status = document.querySelector('[data-testid="gimbal-status"]')!.textContent!;
      const tex = [...document.querySelectorAll('annotation')].map((a) => a.textContent ?? '').join(' ');
      const p = /Middle angle φ = (−?[\d.]+)°/.exec(status);
      const d = /\\varphi = (-?[\d.]+)\^\\circ/.exec(tex);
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
    await openScene(page, 'scene=gimbal&lang=en');
    const widths = await page
      .locator('input[type="range"]')
      .evaluateAll((els) =>
        els.filter((e) => (e as HTMLElement).offsetParent).map((e) => e.getBoundingClientRect().width),
      );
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
