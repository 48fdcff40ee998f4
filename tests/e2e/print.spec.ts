/**
 * Handouts: printing a scene gives the lab's name, the scene and step, a still of the view as it is
 * on screen, the derivation with its live numbers and the URL that reproduces it, and no controls or
 * chrome. Chromium prints to PDF here (page.pdf emulates print media, which is when print.ts takes
 * the still); the PDF itself is written to screenshots/ for a person to look at.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { openScene, watchConsole } from './helpers';

test('printing a scene gives its title, a still of the view, the derivation and its URL; no controls', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const con = watchConsole(page);
  await openScene(page, 'scene=reflections&step=2&lang=en', 'reflections');
  // What the browser does when Ctrl+P is pressed: beforeprint, then print media.
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  await page.emulateMedia({ media: 'print' });
  const sheet = page.locator('.print-sheet');
  await expect(sheet).toBeVisible();
  await expect(sheet.locator('.print-title')).toHaveText(/reflection/i);
  await expect(sheet.locator('.print-step')).toContainText('Step 2 of');
  await expect(sheet.locator('.print-url')).toContainText('scene=reflections');
  await expect(sheet.locator('.print-url')).toContainText('step=2');
  await expect(sheet.locator('.print-url')).not.toContainText('embed=');
  const still = sheet.locator('img.print-still');
  await expect(still).toBeVisible();
  // The still is the view as drawn: a PNG with real pixels, not a blank canvas.
  const spread = await still.evaluate(async (img: HTMLImageElement) => {
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.naturalWidth;
    c.height = img.naturalHeight;
    const g = c.getContext('2d')!;
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < d.length; i += 4 * 97)
      seen.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4));
    return { w: img.naturalWidth, colours: seen.size };
  });
  expect(spread.w).toBeGreaterThan(200);
  expect(spread.colours).toBeGreaterThan(8);
  await expect(page.locator('.derivation .katex').first()).toBeVisible();
  for (const hidden of ['.controls-wrap', '.app-header', '.step-bar', '.view-wrap'])
    await expect(page.locator(hidden).first()).toBeHidden();

  const pdf = await page.pdf({ format: 'A4', printBackground: true });
  expect(pdf.subarray(0, 5).toString('latin1')).toBe('%PDF-');
  // The still is embedded as an image: the file is far larger than text alone would make it.
  expect(pdf.length).toBeGreaterThan(40_000);
  mkdirSync('screenshots', { recursive: true });
  writeFileSync('screenshots/handout-reflections-2.pdf', pdf);

  // Back on screen, the sheet goes away.
  await page.emulateMedia({ media: 'screen' });
  await expect(sheet).toHaveCount(0);
  con.expectNone();
});
