/**
 * Twenty embeds on one page: course notes with twenty `data-qlab` figures made by
 * embed.js (tests/e2e/fixtures/many-embeds.html), on a host page of another origin, scrolled from
 * top to bottom with the mouse wheel held over the figures. At every step: never more than 8 live
 * WebGL contexts (an embed scrolled away gives its context back), every figure in view draws, the
 * wheel over a figure that was not clicked scrolls the page (no embed captures it), and at the end
 * no console error on the host page or in any frame.
 *
 * One page, stepped through: it is one of the longer browser tests, so it checks each figure once.
 */
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { expect, test, type Frame, type Page } from '@playwright/test';
import { drawnPixels, watchConsole } from './helpers';

const FIGURES = 20;
const MAX_LIVE = 8;
const VIEW = { width: 1280, height: 720 };

let server: Server;
let HOST = '';
test.beforeAll(async ({ baseURL }) => {
  const page = readFileSync(new URL('./fixtures/many-embeds.html', import.meta.url), 'utf8').replaceAll(
    '__APP__',
    new URL(baseURL!).origin,
  );
  server = createServer((req, res) => {
    const ok = new URL(req.url ?? '/', 'http://x').pathname === '/notes.html';
    res.writeHead(ok ? 200 : 404, { 'content-type': 'text/html' });
    res.end(ok ? page : '');
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', () => r()));
  const addr = server.address();
  HOST = `http://127.0.0.1:${typeof addr === 'object' && addr ? addr.port : 0}`;
});
test.afterAll(() => new Promise<void>((r) => server.close(() => r())));

test.use({ viewport: VIEW });

interface FrameInfo {
  mounted: boolean;
  frames: number;
  ready: string;
  wheelZoom: boolean;
}

/** What a frame's lab says about itself (`window.__qlab`), or null while it has not started. */
function info(frame: Frame): Promise<FrameInfo | null> {
  return frame
    .evaluate(() => {
      const q = (window as unknown as { __qlab?: { mounted: boolean; frames: number; wheelZoom: boolean } })
        .__qlab;
      if (!q) return null;
      return {
        mounted: q.mounted,
        frames: q.frames,
        wheelZoom: q.wheelZoom,
        ready: document.documentElement.dataset.qlabReady ?? '',
      };
    })
    .catch(() => null);
}

/** The lab frames on the page, by their figure's number. */
async function labFrames(page: Page): Promise<Map<number, Frame>> {
  const out = new Map<number, Frame>();
  for (const frame of page.frames()) {
    const el = await frame.frameElement().catch(() => null);
    if (!el) continue;
    const id = await el.evaluate((f) => f.parentElement?.id ?? '');
    const m = /^fig-(\d+)$/.exec(id);
    if (m) out.set(Number(m[1]), frame);
  }
  return out;
}

/** Lab frames that exist, and live WebGL contexts among them (the frames whose view is mounted). */
async function census(page: Page): Promise<{ frames: number; live: number }> {
  const frames = await labFrames(page);
  let live = 0;
  for (const frame of frames.values()) if ((await info(frame))?.mounted) live++;
  return { frames: frames.size, live };
}

/** The figures at least half in view, each with the part of its box inside the viewport. */
function figuresInView(
  page: Page,
): Promise<{ n: number; clip: { x: number; y: number; width: number; height: number } }[]> {
  return page.evaluate(() => {
    const out: { n: number; clip: { x: number; y: number; width: number; height: number } }[] = [];
    document.querySelectorAll<HTMLElement>('[data-qlab]').forEach((el) => {
      const r = el.getBoundingClientRect();
      const top = Math.max(0, r.top);
      const bottom = Math.min(innerHeight, r.bottom);
      if (bottom - top < r.height / 2) return;
      out.push({
        n: Number(el.id.slice(4)),
        clip: { x: r.left, y: top, width: r.width, height: bottom - top },
      });
    });
    return out;
  });
}

test('twenty embeds, scrolled top to bottom: at most 8 live contexts, each in view draws, the wheel scrolls the page', async ({
  page,
}) => {
  test.setTimeout(240_000);
  const con = watchConsole(page);
  await page.goto(`${HOST}/notes.html`);
  await expect(page.locator('[data-qlab]')).toHaveCount(FIGURES);
  // The pointer rests over the middle of the column, where the figures pass under it.
  await page.mouse.move(VIEW.width / 2, VIEW.height / 2);

  const drew = new Set<number>();
  let maxLive = 0;
  let maxFrames = 0;
  let wheelsOverFigure = 0;
  for (let step = 0; step < 80; step++) {
    // Every figure wholly in view loads, draws, and keeps the wheel for the page (not clicked).
    for (const { n, clip } of await figuresInView(page)) {
      if (drew.has(n)) continue;
      await expect
        .poll(
          async () => {
            const f = (await labFrames(page)).get(n);
            const i = f ? await info(f) : null;
            return Boolean(i?.mounted && i.ready && i.frames > 0);
          },
          { message: `figure ${n} mounts and draws`, timeout: 30_000, intervals: [100, 200] },
        )
        .toBe(true);
      const frame = (await labFrames(page)).get(n)!;
      expect((await info(frame))!.wheelZoom, `figure ${n}: the wheel does not zoom before a click`).toBe(
        false,
      );
      // What the reader sees of it: the page's pixels where the figure is (no scrolling to it).
      expect((await drawnPixels(page, { clip })).drawn, `figure ${n} draws`).toBeGreaterThan(2000);
      drew.add(n);
      if (n === 1) {
        // The reader moves figure 1 to its step 3 (here through the frame's own protocol, not a
        // click, which would give the wheel to the figure); embed.js hears the frame's qlab:state.
        const heard = page.evaluate(
          () =>
            new Promise<void>((resolve) =>
              addEventListener(
                'message',
                (e: MessageEvent<{ type?: string; params?: { step?: number } }>) => {
                  if (e.data?.type === 'qlab:state' && e.data.params?.step === 3) resolve();
                },
              ),
            ),
        );
        await frame.evaluate(() => postMessage({ type: 'qlab:set-state', params: { step: 3 } }, '*'));
        await heard;
      }
    }
    const { frames, live } = await census(page);
    maxLive = Math.max(maxLive, live);
    maxFrames = Math.max(maxFrames, frames);
    expect(live, `live WebGL contexts at scroll step ${step}`).toBeLessThanOrEqual(MAX_LIVE);
    // embed.js unloads the frames far out of view: the page does not hold twenty labs at once.
    expect(frames, `lab frames at scroll step ${step}`).toBeLessThanOrEqual(FIGURES / 2);

    const before = await page.evaluate(() => scrollY);
    const bottom = await page.evaluate(() => document.documentElement.scrollHeight - innerHeight);
    if (before >= bottom - 1) break;
    // The wheel over whatever is under the pointer: a figure's frame most of the time.
    const overFigure = await page.evaluate(
      ([x, y]) => document.elementFromPoint(x, y)?.tagName === 'IFRAME',
      [VIEW.width / 2, VIEW.height / 2],
    );
    await page.mouse.wheel(0, 600);
    await expect
      .poll(() => page.evaluate(() => scrollY), {
        intervals: [50, 100],
        message: `the wheel scrolls the page at step ${step}${overFigure ? ' (over a figure)' : ''}`,
      })
      .toBeGreaterThan(before);
    if (overFigure) wheelsOverFigure++;
  }

  expect([...drew].sort((a, b) => a - b)).toEqual(Array.from({ length: FIGURES }, (_, i) => i + 1));
  expect(wheelsOverFigure, 'the wheel was turned over figures').toBeGreaterThan(FIGURES / 2);
  expect(maxLive).toBeGreaterThan(0);
  test.info().annotations.push({
    type: 'census',
    description: `at most ${maxLive} live WebGL contexts and ${maxFrames} lab frames at once`,
  });

  // Figure 1 was changed by its reader, then unloaded far above: back at the top it is made again
  // in the state it was left in.
  expect((await labFrames(page)).has(1)).toBe(false);
  await page.evaluate(() => scrollTo(0, 0));
  await expect
    .poll(
      async () => {
        const f = (await labFrames(page)).get(1);
        return f ? ((await info(f))?.ready ?? '') : '';
      },
      { timeout: 30_000, intervals: [100, 200] },
    )
    .toBe('algebra');
  const again = (await labFrames(page)).get(1)!;
  expect(new URL(again.url()).searchParams.get('step')).toBe('3');
  con.expectNone();
});
