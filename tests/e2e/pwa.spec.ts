/**
 * The hosted build as a PWA: the page registers the generated service worker
 * once its first scene is on screen; with the network gone, a reload is served from the precache
 * and draws its scene and typesets its formulas with KaTeX's fonts, a scene never opened before
 * loads too (every scene's chunks are precached), and so does an embed. An update waits: the page
 * in use is not reloaded, and the lab opened afresh runs it. An embed (`embed=1`) registers nothing
 * and refuses the browser's install prompt.
 *
 * The app's CSP refuses string evaluation: every wait here passes a function.
 */
import { expect, test, type Page } from '@playwright/test';
import { expectDrawn, watchConsole } from './helpers';

// playwright.config.ts blocks service workers for every other test.
test.use({ serviceWorkers: 'allow' });

/** The first formula's rendered width, and whether KaTeX's main font was loaded (offline: from the cache). */
async function formulas(page: Page): Promise<{ width: number; errors: number; katexFont: boolean }> {
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  return page.evaluate(() => ({
    width: document.querySelector('.katex')?.getBoundingClientRect().width ?? 0,
    errors: document.querySelectorAll('.katex-error').length,
    katexFont: [...document.fonts].some((f) => f.family.includes('KaTeX_Main') && f.status === 'loaded'),
  }));
}

async function openOffline(page: Page, query: string, scene: string): Promise<void> {
  await page.goto(`./?${query}`);
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', scene, { timeout: 30_000 });
}

test('the hosted page installs a service worker; offline, a reload, another scene and an embed still work; an update waits for the next opening', async ({
  page,
  context,
}) => {
  const con = watchConsole(page);
  await page.goto('./?scene=slerp&lang=en');
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'slerp', { timeout: 30_000 });
  await expect(page.locator('html')).toHaveAttribute('data-qlab-pwa', 'registered', { timeout: 30_000 });
  // ready: the worker is active, so its install (the whole precache) has completed.
  const sw = await page.evaluate(() =>
    navigator.serviceWorker.ready.then((r) => ({ script: r.active?.scriptURL ?? '', scope: r.scope })),
  );
  expect(new URL(sw.script).pathname).toBe('/sw.js');
  expect(new URL(sw.scope).pathname).toBe('/');
  // The manifest the page links to: installable (name, icons, standalone).
  const manifest = await page.evaluate(async () => {
    const href = document.querySelector<HTMLLinkElement>('link[rel="manifest"]')?.href ?? '';
    return (await fetch(href)).json() as Promise<{
      name: string;
      display: string;
      icons: { sizes: string }[];
    }>;
  });
  expect(manifest.name).toBe('Quaternion Lab');
  expect(manifest.display).toBe('standalone');
  expect(manifest.icons.map((i) => i.sizes)).toEqual(expect.arrayContaining(['192x192', '512x512']));

  // A page hosted beside the lab that is not in the precache (a deck, the embed example) is still
  // itself: the worker answers only the lab's own address with index.html.
  await page.goto('./embed-example.html');
  await expect(page).toHaveTitle('Quaternion Lab: two embeds kept in sync');
  await page.goto('./?scene=slerp&lang=en');
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'slerp', { timeout: 30_000 });

  await context.setOffline(true);
  await page.reload();
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'slerp', { timeout: 30_000 });
  expect(await page.evaluate(() => navigator.onLine)).toBe(false);
  await expectDrawn(page);
  const f = await formulas(page);
  expect(f.width).toBeGreaterThan(10);
  expect(f.errors).toBe(0);
  expect(f.katexFont, 'KaTeX_Main served from the cache').toBe(true);

  // A scene this browser never opened: its chunks came with the precache.
  await openOffline(page, 'scene=stereographic&lang=en', 'stereographic');
  await expectDrawn(page);
  expect((await formulas(page)).width).toBeGreaterThan(10);

  // An embed of the same site, offline: it draws too, and registers nothing of its own.
  await openOffline(page, 'scene=gimbal&embed=1', 'gimbal');
  await expectDrawn(page);
  await expect(page.locator('html')).toHaveAttribute('data-qlab-pwa', 'embed');

  // embedding.html, the recipes page, is in the precache as well.
  const recipes = await page.evaluate(async () => {
    const r = await fetch('embedding.html');
    return { ok: r.ok, text: await r.text() };
  });
  expect(recipes.ok).toBe(true);
  expect(recipes.text).toContain('Quaternion Lab in your course notes');
  await context.setOffline(false);
  con.expectNone();

  // An update (here: a worker under a new script URL) installs and WAITS: the page in use keeps its
  // worker and is neither reloaded nor asked anything; the lab opened afresh gets the new one.
  await page.goto('./?scene=slerp&lang=en');
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'slerp', { timeout: 30_000 });
  // The page registers its own worker (sw.js) 2 s after its first frame: wait for it, or it may
  // come in the middle of the update below and replace it (the test then saw sw.js waiting).
  await expect(page.locator('html')).toHaveAttribute('data-qlab-pwa', 'registered', { timeout: 30_000 });
  const waiting = await page.evaluate(async () => {
    (window as unknown as { marker: number }).marker = 1;
    const reg = await navigator.serviceWorker.register('sw.js?update=2', { scope: './' });
    const w = reg.installing ?? reg.waiting;
    if (w && w.state !== 'installed')
      await new Promise<void>((resolve) =>
        w.addEventListener('statechange', () => {
          if (w.state === 'installed' || w.state === 'redundant') resolve();
        }),
      );
    await new Promise((r) => setTimeout(r, 300));
    return {
      waiting: reg.waiting?.scriptURL ?? '',
      active: reg.active?.scriptURL ?? '',
      controller: navigator.serviceWorker.controller?.scriptURL ?? '',
    };
  });
  expect(waiting.waiting).toMatch(/sw\.js\?update=2$/);
  expect(waiting.active).toMatch(/sw\.js$/);
  expect(waiting.controller).toMatch(/sw\.js$/);
  expect(await page.evaluate(() => (window as unknown as { marker?: number }).marker)).toBe(1);
  await page.close();
  const next = await context.newPage();
  await next.goto('./?scene=slerp&lang=en');
  await expect(next.locator('html')).toHaveAttribute('data-qlab-ready', 'slerp', { timeout: 30_000 });
  await expect
    .poll(() => next.evaluate(() => navigator.serviceWorker.ready.then((r) => r.active?.scriptURL ?? '')))
    .toMatch(/sw\.js\?update=2$/);
});

test('an embed (embed=1) registers no service worker and refuses the install prompt', async ({ page }) => {
  const con = watchConsole(page);
  await page.goto('./?scene=algebra&embed=1');
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra', { timeout: 30_000 });
  await expect(page.locator('html')).toHaveAttribute('data-qlab-pwa', 'embed', { timeout: 30_000 });
  const after = await page.evaluate(() => {
    // The browser's install prompt, as Chromium announces it: the embed cancels it.
    const e = new Event('beforeinstallprompt', { cancelable: true });
    window.dispatchEvent(e);
    return navigator.serviceWorker
      .getRegistrations()
      .then((regs) => ({ registrations: regs.length, refused: e.defaultPrevented }));
  });
  expect(after).toEqual({ registrations: 0, refused: true });
  con.expectNone();
});
