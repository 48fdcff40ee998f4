/**
 * Visual baselines: every scene's step 1 at 1280x720 (light theme) and in stage mode at
 * 1920x1080 (projector theme), compared with the committed PNGs in tests/e2e/visual/ by pixelmatch.
 * Software WebGL (SwiftShader) is deterministic on one machine but its antialiasing and the fonts'
 * hinting differ a little between machines: a pixel counts as different past pixelmatch's colour
 * threshold 0.2 (antialiased pixels ignored), and a shot passes while at most 1.5 % of its pixels
 * differ. Reduced motion: every step shows its end, nothing moves while the shot is taken.
 *
 * Re-record after an intended change with one command: `npm run test:visual:update` (it sets
 * QLAB_VISUAL_UPDATE=1, which writes the baselines instead of comparing). A missing baseline fails
 * (it is never recorded silently); the diff of a failing shot is written to test-results/.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test, type Page } from '@playwright/test';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { openScene, setState } from './helpers';

const HERE = dirname(fileURLToPath(import.meta.url));
const BASELINES = join(HERE, 'visual');
const UPDATE = process.env.QLAB_VISUAL_UPDATE === '1';
/** Largest share of differing pixels a shot may have. */
const MAX_DIFF_SHARE = 0.015;

const MODES = [
  { name: '1280x720', width: 1280, height: 720, query: 'lang=en&theme=light' },
  { name: 'stage-1920x1080', width: 1920, height: 1080, query: 'lang=en&theme=projector&layout=stage' },
] as const;

async function shot(page: Page): Promise<Buffer> {
  // Let the fonts settle and two frames pass; hide the text caret and the hover hint.
  await page.evaluate(
    () =>
      new Promise<void>((resolve) =>
        requestAnimationFrame(() =>
          requestAnimationFrame(() => void document.fonts.ready.then(() => resolve())),
        ),
      ),
  );
  await page.mouse.move(0, 0);
  return page.screenshot({ animations: 'disabled', caret: 'hide' });
}

function compare(name: string, actual: Buffer): { share: number; diffPath: string | null } {
  const file = join(BASELINES, `${name}.png`);
  if (UPDATE) {
    mkdirSync(BASELINES, { recursive: true });
    writeFileSync(file, actual);
    return { share: 0, diffPath: null };
  }
  if (!existsSync(file)) throw new Error(`no baseline ${file}: record it with npm run test:visual:update`);
  const want = PNG.sync.read(readFileSync(file));
  const got = PNG.sync.read(actual);
  if (want.width !== got.width || want.height !== got.height) return { share: 1, diffPath: null };
  const diff = new PNG({ width: want.width, height: want.height });
  const n = pixelmatch(want.data, got.data, diff.data, want.width, want.height, {
    threshold: 0.2,
    includeAA: false,
  });
  const share = n / (want.width * want.height);
  let diffPath: string | null = null;
  if (share > MAX_DIFF_SHARE) {
    diffPath = join('test-results', 'visual', `${name}-diff.png`);
    mkdirSync(dirname(diffPath), { recursive: true });
    writeFileSync(diffPath, PNG.sync.write(diff));
    writeFileSync(join('test-results', 'visual', `${name}-actual.png`), actual);
  }
  return { share, diffPath };
}

for (const mode of MODES) {
  test(`visual baselines, every scene at step 1, ${mode.name}`, async ({ page }) => {
    test.setTimeout(600_000);
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.setViewportSize({ width: mode.width, height: mode.height });
    await openScene(page, `scene=algebra&${mode.query}`, 'algebra');
    const ids = await page
      .locator('.scene-link')
      .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.scene!));
    const failures: string[] = [];
    for (const id of ids) {
      await setState(page, { scene: id, step: 1 });
      await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', id);
      const name = `${id}-${mode.name}`;
      const { share, diffPath } = compare(name, await shot(page));
      if (share > MAX_DIFF_SHARE)
        failures.push(
          `${name}: ${(share * 100).toFixed(2)} % of the pixels differ${diffPath ? ` (see ${diffPath})` : ''}`,
        );
    }
    expect(ids.length).toBeGreaterThanOrEqual(5);
    expect(failures, failures.join('\n')).toEqual([]);
  });
}
