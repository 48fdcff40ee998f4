/**
 * Shared helpers of the browser tests. The page is driven the way a host page or a console drives
 * it: through the postMessage protocol (`qlab:get-state`, `qlab:set-state`), which also works when
 * the page is not embedded (the page posts to itself). The shell marks <html data-qlab-ready="<id>">
 * once a scene is mounted and has drawn, and exposes `window.__qlab` (see src/app/debug.ts).
 */
import { expect, type Page, type ConsoleMessage } from '@playwright/test';
import katex from 'katex';

export interface QlabState {
  type: 'qlab:state';
  scene: string;
  params: Record<string, unknown>;
  derived: Record<string, unknown>;
}

/** Console messages that are not our errors (software GL's warnings). */
const HARMLESS = [
  /GPU stall due to ReadPixels/i,
  /GL_CLOSE_PATH_NV/i,
  /Automatic fallback to software WebGL/i,
];

/** Collects console errors and uncaught exceptions; call `expectNone()` at the end of a test. */
export function watchConsole(page: Page): { errors: string[]; expectNone(): void } {
  const errors: string[] = [];
  page.on('console', (msg: ConsoleMessage) => {
    if (msg.type() !== 'error') return;
    const text = msg.text();
    if (!HARMLESS.some((re) => re.test(text))) errors.push(text);
  });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  return {
    errors,
    expectNone() {
      expect(errors, `console errors:\n${errors.join('\n')}`).toEqual([]);
    },
  };
}

/**
 * Opens `./?query` and waits until the scene is mounted and drawn; `timeout` (ms) for a spec that
 * must be patient (a loaded machine is slow), else the configured expect timeout.
 */
export async function openScene(
  page: Page,
  query: string,
  sceneId?: string,
  { timeout }: { timeout?: number } = {},
): Promise<void> {
  await page.goto(`./?${query.replace(/^\?/, '')}`);
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', sceneId ?? /.+/, { timeout });
}

let nextRequestId = 1;

/**
 * Posts a request to the page itself, with a fresh `id`, and waits for the `qlab:state` that
 * answers it (same `id`), so a change notification sent meanwhile is not taken for the answer.
 */
export async function request(page: Page, message: Record<string, unknown>): Promise<QlabState> {
  const id = `test-${nextRequestId++}`;
  return page.evaluate(
    (msg) =>
      new Promise<QlabState>((resolve, reject) => {
        const timer = setTimeout(() => reject(new Error('no qlab:state reply within 5 s')), 5000);
        const onMessage = (e: MessageEvent): void => {
          const d = e.data as { type?: string; id?: unknown } | null;
          if (d && d.type === 'qlab:state' && d.id === msg.id) {
            clearTimeout(timer);
            window.removeEventListener('message', onMessage);
            resolve(d as QlabState);
          }
        };
        window.addEventListener('message', onMessage);
        window.postMessage(msg, '*');
      }),
    { ...message, id },
  );
}

export function getState(page: Page): Promise<QlabState> {
  return request(page, { type: 'qlab:get-state' });
}

export function setState(page: Page, params: Record<string, unknown>): Promise<QlabState> {
  return request(page, { type: 'qlab:set-state', params });
}

/**
 * What a screenshot shows against its background: how many pixels differ from it by more than
 * `threshold` (the sum over R, G, B), and the bounding box of those pixels (x0..x1, y0..y1, in the
 * screenshot's pixels), scanned inside a frame of `edge` pixels (the view's rounded border); w and h
 * are the screenshot's size. Nothing drawn: drawn = 0, x0 = w, y0 = h, x1 = y1 = −1.
 */
export interface DrawnPixels {
  drawn: number;
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  w: number;
  h: number;
}

export interface DrawnPixelsOptions {
  /** The element to shoot (default the 3D canvas), unless `clip` names a region of the page. */
  selector?: string;
  clip?: { x: number; y: number; width: number; height: number };
  /** The background: the most common colour (default) or the top-left pixel's. */
  background?: 'common' | 'corner';
  /** Default 30. */
  threshold?: number;
  /** Default 4. */
  edge?: number;
}

