/**
 * In the desktop layout (1280x720) every display formula of the side panel fits the panel: none
 * needs scrolling sideways (its box's scrollWidth is at most its clientWidth), for every scene and
 * every step, in both languages. Long formulas are broken where a reader would (at =, between two
 * statements, as aligned rows). On a phone, scrolling sideways inside the formula's box stays the
 * fallback (layout.spec.ts checks that it has a cue and is never clipped). One page: the scenes and
 * steps are switched with `qlab:set-state`, with reduced motion so that each step shows its end.
 */
import { expect, test, type Page } from '@playwright/test';
import { openScene, setState, watchConsole } from './helpers';

/** The display formulas of the side panel that are wider than their box, as "title: width > box". */
function overflowing(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    for (const el of document.querySelectorAll<HTMLElement>('.side .katex-display')) {
      if (el.getBoundingClientRect().width === 0) continue;
      if (el.scrollWidth <= el.clientWidth + 1) continue;
      const line = el.closest('.deriv-line');
      const title =
        line?.querySelector('.deriv-title')?.textContent?.trim() ||
        (line ? `line ${[...line.parentElement!.children].indexOf(line) + 1}` : 'scene panel');
      out.push(`${title}: ${el.scrollWidth} > ${el.clientWidth} px`);
    }
    return out;
  });
}

async function settle(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) =>
        requestAnimationFrame(() =>
          requestAnimationFrame(() => void document.fonts.ready.then(() => resolve())),
        ),
      ),
  );
}

for (const lang of ['en', 'es'] as const) {
  test(`at 1280x720 no display formula in the side panel scrolls sideways (${lang}): every scene, every step`, async ({
    page,
  }) => {
    test.setTimeout(300_000);
    const con = watchConsole(page);
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.setViewportSize({ width: 1280, height: 720 });
    await openScene(page, `scene=algebra&lang=${lang}`, 'algebra');
    const ids = await page
      .locator('.scene-link')
      .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.scene!));
    expect(ids.length).toBeGreaterThanOrEqual(6);
    const problems: string[] = [];
    let formulas = 0;
    for (const id of ids) {
      const state = await setState(page, { scene: id, step: 1 });
      await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', id);
      const steps = (state as unknown as { steps: number }).steps;
      for (let step = 1; step <= steps; step++) {
        if (step > 1) await setState(page, { step });
        await settle(page);
        formulas += await page.locator('.side .katex-display').count();
        for (const p of await overflowing(page)) problems.push(`${id} step ${step}: ${p}`);
      }
    }
    expect(formulas).toBeGreaterThan(50);
    expect(problems, `formulas that scroll sideways at 1280x720:\n${problems.join('\n')}`).toEqual([]);
    con.expectNone();
  });
}
