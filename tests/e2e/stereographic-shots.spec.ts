/**
 * Screenshots of scene `stereographic` for a person to look at (screenshots/stereographic/,
 * git-ignored): every step at 1280x720 (each opened by its URL with only `step`), and the Möbius
 * steps 3 and 4 at 1920x1080 in the projector theme in stage mode, 1024x768, a 390x844 phone and a
 * 700x450 embed; a Spanish step 4. Each must also draw, and render its formulas where the page
 * shows them (not in an embed, not in stage mode).
 */
import { test } from '@playwright/test';
import { expectDrawn, expectFormulas, openScene } from './helpers';

const SHOTS: { name: string; width: number; height: number; query: string }[] = [];
for (const step of [1, 2, 3, 4, 5])
  SHOTS.push({ name: `step${step}-1280x720`, width: 1280, height: 720, query: `step=${step}` });
for (const step of [3, 4]) {
  SHOTS.push({
    name: `step${step}-1920x1080-projector-stage`,
    width: 1920,
    height: 1080,
    query: `step=${step}&theme=projector&layout=stage`,
  });
  SHOTS.push({ name: `step${step}-1024x768`, width: 1024, height: 768, query: `step=${step}` });
  SHOTS.push({ name: `step${step}-390x844`, width: 390, height: 844, query: `step=${step}` });
  SHOTS.push({ name: `step${step}-700x450-embed`, width: 700, height: 450, query: `step=${step}&embed=1` });
}
SHOTS.push({ name: 'step4-1280x720-es', width: 1280, height: 720, query: 'step=4&lang=es' });

for (const shot of SHOTS) {
  test(`screenshot ${shot.name}`, async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.setViewportSize({ width: shot.width, height: shot.height });
    await openScene(page, `scene=stereographic&${shot.query}`, 'stereographic', { timeout: 120_000 });
    if (!/embed=1|layout=stage/.test(shot.query)) await expectFormulas(page);
    await expectDrawn(page, 1500);
    await page.screenshot({ path: `screenshots/stereographic/${shot.name}.png` });
  });
}
