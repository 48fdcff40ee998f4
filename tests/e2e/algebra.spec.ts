/**
 * Scene `algebra` in a real Chromium. Step 1 is the scene's first page: p, q and pq drawn with the
 * i, j, k axes and the Hamilton product in KaTeX. The numbers the page reports are compared with
 * src/math computed here, in Node.
 */
import { expect, test, type Page } from '@playwright/test';
import { leftMatrix, mul, normalize, rightMatrix } from '../../src/math';
import {
  drawnPixels,
  expectDrawn,
  expectFormulas,
  getState,
  maxAbsDiff,
  openScene,
  setState,
  watchConsole,
  type QlabState,
} from './helpers';

test.use({ viewport: { width: 900, height: 600 } });

test('the first page: p, q and pq in the view, i, j, k axes, the Hamilton product, KaTeX fonts from the build', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&step=1&lang=en', 'algebra');
  await expectDrawn(page, 2000);
  await expectFormulas(page);
  // The Hamilton product, as TeX (KaTeX keeps the source in its MathML annotation).
  const tex = await page.locator('.deriv-math annotation').allTextContents();
  expect(tex.some((t) => /p_0 q_0 - .*\\cdot.*\\times/.test(t))).toBe(true);
  // Axis labels i, j, k in the view.
  await expect(page.locator('.qlab-label', { hasText: /^i$/ })).toHaveCount(1);
  await expect(page.locator('.qlab-label', { hasText: /^k$/ })).toHaveCount(1);
  await page.waitForFunction(() =>
    [...document.fonts].some((f) => f.status === 'loaded' && /KaTeX/.test(f.family)),
  );
  const fonts = await page.evaluate(() => ({
    loaded: [...document.fonts].filter((f) => f.status === 'loaded').map((f) => f.family),
    urls: performance
      .getEntriesByType('resource')
      .map((e) => e.name)
      .filter((n) => /KaTeX.*\.(woff2?|ttf)/.test(n)),
    origin: location.origin,
  }));
  expect(fonts.loaded.filter((f) => /KaTeX/.test(f)).length).toBeGreaterThan(0);
  expect(fonts.urls.length).toBeGreaterThan(0);
  for (const u of fonts.urls) expect(new URL(u).origin).toBe(fonts.origin);
  consoleWatch.expectNone();
});

test('the products, matrices and polar form reported match src/math; the table picks a pair', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  const p = [1, 2, 0, -1] as const;
  const q = [0.5, -1, 2, 0.25] as const;
  await openScene(page, `scene=algebra&p=${p.join(',')}&q=${q.join(',')}&step=8&lang=en`, 'algebra');
  const s = await getState(page);
  expect(s.derived.pq).toEqual([...mul(p, q)]);
  expect(s.derived.qp).toEqual([...mul(q, p)]);
  expect(s.derived.Lq).toEqual([...leftMatrix(q)]);
  expect(s.derived.Dq).toEqual([...rightMatrix(q)]);
  expect(maxAbsDiff(s.derived.quaternion as number[], [...normalize(q)])).toBeLessThan(1e-15);
  // The live matrices are on the page: L_q's entries appear in the formula.
  await expect(page.locator('.deriv-line.is-current .katex').first()).toBeVisible();
  // Step 7: the table's buttons set u1, u2 and the URL.
  await setState(page, { step: 7 });
  const cell = page.locator('.algebra-table button[data-u1="k"][data-u2="j"]');
  await expect(cell).toHaveText('−i');
  await cell.click();
  await expect(cell).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => new URL(page.url()).searchParams.get('u1')).toBe('k');
  expect(new URL(page.url()).searchParams.get('u2')).toBe('j');
  const after = await getState(page);
  expect((after.derived.unitProduct as { product: string }).product).toBe('−i');
  await expect(page.locator('.deriv-line.is-current annotation')).toContainText('-');
  consoleWatch.expectNone();
});

test('a zero q from the URL falls back to the default with a notice; the erratum notes are shown', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&q=0,0,0,0&step=9&lang=en', 'algebra');
  await expect(page.locator('.notice')).toContainText('“q”');
  expect((await getState(page)).params.q).toEqual([1, 0, 1, 1]);
  await expect(page.locator('.deriv-erratum').first()).toContainText('R̂');
  await expect(page.locator('.deriv-erratum', { hasText: 'shear' })).toHaveCount(1);
  await setState(page, { step: 6 });
  await expect(page.locator('.deriv-erratum:visible')).toContainText('a₀');
  consoleWatch.expectNone();
});

