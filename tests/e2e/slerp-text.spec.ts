/**
 * What a reader sees of the slerp scene's text at 1280x720 in the desktop layout: at every step,
 * in both languages, every display formula of the derivation fits its column (broken where a reader
 * would, so that none needs sideways scrolling), and the visible prose (the formulas aside) has no
 * programmer notation: no 9e-5, no a0 for a₀, no raw q_s.
 */
import { expect, test, type Page } from '@playwright/test';
import { openScene, watchConsole } from './helpers';

test.use({ viewport: { width: 1280, height: 720 } });

/** The derivation's display formulas wider than their column: "<width> > <column>: <text>". */
function formulasTooWide(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.deriv-math .katex-display')]
      .filter((el) => el.checkVisibility() && el.scrollWidth > el.clientWidth + 1)
      .map(
        (el) =>
          `${el.scrollWidth} > ${el.clientWidth}: ${el.querySelector('annotation')?.textContent?.slice(0, 80)}`,
      ),
  );
}

/** Programmer notation in the page's visible text, outside the typeset formulas. */
function programmerNotation(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const found: string[] = [];
    const patterns = [/\d(?:\.\d+)?e[-+−]?\d/i, /\b[a-z]\d\b/, /[A-Za-zα-ω]_[A-Za-z0-9{]/];
    const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
      const el = n.parentElement;
      if (!el || el.closest('.katex, script, style') || !el.checkVisibility()) continue;
      const text = n.textContent ?? '';
      for (const re of patterns)
        if (re.test(text)) found.push(`${re.source} in “${text.trim().slice(0, 100)}”`);
    }
    return found;
  });
}

test('at 1280x720 no display formula of any step needs sideways scrolling; no programmer notation', async ({
  page,
}) => {
  test.setTimeout(300_000);
  const consoleWatch = watchConsole(page);
  const problems: string[] = [];
  for (const lang of ['en', 'es'] as const)
    for (let step = 1; step <= 5; step++) {
      await openScene(page, `scene=slerp&step=${step}&lang=${lang}`, 'slerp');
      for (const f of await formulasTooWide(page)) problems.push(`step ${step} ${lang}: ${f}`);
      for (const f of await programmerNotation(page)) problems.push(`step ${step} ${lang}: ${f}`);
    }
  expect(problems, problems.join('\n')).toEqual([]);
  consoleWatch.expectNone();
});
