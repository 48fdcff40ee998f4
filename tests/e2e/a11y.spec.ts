/**
 * Accessibility: axe-core finds no serious or critical violation in any scene at step 1,
 * in the light and in the projector theme, nor in the Conventions dialog and stage mode. The canvas
 * is a picture (its name is on it); everything else is DOM and is checked. Each finding names the
 * rule, the impact and the elements, so a failure says where to look.
 */
import AxeBuilder from '@axe-core/playwright';
import { expect, test, type Page } from '@playwright/test';
import { openScene, setState } from './helpers';

async function serious(page: Page): Promise<string[]> {
  const result = await new AxeBuilder({ page })
    .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'])
    .analyze();
  return result.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map(
      (v) =>
        `${v.id} (${v.impact}): ${v.help}\n    ${v.nodes
          .slice(0, 6)
          .map(
            (n) =>
              `${n.target.join(' ')}${n.failureSummary ? ` — ${n.failureSummary.split('\n').slice(1, 2).join('')}` : ''}`,
          )
          .join('\n    ')}`,
    );
}

for (const theme of ['light', 'projector'] as const) {
  test(`axe: every scene at step 1, ${theme} theme`, async ({ page }) => {
    test.setTimeout(300_000);
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openScene(page, `scene=algebra&lang=en&theme=${theme}`, 'algebra');
    const ids = await page
      .locator('.scene-link')
      .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.scene!));
    const problems: string[] = [];
    for (const id of ids) {
      await setState(page, { scene: id, step: 1 });
      await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', id);
      for (const p of await serious(page)) problems.push(`${id}: ${p}`);
    }
    // The Conventions dialog (its colour legend) and stage mode, on the last scene.
    await page.locator('[data-tool="conventions"]').click();
    await expect(page.locator('.conventions-dialog')).toBeVisible();
    for (const p of await serious(page)) problems.push(`conventions dialog: ${p}`);
    await page.keyboard.press('Escape');
    await page.keyboard.press('v');
    await expect(page.locator('html')).toHaveClass(/is-stage/);
    for (const p of await serious(page)) problems.push(`stage mode: ${p}`);
    expect(ids.length).toBeGreaterThanOrEqual(5);
    expect(problems, problems.join('\n')).toEqual([]);
  });
}