/** What each step opened with only `step=N` must show: its preset's numbers and its labels. */
const STEP_CLAIMS: Record<number, { labels: RegExp[]; check?: (s: QlabState) => void }> = {
  1: { labels: [/^p \(p₀ = 0\.5\)$/, /^q \(q₀ = 1\)$/, /^pq \(scalar part 0\.5\)$/] },
  2: { labels: [/^x$/, /^y$/, /^x \+ y$/] },
  3: { labels: [/^n$/, /^θ = 109\.5°$/] },
  4: { labels: [/^x$/, /^y$/, /^x×y$/, /^pq$/, /^qp$/] },
  5: { labels: [/^x$/, /^y$/] },
  6: {
    labels: [/^x$/, /^y$/, /^x×y$/],
    check: (s) => {
      // Pure p and q: pq = (−x·y, x×y), property (6).
      expect(s.params.p).toEqual([0, 1, 0, 0]);
      expect(s.params.q).toEqual([0, 0.5, 1, 1]);
      expect(s.derived.pq).toEqual([-0.5, 0, -1, 1]);
    },
  },
  7: {
    labels: [/^i$/, /^j$/, /^ij = k$/],
    check: (s) => expect((s.derived.unitProduct as { product: string }).product).toBe('k'),
  },
  8: { labels: [/^x$/, /^y$/, /^pq$/, /^qp$/] },
  9: { labels: [/^n$/, /^θ = 109\.5°$/, /^x$/, /^q x q⁻¹$/] },
};

/** The visible labels' boxes and texts. */
function visibleLabels(page: Page): Promise<{ text: string; x: number; y: number; w: number; h: number }[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.qlab-label')]
      .filter((el) => {
        const st = getComputedStyle(el);
        const r = el.getBoundingClientRect();
        return st.display !== 'none' && st.visibility !== 'hidden' && r.width > 0 && el.textContent !== '';
      })
      .map((el) => {
        const r = el.getBoundingClientRect();
        return { text: el.textContent ?? '', x: r.x, y: r.y, w: r.width, h: r.height };
      }),
  );
}

/** The extent (w × h) of the canvas' pixels that differ from its background (its top-left pixel). */
async function drawnBox(page: Page): Promise<{ w: number; h: number; width: number; height: number }> {
  const p = await drawnPixels(page, { background: 'corner', threshold: 60, edge: 0 });
  return { w: p.x1 - p.x0 + 1, h: p.y1 - p.y0 + 1, width: p.w, height: p.h };
}

test.describe('every step opened by its URL alone', () => {
  test.use({ viewport: { width: 1280, height: 720 } });
  test('says and draws what its title claims, labels apart and inside the view, the figure filling it', async ({
    page,
  }) => {
    test.setTimeout(240_000);
    const consoleWatch = watchConsole(page);
    for (let step = 1; step <= 9; step++) {
      await openScene(page, `scene=algebra&step=${step}&lang=en`, 'algebra');
      const s = await getState(page);
      if (step !== 6 && step !== 7) {
        expect(s.params.p, `step ${step}`).toEqual([0.5, 1, 0, 0]);
        expect(s.params.q, `step ${step}`).toEqual([1, 0, 1, 1]);
      }
      STEP_CLAIMS[step].check?.(s);
      // The body's turn and the camera's glide end; the labels are placed.
      await page.waitForTimeout(1600);
      const labels = await visibleLabels(page);
      for (const re of STEP_CLAIMS[step].labels)
        expect(
          labels.some((l) => re.test(l.text)),
          `step ${step}: a label ${re} among ${labels.map((l) => l.text).join(' | ')}`,
        ).toBe(true);
      const view = await page.locator('canvas.qlab-canvas').first().boundingBox();
      for (const a of labels) {
        expect(a.x, `step ${step} “${a.text}” inside the view`).toBeGreaterThanOrEqual(view!.x - 1);
        expect(a.y).toBeGreaterThanOrEqual(view!.y - 1);
        expect(a.x + a.w).toBeLessThanOrEqual(view!.x + view!.width + 1);
        expect(a.y + a.h).toBeLessThanOrEqual(view!.y + view!.height + 1);
        for (const b of labels) {
          if (a === b) continue;
          const ox = Math.max(0, Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x));
          const oy = Math.max(0, Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y));
          const smaller = Math.min(a.w * a.h, b.w * b.h);
          expect(ox * oy, `step ${step}: “${a.text}” over “${b.text}”`).toBeLessThanOrEqual(0.2 * smaller);
        }
      }
      const box = await drawnBox(page);
      const shorter = Math.min(box.width, box.height);
      expect(Math.max(box.w, box.h), `step ${step}: the figure's extent`).toBeGreaterThanOrEqual(
        0.5 * shorter,
      );
    }
    consoleWatch.expectNone();
  });
});

