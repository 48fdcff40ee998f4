/**
 * The offline file (`npm run build:offline` -> dist-offline/quaternion-lab.html, part of `npm run
 * build`) opened from file:// with every http(s) request refused: every scene loads, draws, and
 * typesets its derivation with KaTeX's own fonts, all from inside the one file.
 */
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, test } from '@playwright/test';
import { watchConsole } from './helpers';

const FILE = resolve(process.env.QLAB_OFFLINE_FILE ?? 'dist-offline/quaternion-lab.html');

test('the offline file runs every scene from file:// with no network at all', async ({ page, context }) => {
  test.setTimeout(300_000);
  expect(existsSync(FILE), `${FILE} is missing: run \`npm run build:offline\``).toBe(true);
  const refused: string[] = [];
  await context.route(/^(https?|wss?):/, (route) => {
    refused.push(route.request().url());
    return route.abort();
  });
  const con = watchConsole(page);
  const url = pathToFileURL(FILE).href;
  await page.goto(`${url}?scene=algebra`);
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra', { timeout: 30_000 });
  const ids = await page
    .locator('.scene-menu [data-scene]')
    .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.scene ?? ''));
  expect(ids.length).toBeGreaterThanOrEqual(5);
  for (const id of ids) {
    await page.goto(`${url}?scene=${id}&step=2&lang=es`);
    await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', id, { timeout: 30_000 });
    const info = await page.evaluate(() => ({
      katex: document.querySelectorAll('.derivation .katex').length,
      errors: document.querySelectorAll('.katex-error').length,
      fonts: [...document.fonts].filter((f) => f.status === 'loaded' && f.family.startsWith('KaTeX')).length,
      frames: window.__qlab?.frames ?? -1,
      step: new URLSearchParams(location.search).get('step'),
    }));
    expect(info.katex, `${id}: formulas typeset`).toBeGreaterThan(0);
    expect(info.errors, `${id}: no KaTeX error`).toBe(0);
    expect(info.fonts, `${id}: KaTeX fonts loaded from the file`).toBeGreaterThan(0);
    expect(info.frames, `${id}: the view drew`).toBeGreaterThan(0);
    expect(info.step).toBe('2');
  }
  // The keys work in the file too.
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.search).get('step'))).toBe('3');
  expect(refused, 'nothing asked for the network').toEqual([]);
  con.expectNone();
});
