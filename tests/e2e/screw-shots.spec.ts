/**
 * Screenshots of scene `screw` for a person to look at (screenshots/screw/, git-ignored), each opened
 * by its URL with only `step`, motion reduced so that each step shows its end: every step at
 * 1280x720, and steps 4 and 6 at 1920x1080 in the projector theme in stage mode, at 1024x768, on a
 * 390x844 phone, in a 700x450 embed and in Spanish. `QLAB_SHOTS=all` takes every step at every size
 * (about six minutes); `QLAB_SHOTS=<size name>` every step at that size. Each must also draw, and
 * render its formulas where the page shows them (not in an embed).
 */
import { test } from '@playwright/test';
import { expectDrawn, expectFormulas, openScene } from './helpers';

const SIZES = [
  { name: '1280x720', width: 1280, height: 720, query: '' },
  { name: '1920x1080-stage', width: 1920, height: 1080, query: '&theme=projector&layout=stage' },
  { name: '1024x768', width: 1024, height: 768, query: '' },
  { name: '390x844', width: 390, height: 844, query: '' },
  { name: '700x450-embed', width: 700, height: 450, query: '&embed=1' },
  { name: '1280x720-es', width: 1280, height: 720, query: '&lang=es' },
];
const WANT = process.env.QLAB_SHOTS ?? '';
const ALL = [1, 2, 3, 4, 5, 6];

for (const size of SIZES.filter((s) => WANT === '' || WANT === 'all' || s.name === WANT))
  test(`screenshots, ${size.name}`, async ({ page }) => {
    test.setTimeout(300_000);
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.setViewportSize({ width: size.width, height: size.height });
    const steps = WANT !== '' || size.name === '1280x720' ? ALL : [4, 6];
    for (const step of steps) {
      await openScene(page, `scene=screw&step=${step}${size.query}`, 'screw', { timeout: 120_000 });
      if (!size.query.includes('embed=1')) await expectFormulas(page);
      await expectDrawn(page, 1500);
      await page.screenshot({ path: `screenshots/screw/step${step}-${size.name}.png` });
    }
  });
