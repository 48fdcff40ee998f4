/**
 * Screenshots of scene `double-cover` for a person to look at (screenshots/double-cover/,
 * git-ignored): every step at 1280x720 (each opened by its URL with only `step`), and steps 2 and 5
 * at 1920x1080 in the projector theme, 1024x768, a 390x844 phone and a 700x450 embed; a Spanish
 * step 3. Each must also draw, and render its formulas where the page shows them (not in an embed).
 */
import { test } from '@playwright/test';
import { expectDrawn, expectFormulas, openScene } from './helpers';

const SHOTS: { name: string; width: number; height: number; query: string }[] = [];
for (const step of [1, 2, 3, 4, 5, 6])
  SHOTS.push({ name: `step${step}-1280x720`, width: 1280, height: 720, query: `step=${step}` });
for (const step of [2, 5]) {
  SHOTS.push({
    name: `step${step}-1920x1080-projector`,
    width: 1920,
    height: 1080,
    query: `step=${step}&theme=projector`,
  });
  SHOTS.push({ name: `step${step}-1024x768`, width: 1024, height: 768, query: `step=${step}` });
  SHOTS.push({ name: `step${step}-390x844`, width: 390, height: 844, query: `step=${step}` });
  SHOTS.push({ name: `step${step}-700x450-embed`, width: 700, height: 450, query: `step=${step}&embed=1` });
}
SHOTS.push({ name: 'step3-1280x720-es', width: 1280, height: 720, query: 'step=3&lang=es' });
SHOTS.push({ name: 'belt-50-1280x720', width: 1280, height: 720, query: 'angle=720&untwist=0.5&step=5' });

for (const shot of SHOTS) {
  test(`screenshot ${shot.name}`, async ({ page }) => {
    await page.setViewportSize({ width: shot.width, height: shot.height });
    await openScene(page, `scene=double-cover&${shot.query}`, 'double-cover', { timeout: 120_000 });
    // An embed shows the view alone (no derivation panel).
    if (!shot.query.includes('embed=1')) await expectFormulas(page);
    await expectDrawn(page, 1500);
    await page.screenshot({ path: `screenshots/double-cover/${shot.name}.png` });
  });
}