export async function drawnPixels(page: Page, options: DrawnPixelsOptions = {}): Promise<DrawnPixels> {
  const { selector = 'canvas.qlab-canvas', clip, background = 'common', threshold = 30, edge = 4 } = options;
  const png = clip ? await page.screenshot({ clip }) : await page.locator(selector).first().screenshot();
  return page.evaluate(
    async ({ b64, common, threshold, edge }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d', { willReadFrequently: true })!;
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let bg = [d[0], d[1], d[2]];
      if (common) {
        const counts = new Map<number, number>();
        for (let i = 0; i < d.length; i += 4) {
          const key = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
          counts.set(key, (counts.get(key) ?? 0) + 1);
        }
        let bgKey = 0;
        let best = -1;
        for (const [k, n] of counts) if (n > best) [bgKey, best] = [k, n];
        bg = [(bgKey >> 16) & 255, (bgKey >> 8) & 255, bgKey & 255];
      }
      let drawn = 0;
      let x0 = c.width;
      let y0 = c.height;
      let x1 = -1;
      let y1 = -1;
      for (let y = 0; y < c.height; y++)
        for (let x = 0; x < c.width; x++) {
          const i = 4 * (y * c.width + x);
          if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) <= threshold)
            continue;
          drawn++;
          if (x < edge || y < edge || x >= c.width - edge || y >= c.height - edge) continue;
          if (x < x0) x0 = x;
          if (x > x1) x1 = x;
          if (y < y0) y0 = y;
          if (y > y1) y1 = y;
        }
      return { drawn, x0, y0, x1, y1, w: c.width, h: c.height };
    },
    { b64: png.toString('base64'), common: background === 'common', threshold, edge },
  );
}

/** How many pixels of the 3D canvas differ from its background (`drawnPixels`): a blank view has none. */
export async function countDrawnPixels(page: Page, selector = 'canvas.qlab-canvas'): Promise<number> {
  return (await drawnPixels(page, { selector })).drawn;
}

/**
 * The step's objects fill at least half of the view's shorter side, and nothing touches the edge
 * (the drawn box keeps 5 pixels from every side of the canvas).
 */
export function expectFramed(box: DrawnPixels): void {
  const shorter = Math.min(box.w, box.h);
  expect(Math.max(box.x1 - box.x0, box.y1 - box.y0)).toBeGreaterThanOrEqual(0.5 * shorter);
  expect(box.x0, 'cut at the left edge').toBeGreaterThan(4);
  expect(box.y0, 'cut at the top edge').toBeGreaterThan(4);
  expect(box.x1, 'cut at the right edge').toBeLessThan(box.w - 5);
  expect(box.y1, 'cut at the bottom edge').toBeLessThan(box.h - 5);
}

/** A label's box on the page. */
export interface LabelBox {
  text: string;
  x: number;
  y: number;
  w: number;
  h: number;
}

/** The boxes of the labels (`.qlab-label`) one can see over the 3D view: shown, not empty, over the canvas. */
export async function visibleLabelBoxes(page: Page): Promise<LabelBox[]> {
  return page.evaluate(() => {
    const canvas = document.querySelector('canvas.qlab-canvas')!.getBoundingClientRect();
    return [...document.querySelectorAll<HTMLElement>('.qlab-label')]
      .filter((el) => {
        const s = getComputedStyle(el);
        const r = el.getBoundingClientRect();
        return (
          el.textContent!.trim() !== '' &&
          s.display !== 'none' &&
          s.visibility !== 'hidden' &&
          r.width > 0 &&
          r.right > canvas.left &&
          r.left < canvas.right &&
          r.bottom > canvas.top &&
          r.top < canvas.bottom
        );
      })
      .map((el) => {
        const r = el.getBoundingClientRect();
        return { text: el.textContent!, x: r.left, y: r.top, w: r.width, h: r.height };
      });
  });
}

/** No two labels overlap by more than 20 % of the smaller one's area; `where` names the case ("step 3"). */
export function expectLabelsApart(boxes: readonly LabelBox[], where: string): void {
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i];
      const b = boxes[j];
      const ox = Math.max(0, Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x));
      const oy = Math.max(0, Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y));
      const smaller = Math.min(a.w * a.h, b.w * b.h);
      expect(ox * oy, `“${a.text}” over “${b.text}” at ${where}`).toBeLessThanOrEqual(0.2 * smaller);
    }
}

/** The widths (px) of the page's visible range sliders. */
export function sliderWidths(page: Page): Promise<number[]> {
  return page
    .locator('input[type="range"]')
    .evaluateAll((els) =>
      els.filter((e) => (e as HTMLElement).offsetParent).map((e) => e.getBoundingClientRect().width),
    );
}