test('a step reached by a message glides p and q to its preset; the labels, the derivation and qlab:state follow the frame', async ({
  page,
  baseURL,
}) => {
  test.setTimeout(120_000);
  // Embedded, so that the page tells its host every live frame (qlab:state with the frame's values).
  await page.setContent(
    `<iframe id="f" style="width:1000px;height:640px" src="${baseURL}?scene=algebra&p=1.5,1,0,0&q=1,0,1,1&step=2&lang=en&embed=1"></iframe>`,
  );
  await page.evaluate(() => {
    const w = window as unknown as { __states: number[] };
    w.__states = [];
    window.addEventListener('message', (e) => {
      const d = e.data as { type?: string; params?: { p?: number[] } };
      if (d?.type === 'qlab:state' && d.params?.p) w.__states.push(d.params.p[0]);
    });
  });
  const frame = page.frameLocator('#f');
  await expect(frame.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra');
  const inner = page.frames().find((f) => f.url().includes('scene=algebra'))!;
  // Step 1's preset sets p back to (0.5, (1, 0, 0)): p₀ glides from 1.5 to 0.5.
  await page.evaluate(() =>
    (document.getElementById('f') as HTMLIFrameElement).contentWindow!.postMessage(
      { type: 'qlab:set-state', params: { step: 1 } },
      '*',
    ),
  );
  const samples: { state: number; label: number; tex: string }[] = [];
  for (let i = 0; i < 60; i++) {
    const seen = await inner.evaluate(() => {
      const label = [...document.querySelectorAll('.qlab-label')]
        .map((el) => el.textContent ?? '')
        .find((t) => t.startsWith('p (p₀ = '));
      const tex = [...document.querySelectorAll('.deriv-math annotation')]
        .map((a) => a.textContent)
        .join(' ');
      return { label: label ? Number(label.slice(8, -1).replace('−', '-')) : NaN, tex };
    });
    const states = await page.evaluate(() => (window as unknown as { __states: number[] }).__states);
    samples.push({ state: states[states.length - 1], ...seen });
    if (seen.label === 0.5 && i > 2) break;
    await page.waitForTimeout(30);
  }
  const during = samples.filter((s) => s.label > 0.5 && s.label < 1.5);
  expect(during.length, 'frames seen during the glide').toBeGreaterThan(0);
  // p₀ moves at most 1 · 1.5 / 0.7 s per second (smoothstep): about 0.32 in 150 ms. The view's
  // label, the derivation and the host's qlab:state agree within that.
  for (const s of during) {
    const m = /p &= (-?[\d.]+) /.exec(s.tex);
    expect(m, s.tex).not.toBeNull();
    expect(Math.abs(Number(m![1]) - s.label), 'derivation vs view').toBeLessThan(0.35);
    expect(Math.abs(s.state - s.label), 'qlab:state vs view').toBeLessThan(0.35);
  }
  const states = await page.evaluate(() => (window as unknown as { __states: number[] }).__states);
  expect(
    states.some((p0) => p0 > 0.5 && p0 < 1.5),
    'live frames told to the host',
  ).toBe(true);
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { __states: number[] }).__states.at(-1)))
    .toBe(0.5);
  await expect(frame.locator('.qlab-label', { hasText: /^p \(p₀ = 0\.5\)$/ })).toHaveCount(1);
  await expect(frame.locator('.deriv-math annotation', { hasText: 'p &= 0.5 +' })).toHaveCount(1);
});
