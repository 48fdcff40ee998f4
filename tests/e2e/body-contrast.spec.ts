/**
 * The bodies stand out on the projector: in the projector theme every face of the chiral F and of
 * its mirror image (the reflections scene's step 1, the labels hidden) is drawn at 3:1 or more
 * against the black background, measured on the canvas's own pixels as shaded (lit faces and the
 * faces turned from the lights alike). A body's pixels are the neutral (grey) ones whose whole 5x5
 * neighbourhood is drawn and neutral too, so the antialiased rims, where a body's colour is mixed
 * with the background's, do not count. Before the bodies glowed on dark themes (theme-shades.ts) the
 * darkest of this figure's faces measured 1.7:1, and one body pixel in twenty was under 3:1.
 */
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { openScene } from './helpers';

/** WCAG relative luminance of an 8-bit sRGB colour. */
function luminance(r: number, g: number, b: number): number {
  const ch = (c: number): number => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * ch(r) + 0.7152 * ch(g) + 0.0722 * ch(b);
}

/**
 * A body pixel: drawn (a channel above DRAWN: not the black background) and grey (its channels
 * within NEUTRAL of its brightest one, or within 6 levels: the translucent rose disc is not).
 */
const DRAWN = 6;
const NEUTRAL = 0.15;

function bodyContrasts(png: PNG): number[] {
  const { width, height, data } = png;
  const grey = new Uint8Array(width * height);
  for (let i = 0; i < width * height; i++) {
    const r = data[4 * i];
    const g = data[4 * i + 1];
    const b = data[4 * i + 2];
    const hi = Math.max(r, g, b);
    grey[i] = hi > DRAWN && hi - Math.min(r, g, b) <= Math.max(6, NEUTRAL * hi) ? 1 : 0;
  }
  const out: number[] = [];
  for (let y = 2; y < height - 2; y++)
    for (let x = 2; x < width - 2; x++) {
      let inside = true;
      for (let dy = -2; dy <= 2 && inside; dy++)
        for (let dx = -2; dx <= 2 && inside; dx++) if (!grey[(y + dy) * width + x + dx]) inside = false;
      if (!inside) continue;
      const i = 4 * (y * width + x);
      out.push((luminance(data[i], data[i + 1], data[i + 2]) + 0.05) / 0.05);
    }
  return out;
}

test('the chiral F and its mirror image keep 3:1 against the projector background on every face', async ({
  page,
}) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.setViewportSize({ width: 1280, height: 720 });
  await openScene(page, 'scene=reflections&step=1&lang=en&theme=projector', 'reflections');
  await page.addStyleTag({ content: '.qlab-labels { visibility: hidden !important; }' });
  await page.evaluate(
    () => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))),
  );
  const png = PNG.sync.read(await page.locator('canvas.qlab-canvas').screenshot());
  const contrasts = bodyContrasts(png).sort((a, b) => a - b);
  // Both bodies are in the view: thousands of pixels inside their rims.
  expect(contrasts.length).toBeGreaterThan(3000);
  expect(contrasts[0]).toBeGreaterThanOrEqual(3);
});