/** Asserts that the 3D view shows something: at least `minPixels` pixels away from the background. */
export async function expectDrawn(page: Page, minPixels = 2000): Promise<void> {
  expect(await countDrawnPixels(page)).toBeGreaterThan(minPixels);
}

/** No KaTeX error anywhere, and at least one formula rendered. */
export async function expectFormulas(page: Page): Promise<void> {
  await expect(page.locator('.katex').first()).toBeVisible();
  await expect(page.locator('.katex-error')).toHaveCount(0);
}

/** Largest absolute difference between two equal-length number arrays. */
export function maxAbsDiff(a: readonly number[], b: readonly number[]): number {
  expect(a.length).toBe(b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/** Frames the current scene's viewport has drawn (`window.__qlab.frames`, set by the shell). */
export function framesDrawn(page: Page): Promise<number> {
  return page.evaluate(() => (window as unknown as { __qlab: { frames: number } }).__qlab.frames);
}

/** The JS heap in use after a forced garbage collection (Chrome DevTools Protocol). */
export async function jsHeapAfterGc(page: Page): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = (await cdp.send('Runtime.getHeapUsage')) as { usedSize: number };
  await cdp.detach();
  return usedSize;
}

/** Waits until the viewport has drawn `n` more frames than now. */
export async function waitFrames(page: Page, n: number, timeoutMs = 120_000): Promise<void> {
  const start = await framesDrawn(page);
  await page.waitForFunction(
    (target) => (window as unknown as { __qlab: { frames: number } }).__qlab.frames >= target,
    start + n,
    { timeout: timeoutMs, polling: 100 },
  );
}

/**
 * The JS heap's growth (bytes, after a forced GC at each end) over `windows` consecutive windows
 * of `frames` frames each, after `warmup` frames. A frame loop that keeps what it allocates grows
 * the heap in every window; a one-off growth (the JIT, three.js's caches, a late first upload)
 * shows in one window only. So a test asserts on the smallest growth.
 */
export async function heapGrowthPerWindow(
  page: Page,
  { warmup, frames, windows = 2 }: { warmup: number; frames: number; windows?: number },
): Promise<number[]> {
  await waitFrames(page, warmup, 300_000);
  const growth: number[] = [];
  let before = await jsHeapAfterGc(page);
  for (let w = 0; w < windows; w++) {
    await waitFrames(page, frames, 300_000);
    const after = await jsHeapAfterGc(page);
    growth.push(after - before);
    before = after;
  }
  return growth;
}

/** A derivation line as the page shows it: its TeX (annotation), visible text and MathML numbers. */
export interface ShownLine {
  readonly tex: string;
  readonly html: string;
  readonly mathml: string;
  /** Whether its typeset formula is the one marked at the previous read (written in place since). */
  readonly marked: boolean;
}

/** Reads every derivation line, and marks each typeset formula (see `ShownLine.marked`). */
export function readDerivation(page: Page): Promise<ShownLine[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.deriv-math')].map((el) => {
      const k = el.querySelector('.katex') as (Element & { __mark?: boolean }) | null;
      const marked = !!k?.__mark;
      if (k) k.__mark = true;
      return {
        marked,
        tex: el.querySelector('annotation')?.textContent ?? '',
        html: el.querySelector('.katex-html')?.textContent ?? '',
        mathml: [...el.querySelectorAll('.katex-mathml mn')].map((n) => n.textContent).join(' '),
      };
    }),
  );
}

/** What KaTeX makes of each line's TeX (its annotation) is what the page shows, digit for digit. */
export function expectAsTypeset(lines: readonly ShownLine[]): void {
  const text = (s: string): string =>
    s
      .replace(/<[^>]*>/g, '')
      .replace(/&amp;/g, '&')
      .replace(/&lt;/g, '<')
      .replace(/&gt;/g, '>')
      .replace(/&quot;/g, '"')
      .replace(/&#x27;/g, "'");
  for (const line of lines) {
    const fresh = katex.renderToString(line.tex, { displayMode: true, output: 'htmlAndMathml' });
    const [mml, html] = fresh.split('<span class="katex-html"');
    expect(line.html, line.tex).toBe(text(`<x${html}`));
    expect(line.mathml, line.tex).toBe([...mml.matchAll(/<mn>([^<]*)<\/mn>/g)].map((m) => m[1]).join(' '));
  }
}
