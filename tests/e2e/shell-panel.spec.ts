/**
 * The side panel's scroll to the step's line, and the narrow screen's header. On load the panel
 * scrolls the highlighted derivation line to just below its sticky head; what is above it may still
 * grow after that (KaTeX's fonts arrive, a formula starts to scroll sideways and takes a scrollbar's
 * height), and the line must stay where it landed, so the fonts are held back here to make that
 * happen every time. On a phone the less-used tools fold into a menu so that the header keeps to
 * one row: the menu opens and closes from the keyboard, Escape closes it and focus returns, and every
 * tool in it still works. Back and forward restore a history entry's state.
 */
import { expect, test, type Page } from '@playwright/test';
import { getState, openScene, watchConsole } from './helpers';

/** Where the current line's top is, below the sticky head, in CSS px (null: none is highlighted). */
function lineBelowHead(page: Page): Promise<{ gap: number; scrollTop: number } | null> {
  return page.evaluate(() => {
    const side = document.querySelector<HTMLElement>('.side');
    const line = document.querySelector('.deriv-line.is-current');
    const head = document.querySelector<HTMLElement>('.side-head');
    if (!side || !line || !head) return null;
    const gap = line.getBoundingClientRect().top - side.getBoundingClientRect().top - head.offsetHeight;
    return { gap, scrollTop: side.scrollTop };
  });
}

for (const [scene, step] of [
  ['stereographic', 3],
  ['double-cover', 4],
  ['slerp', 4],
] as const) {
  test(`on load the step's line stays just below the panel's head while the fonts arrive (${scene} step ${step}, 1024x768)`, async ({
    page,
  }) => {
    const con = watchConsole(page);
    await page.setViewportSize({ width: 1024, height: 768 });
    // The fonts come late: the formulas above the line change size after the panel has scrolled.
    await page.route(/\.woff2$/, async (route) => {
      await new Promise((r) => setTimeout(r, 1500));
      await route.continue();
    });
    await openScene(page, `scene=${scene}&step=${step}&lang=en`, scene, { timeout: 30_000 });
    await page.evaluate(() => document.fonts.ready);
    await expect
      .poll(async () => (await lineBelowHead(page))?.scrollTop ?? 0, { message: 'the panel scrolled' })
      .toBeGreaterThan(0);
    // The panel puts the line 8 px below its head; it is still there once everything has settled.
    await expect
      .poll(async () => Math.round((await lineBelowHead(page))?.gap ?? -1))
      .toBeGreaterThanOrEqual(6);
    await page.waitForTimeout(500);
    const settled = await lineBelowHead(page);
    expect(settled!.gap).toBeGreaterThanOrEqual(6);
    expect(settled!.gap).toBeLessThanOrEqual(10);
    // The reader scrolls: the panel no longer holds the line.
    await page.locator('.side').hover();
    await page.mouse.wheel(0, 200);
    await expect.poll(async () => (await lineBelowHead(page))!.scrollTop).toBeGreaterThan(settled!.scrollTop);
    con.expectNone();
  });
}

test.describe('the phone header', () => {
  test.use({ viewport: { width: 390, height: 844 } });

  test('is one row: the brand, the language and the tools menu side by side, above the scene tabs', async ({
    page,
  }) => {
    const con = watchConsole(page);
    for (const lang of ['en', 'es']) {
      await openScene(page, `scene=reflections&step=2&lang=${lang}`, 'reflections');
      const rows = await page.evaluate(() => {
        const seen = (el: Element): boolean => el.getBoundingClientRect().width > 0;
        const boxes = [
          document.querySelector('.brand-title')!,
          ...document.querySelectorAll('.app-header .tools button, .app-header .tools select'),
        ]
          .filter(seen)
          .map((el) => el.getBoundingClientRect());
        const menu = document.querySelector('.scene-menu')!.getBoundingClientRect();
        return {
          count: boxes.length,
          // Every control of the row overlaps the brand's line vertically.
          oneRow: boxes.every((b) => b.top < boxes[0].bottom && b.bottom > boxes[0].top),
          inPage: boxes.every((b) => b.right <= window.innerWidth + 0.5),
          aboveTabs: boxes.every((b) => b.bottom <= menu.top + 0.5),
        };
      });
      expect(rows.count, `${lang}: the brand, the language and the menu button`).toBe(3);
      expect(rows, lang).toMatchObject({ oneRow: true, inPage: true, aboveTabs: true });
    }
    con.expectNone();
  });

  test('the tools menu: keyboard and screen reader accessible, Escape closes it and focus returns; every tool in it works', async ({
    page,
  }) => {
    const con = watchConsole(page);
    await openScene(page, 'scene=gimbal&lang=en', 'gimbal');
    const toggle = page.getByRole('button', { name: 'More tools' });
    await expect(toggle).toHaveAttribute('aria-expanded', 'false');
    await expect(page.locator('[data-tool="conventions"]')).toBeHidden();

    // From the keyboard: Enter opens it and focus moves in; Escape closes it and focus returns.
    await toggle.focus();
    await page.keyboard.press('Enter');
    await expect(toggle).toHaveAttribute('aria-expanded', 'true');
    const panel = page.locator(`#${await toggle.getAttribute('aria-controls')}`);
    await expect(panel).toBeVisible();
    await expect(page.locator('select[data-tool="theme"]')).toBeFocused();
    await page.keyboard.press('Escape');
    await expect(toggle).toHaveAttribute('aria-expanded', 'false');
    await expect(panel).toBeHidden();
    await expect(toggle).toBeFocused();

    // The theme.
    await toggle.click();
    await page.locator('select[data-tool="theme"]').selectOption('dark');
    await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');

    // A dialog: the menu closes, and when the dialog closes focus is back on the menu's button.
    await page.locator('[data-tool="conventions"]').click();
    await expect(page.locator('.conventions-dialog')).toBeVisible();
    await expect(panel).toBeHidden();
    await page.keyboard.press('Escape');
    await expect(page.locator('.conventions-dialog')).toBeHidden();
    await expect(toggle).toBeFocused();

    for (const [tool, dialog] of [
      ['share', '.share-dialog'],
      ['help', '.help-dialog'],
    ] as const) {
      await toggle.click();
      await page.locator(`[data-tool="${tool}"]`).click();
      await expect(page.locator(dialog)).toBeVisible();
      await page.keyboard.press('Escape');
      await expect(page.locator(dialog)).toBeHidden();
    }

    // A click elsewhere closes it.
    await toggle.click();
    await expect(panel).toBeVisible();
    await page.locator('.view').click({ position: { x: 20, y: 20 } });
    await expect(panel).toBeHidden();
    con.expectNone();
  });
});

test('back and forward restore each history entry: scene, parameters and step', async ({ page }) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=algebra&p=1,2,0,0&step=2&lang=en', 'algebra');
  await page.locator('.scene-link[data-scene="gimbal"]').click();
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'gimbal');
  await page.goBack();
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra');
  const back = await getState(page);
  expect(back.params).toMatchObject({ p: [1, 2, 0, 0], step: 2 });
  await page.goForward();
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'gimbal');
  expect((await getState(page)).scene).toBe('gimbal');
  con.expectNone();
});
