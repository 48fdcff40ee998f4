/**
 * Malformed and hostile input: each query string below gives the defaults, a visible notice, a
 * mounted and drawn scene, no console error, and no markup or script of its own in the page.
 */
import { expect, test, type Page } from '@playwright/test';
import { getState, setState, watchConsole } from './helpers';

const PWN = 'window.__pwned=1';
const LONG = 'x'.repeat(10_000);

const QUERIES: string[] = [
  `scene=<script>${PWN}</script>`,
  `scene=algebra&p=<img src=x onerror=${PWN}>`,
  `scene=javascript:${PWN}`,
  'scene=algebra&q=javascript:alert(1)',
  `scene=algebra&theme="><svg onload=${PWN}>`,
  `scene=algebra&lang=<b onmouseover=${PWN}>es</b>`,
  `%3Cscript%3E${encodeURIComponent(PWN)}%3C%2Fscript%3E=1`,
  'scene=algebra&p=1e400,0,0,0',
  'scene=algebra&p=NaN,0,0,0',
  'scene=algebra&p=Infinity,1,1,1',
  'scene=algebra&q=0,0,0,0',
  'scene=algebra&q=1e-320,0,0,0',
  'scene=algebra&q=0,0,0',
  'scene=algebra&q=1,2,3,4,5',
  'scene=algebra&p=0x10,0,0,0',
  'scene=algebra&p=9e9,0,0,0',
  'scene=algebra&step=-1',
  'scene=algebra&step=1.5',
  'scene=algebra&step=99999999999',
  'scene=nonexistent',
  'scene=algebra&lang=xx',
  'scene=algebra&theme=neon',
  'scene=algebra&embed=2',
  `scene=algebra&p=${LONG}`,
  `scene=algebra&${LONG}=1`,
  'scene=algebra&p=1,0,0,0&p=0,1,0,0',
  'scene=algebra&scene=reflections',
  'scene=%E0%A4%A&p=%ZZ,%',
  'scene=algebra&u1=__proto__&u2=toString',
  'scene=algebra&__proto__[polluted]=1&constructor[prototype][polluted]=1',
  'scene=algebra&q=1,1,1,1%00',
  'scene=algebra&p=%F0%9F%92%A9,1,1,1',
];

async function expectClean(page: Page, query: string): Promise<void> {
  const bad = await page.evaluate(() => ({
    pwned: (window as unknown as { __pwned?: unknown }).__pwned,
    polluted: ({} as Record<string, unknown>).polluted,
    handlers: document.querySelectorAll('[onerror], [onload], [onmouseover]').length,
    // The page's own SVG (KaTeX's, the label layer's leader lines) is not injected markup.
    injected: document.querySelectorAll(
      'body img, body svg:not(.katex svg):not(.qlab-leaders), body script, body iframe, b',
    ).length,
    scripts: [...document.scripts].filter((s) => !s.src || /pwned/.test(s.textContent ?? '')).length,
  }));
  expect(bad, query).toEqual({ pwned: undefined, polluted: undefined, handlers: 0, injected: 0, scripts: 0 });
}

test.use({ viewport: { width: 480, height: 360 } });

test(`${QUERIES.length} malformed or hostile query strings give defaults, a notice, and no injected markup`, async ({
  page,
}) => {
  test.setTimeout(240_000);
  expect(QUERIES.length).toBeGreaterThanOrEqual(30);
  const consoleWatch = watchConsole(page);
  for (const query of QUERIES) {
    await page.goto(`./?${query}`);
    await expect(page.locator('html'), query).toHaveAttribute('data-qlab-ready', /^(algebra|reflections)$/);
    await expect(page.locator('.notice').first(), query).toBeVisible();
    const state = await getState(page);
    expect(['algebra', 'reflections'], query).toContain(state.scene);
    if (state.scene === 'algebra') {
      const q = state.params.q as number[];
      expect(q.length, query).toBe(4);
      expect(q.every(Number.isFinite) && q.some((x) => x !== 0), query).toBe(true);
      expect(state.params.step as number, query).toBeGreaterThanOrEqual(1);
      expect(state.params.step as number, query).toBeLessThanOrEqual(8);
      expect(['en', 'es'], query).toContain(state.params.lang);
    }
    await expectClean(page, query);
    // The notice is dismissible and says which parameter was ignored, as text.
    const notice = page.locator('.notice').first();
    expect((await notice.innerHTML()).includes('<img'), query).toBe(false);
  }
  consoleWatch.expectNone();
});

test('hostile qlab:set-state messages are validated like the URL, and other shapes are ignored', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await page.goto('./?scene=algebra&lang=en');
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra');
  const before = await getState(page);
  // Shapes that are not ours: nothing happens, no error.
  await page.evaluate(() => {
    for (const m of [
      null,
      1,
      'qlab:set-state',
      [],
      { type: 'qlab:set-state', params: 'q=0,0,0,0' },
      { type: 'other' },
    ])
      window.postMessage(m, '*');
  });
  const s1 = await setState(page, {
    q: '<img src=x onerror=window.__pwned=1>',
    p: [1, 2, 'NaN', 4],
    step: 1e9,
    lang: 'xx',
    scene: '<b>',
  });
  expect(s1.scene).toBe('algebra');
  expect(s1.params.q).toEqual(before.params.q);
  expect(s1.params.p).toEqual(before.params.p);
  expect(s1.params.step).toBe(1);
  expect(s1.params.lang).toBe('en');
  const s2 = await setState(page, { q: [0, 0, 0, 0] });
  expect(s2.params.q).toEqual(before.params.q);
  await expect(page.locator('.notice').first()).toBeVisible();
  // A dismissed notice goes away.
  const count = await page.locator('.notice').count();
  await page.locator('.notice .notice-dismiss').first().click();
  await expect(page.locator('.notice')).toHaveCount(count - 1);
  await expectClean(page, 'set-state');
  consoleWatch.expectNone();
});
