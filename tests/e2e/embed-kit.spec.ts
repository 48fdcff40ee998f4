/**
 * embed.js (src/embed/kit.ts, built to dist/embed.js) on a host page of ANOTHER origin: the host page
 * is served by a server of the test's own (another port, so another origin), the lab by the preview
 * server. Declarative divs become lazy iframes; the programmatic API's requests carry ids and resolve
 * the right promise; on('state') hears changes made inside the frame; a frame that never answers
 * rejects with a clear error; destroy() removes the frame.
 */
import { createServer, type Server } from 'node:http';
import { expect, test, type Page } from '@playwright/test';
import { watchConsole } from './helpers';

// The host pages come from a server of the test's own, on another port: another origin, and a real
// loopback one (Chromium does not let a page of unknown address space load from loopback).
let server: Server;
let HOST = '';
const pages = new Map<string, string>();
test.beforeAll(async () => {
  server = createServer((req, res) => {
    const body = pages.get(new URL(req.url ?? '/', 'http://x').pathname);
    res.writeHead(body === undefined ? 404 : 200, { 'content-type': 'text/html' });
    res.end(body ?? '');
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', () => r()));
  const addr = server.address();
  HOST = `http://127.0.0.1:${typeof addr === 'object' && addr ? addr.port : 0}`;
  pages.set('/silent.html', '<!doctype html><title>silent</title>');
});
test.afterAll(() => new Promise<void>((r) => server.close(() => r())));

let pageNo = 0;
async function hostPage(page: Page, baseURL: string, body: string): Promise<void> {
  const app = new URL(baseURL).origin;
  const path = `/notes-${++pageNo}.html`;
  pages.set(
    path,
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course notes</title>
      <link rel="icon" href="data:,"></head><body style="margin:0;font:16px sans-serif">
      <main style="max-width:760px;margin:0 auto">${body}</main>
      <script src="${app}/embed.js"></script></body></html>`,
  );
  await page.goto(`${HOST}${path}`);
}

test('declarative: data-qlab divs become iframes of the lab, the far one only when scrolled near', async ({
  page,
  baseURL,
}) => {
  const con = watchConsole(page);
  await hostPage(
    page,
    baseURL!,
    `<h1>Notes</h1>
     <div id="a" data-qlab="scene=slerp&qs=0.8,0.6,0,0&step=2"></div>
     <div style="height:3000px">text</div>
     <div id="b" data-qlab="scene=algebra&q=0,1,0,0" data-qlab-height="auto"></div>`,
  );
  const a = page.locator('#a iframe');
  await expect(a).toHaveCount(1);
  const src = new URL((await a.getAttribute('src'))!);
  expect(src.origin).toBe(new URL(baseURL!).origin);
  expect(src.searchParams.get('scene')).toBe('slerp');
  expect(src.searchParams.get('qs')).toBe('0.8,0.6,0,0');
  expect(src.searchParams.get('step')).toBe('2');
  expect(src.searchParams.get('embed')).toBe('1');
  // 16:10 by default: the frame's box has that aspect ratio.
  const box = (await a.boundingBox())!;
  expect(box.width / box.height).toBeCloseTo(1.6, 1);
  // The second is far below: not created yet (lazy), created once it nears the viewport.
  await expect(page.locator('#b iframe')).toHaveCount(0);
  await page.locator('#b').scrollIntoViewIfNeeded();
  const b = page.locator('#b iframe');
  await expect(b).toHaveCount(1);
  await b.scrollIntoViewIfNeeded();
  expect(new URL((await b.getAttribute('src'))!).searchParams.get('embedHeight')).toBe('auto');
  // The frame loads its scene: the lab inside reports ready.
  const frame = page.frameLocator('#b iframe');
  await expect(frame.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra', { timeout: 30_000 });
  con.expectNone();
});

test('programmatic: get, set, step, on(state) and its unsubscribe, destroy; ids resolve the right promise', async ({
  page,
  baseURL,
}) => {
  const con = watchConsole(page);
  await hostPage(page, baseURL!, `<div id="lab" style="width:700px"></div>`);
  const result = await page.evaluate(async () => {
    const api = window.QuaternionLab!;
    const el = document.getElementById('lab')!;
    const lab = await api.embed(el, { scene: 'algebra', params: { q: [0, 1, 0, 0], step: 2 }, height: 450 });
    await lab.ready;
    const first = await lab.get();
    // Two requests in flight at once: each answer resolves its own promise.
    const [s3, g] = await Promise.all([lab.set({ step: 3, p: '1,0,0,0' }), lab.get()]);
    const s4 = await lab.step(4);
    return {
      height: lab.iframe!.getBoundingClientRect().height,
      scene: first.scene,
      q: first.derived.q,
      step1: first.params.step,
      steps: first.steps,
      step3: s3.params.step,
      p3: s3.derived.p,
      gStep: g.params.step,
      step4: s4.params.step,
    };
  });
  expect(result.height).toBe(450);
  expect(result.scene).toBe('algebra');
  expect(result.q).toEqual([0, 1, 0, 0]);
  expect(result.step1).toBe(2);
  expect(result.steps).toBeGreaterThanOrEqual(4);
  expect(result.step3).toBe(3);
  expect(result.p3).toEqual([1, 0, 0, 0]);
  expect([2, 3]).toContain(result.gStep);
  expect(result.step4).toBe(4);

  // A change made inside the frame (a presenter key) reaches on('state'); after unsubscribing, no more.
  await page.evaluate(() => {
    const w = window as unknown as { heard: number[]; off: () => void };
    w.heard = [];
    void window.QuaternionLab!.embed(document.getElementById('lab')!).then((lab) => {
      w.off = lab.on('state', (s) => w.heard.push(Number(s.params.step)));
    });
  });
  const frame = page.frameLocator('#lab iframe');
  await frame.locator('canvas').click();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => page.evaluate(() => (window as unknown as { heard: number[] }).heard)).toContain(5);
  const heardBefore = await page.evaluate(() => {
    const w = window as unknown as { heard: number[]; off: () => void };
    w.off();
    return w.heard.length;
  });
  await page.keyboard.press('ArrowLeft');
  // The frame did change (its answer says step 4), and the unsubscribed listener heard nothing of it.
  await expect
    .poll(() =>
      page.evaluate(
        async () =>
          (await (await window.QuaternionLab!.embed(document.getElementById('lab')!)).get()).params.step,
      ),
    )
    .toBe(4);
  await page.waitForTimeout(400);
  expect(await page.evaluate(() => (window as unknown as { heard: number[] }).heard.length)).toBe(
    heardBefore,
  );

  // destroy(): the iframe goes, and later requests reject.
  const destroyed = await page.evaluate(async () => {
    const lab = await window.QuaternionLab!.embed(document.getElementById('lab')!);
    lab.destroy();
    const err = await lab.get().then(
      () => '',
      (e: Error) => e.message,
    );
    return { frames: document.querySelectorAll('#lab iframe').length, err };
  });
  expect(destroyed.frames).toBe(0);
  expect(destroyed.err).toMatch(/destroyed/);
  con.expectNone();
});

test('a frame that never answers rejects with a clear error after the timeout', async ({ page, baseURL }) => {
  await hostPage(page, baseURL!, `<div id="lab"></div>`);
  const message = await page.evaluate(async (host) => {
    const lab = await window.QuaternionLab!.embed(document.getElementById('lab')!, {
      base: `${host}/silent.html`,
      timeoutMs: 1200,
    });
    return lab.get().then(
      () => 'answered',
      (e: Error) => e.message,
    );
  }, HOST);
  expect(message).toMatch(/no answer to qlab:get-state within 1200 ms/);
  expect(message).toContain(`${HOST}/silent.html`);
  expect(new URL(page.url()).origin).not.toBe(new URL(baseURL!).origin);
});
