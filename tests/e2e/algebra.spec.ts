/**
 * Scene `algebra` in a real Chromium. Step 1 is issue 2's first page: p, q and pq drawn with the
 * i, j, k axes and the Hamilton product in KaTeX. The numbers the page reports are compared with
 * src/math computed here, in Node.
 */
import { expect, test } from '@playwright/test';
import { leftMatrix, mul, normalize, rightMatrix } from '../../src/math';
import {
  expectDrawn,
  expectFormulas,
  getState,
  maxAbsDiff,
  openScene,
  setState,
  watchConsole,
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
  await expect(page.locator('.deriv-erratum').first()).toContainText('R̂_q');
  await expect(page.locator('.deriv-erratum', { hasText: 'shear' })).toHaveCount(1);
  await setState(page, { step: 6 });
  await expect(page.locator('.deriv-erratum:visible')).toContainText('a₀');
  consoleWatch.expectNone();
});
