/**
 * The reveal.js plugin (src/embed/reveal.ts -> dist/reveal-qlab.js) in a real reveal.js deck (the npm
 * package, a dev dependency), served from a server of the test's own (another origin than the lab):
 * on the slide holding a scene, next and previous first walk the scene's steps, then the slides; the
 * scene keeps its state when the deck leaves the slide and comes back; the overview shows a still.
 */
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { resolve } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { watchConsole } from './helpers';

let server: Server;
let HOST = '';
const REVEAL = resolve('node_modules/reveal.js/dist');
let deckHtml = '';

test.beforeAll(async () => {
  server = createServer((req, res) => {
    const path = new URL(req.url ?? '/', 'http://x').pathname;
    if (path === '/deck.html') {
      res.writeHead(200, { 'content-type': 'text/html' });
      res.end(deckHtml);
      return;
    }
    const file = { '/reveal.js': 'reveal.js', '/reveal.css': 'reveal.css', '/white.css': 'theme/white.css' }[
      path
    ];
    if (!file) {
      res.writeHead(404);
      res.end();
      return;
    }
    res.writeHead(200, { 'content-type': path.endsWith('.js') ? 'text/javascript' : 'text/css' });
    res.end(readFileSync(resolve(REVEAL, file)));
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', () => r()));
  const addr = server.address();
  HOST = `http://127.0.0.1:${typeof addr === 'object' && addr ? addr.port : 0}`;
});
test.afterAll(() => new Promise<void>((r) => server.close(() => r())));

async function openDeck(page: Page, app: string): Promise<void> {
  deckHtml = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Lecture</title>
    <link rel="icon" href="data:,"><link rel="stylesheet" href="/reveal.css"><link rel="stylesheet" href="/white.css">
    </head><body><div class="reveal"><div class="slides">
      <section><h2>Quaternions</h2></section>
      <section><h3>The double cover</h3><div id="lab" data-qlab="scene=double-cover&step=1" data-qlab-height="460"></div></section>
      <section><h2>Questions?</h2></section>
    </div></div>
    <script src="/reveal.js"></script><script src="${app}/reveal-qlab.js"></script>
    <script>window.deckReady = Reveal.initialize({ hash: false, transition: 'none', plugins: [RevealQlab] });</script>
    </body></html>`;
  await page.goto(`${HOST}/deck.html`);
  await page.waitForFunction(() =>
    (window as unknown as { Reveal?: { isReady(): boolean } }).Reveal?.isReady(),
  );
}

/** The scene's step, as the lab answers it. */
function frameStep(page: Page): Promise<number> {
  return page.evaluate(async () => {
    const lab = await window.QuaternionLab!.embed(document.getElementById('lab')!);
    return Number((await lab.get()).params.step);
  });
}

function slideIndex(page: Page): Promise<number> {
  return page.evaluate(
    () => (window as unknown as { Reveal: { getIndices(): { h: number } } }).Reveal.getIndices().h,
  );
}

test('next and previous walk the scene’s steps, then the slides; the scene keeps its state', async ({
  page,
  baseURL,
}) => {
  test.setTimeout(180_000);
  const con = watchConsole(page);
  await openDeck(page, new URL(baseURL!).origin);
  expect(await slideIndex(page)).toBe(0);
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => slideIndex(page)).toBe(1);
  // The frame draws once its slide is shown; then the plugin knows the step count and adds the
  // slide's fragments (one per step after the first).
  const frame = page.frameLocator('#lab iframe');
  await expect(frame.locator('html')).toHaveAttribute('data-qlab-ready', 'double-cover', { timeout: 60_000 });
  const steps = await page.evaluate(async () =>
    (await window.QuaternionLab!.embed(document.getElementById('lab')!)).get(),
  );
  expect(steps.steps).toBeGreaterThanOrEqual(3);
  await expect(page.locator('section .qlab-step')).toHaveCount(steps.steps - 1);
  expect(await frameStep(page)).toBe(1);
  for (let s = 2; s <= steps.steps; s++) {
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => frameStep(page), { message: `step ${s}` }).toBe(s);
    expect(await slideIndex(page)).toBe(1);
  }
  // Past the last step: the next slide.
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => slideIndex(page)).toBe(2);
  // Back: the scene's slide at its last step, then the steps walk down.
  await page.keyboard.press('ArrowLeft');
  await expect.poll(() => slideIndex(page)).toBe(1);
  expect(await frameStep(page)).toBe(steps.steps);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(() => frameStep(page)).toBe(steps.steps - 1);

  // A parameter changed inside the scene survives leaving the slide and coming back.
  await page.evaluate(async () => {
    const lab = await window.QuaternionLab!.embed(document.getElementById('lab')!);
    await lab.set({ axis: '1,0,0' });
  });
  await page.keyboard.press('ArrowLeft');
  for (let s = steps.steps - 2; s >= 1; s--) await page.keyboard.press('ArrowLeft');
  await expect.poll(() => slideIndex(page)).toBe(0);
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => slideIndex(page)).toBe(1);
  const back = await page.evaluate(async () =>
    (await window.QuaternionLab!.embed(document.getElementById('lab')!)).get(),
  );
  expect(back.params.axis).toEqual([1, 0, 0]);
  expect(back.params.step).toBe(1);

  // The overview shows a still image of the view instead of the live frame.
  await page.keyboard.press('Escape');
  await expect(page.locator('#lab img.qlab-still')).toHaveCount(1, { timeout: 20_000 });
  const src = await page.locator('#lab img.qlab-still').getAttribute('src');
  expect(src).toMatch(/^data:image\/png;base64,/);
  con.expectNone();
});
