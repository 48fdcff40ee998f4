/**
 * The app shell in a real Chromium: every registered scene loads and draws, the URL round trip, the
 * protocol, presenter keys, embed mode, languages, a lost WebGL context, and no WebGL at all.
 */
import { expect, test, type Page } from '@playwright/test';
import {
  expectDrawn,
  expectFormulas,
  framesDrawn,
  getState,
  openScene,
  setState,
  watchConsole,
} from './helpers';
import { mul } from '../../src/math';

/** The scene ids, read from the page's own scene menu (so new scenes are covered automatically). */
async function sceneIds(page: Page): Promise<string[]> {
  return page
    .locator('.scene-menu a[data-scene]')
    .evaluateAll((as) => as.map((a) => (a as HTMLElement).dataset.scene!));
}

test.use({ viewport: { width: 900, height: 600 } });

test('every registered scene loads, draws, and renders its formulas without errors', async ({ page }) => {
  test.setTimeout(240_000);
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&lang=en', 'algebra');
  const ids = await sceneIds(page);
  expect(ids[0]).toBe('algebra');
  for (const id of ids) {
    await openScene(page, `scene=${id}&lang=en`, id);
    await expect(page.locator('.view-message'), id).toBeHidden();
    await expectDrawn(page, 1500);
    await expectFormulas(page);
    const state = await getState(page);
    expect(state.scene).toBe(id);
  }
  consoleWatch.expectNone();
});

test('KaTeX fonts come from the build (same origin) and load', async ({ page }) => {
  await openScene(page, 'scene=algebra&step=1&lang=en', 'algebra');
  await expectFormulas(page);
  await page.waitForFunction(() =>
    [...document.fonts].some((f) => f.status === 'loaded' && /KaTeX/.test(f.family)),
  );
  const info = await page.evaluate(() => {
    const loaded = [...document.fonts].filter((f) => f.status === 'loaded').map((f) => f.family);
    const urls = performance
      .getEntriesByType('resource')
      .map((e) => e.name)
      .filter((n) => /\.(woff2?|ttf)(\?|$)/.test(n));
    return { loaded, urls, origin: location.origin };
  });
  expect(info.loaded.some((f) => /KaTeX_Main/.test(f))).toBe(true);
  expect(info.urls.length).toBeGreaterThan(0);
  for (const u of info.urls) expect(new URL(u).origin).toBe(info.origin);
});

test('URL round trip: load a URL, read the state back, move a control, the URL follows', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&p=1,2,0,-1&q=0,1,0,0&step=3&lang=es', 'algebra');
  const s = await getState(page);
  expect(s.scene).toBe('algebra');
  expect(s.params.p).toEqual([1, 2, 0, -1]);
  expect(s.params.q).toEqual([0, 1, 0, 0]);
  expect(s.params.step).toBe(3);
  expect(s.params.lang).toBe('es');
  expect(s.derived.pq).toEqual([...mul([1, 2, 0, -1], [0, 1, 0, 0])]);
  expect(s.derived.qp).toEqual([...mul([0, 1, 0, 0], [1, 2, 0, -1])]);
  // Type a new scalar part of p into its number field: the URL is rewritten with the new value.
  const field = page.locator('.ctl[data-param="p"] input[type="number"]').first();
  await field.fill('-1.5');
  await field.press('Enter');
  await expect.poll(() => new URL(page.url()).searchParams.get('p')).toBe('-1.5,2,0,-1');
  expect(new URL(page.url()).searchParams.get('step')).toBe('3');
  const after = await getState(page);
  expect(after.derived.pq).toEqual([...mul([-1.5, 2, 0, -1], [0, 1, 0, 0])]);
  // Parsed values and URL strings both work in qlab:set-state.
  const framesBefore = await framesDrawn(page);
  const set = await setState(page, { q: [0, 0, 1, 0], step: '2' });
  expect(set.params.q).toEqual([0, 0, 1, 0]);
  expect(set.params.step).toBe(2);
  await expect.poll(() => framesDrawn(page)).toBeGreaterThan(framesBefore);
  await expect.poll(() => new URL(page.url()).searchParams.get('q')).toBe('0,0,1,0');
  consoleWatch.expectNone();
});

test('presenter keys move the step and the URL follows; keys in a text field stay there', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&step=1&lang=en', 'algebra');
  const step = (): string | null => new URL(page.url()).searchParams.get('step');
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('ArrowRight');
  await expect.poll(step).toBe('2');
  await page.keyboard.press('PageDown');
  await expect.poll(step).toBe('3');
  await page.keyboard.press('Space');
  await expect.poll(step).toBe('4');
  await page.keyboard.press('PageUp');
  await expect.poll(step).toBe('3');
  await page.keyboard.press('ArrowLeft');
  await expect.poll(step).toBe('2');
  await page.keyboard.press('End');
  await expect.poll(step).toBe('9');
  await expect(page.locator('.step-indicator')).toContainText('Step 9 of 9');
  await page.keyboard.press('Home');
  await expect.poll(step).toBe('1');
  expect((await getState(page)).params.step).toBe(1);
  // An arrow key in a number field edits the field, not the step.
  const field = page.locator('.ctl[data-param="q"] input[type="number"]').first();
  await field.focus();
  await page.keyboard.press('ArrowRight');
  expect(step()).toBe('1');
  await field.blur();
  // P toggles the projector theme, ? the help overlay (Escape closes it), B blanks the screen.
  await page.keyboard.press('p');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'projector');
  await page.keyboard.press('p');
  await expect(page.locator('html')).not.toHaveAttribute('data-theme', 'projector');
  await page.keyboard.press('?');
  await expect(page.locator('dialog.help-dialog')).toBeVisible();
  await expect(page.locator('dialog.help-dialog')).toContainText('PageDown');
  await page.keyboard.press('Escape');
  await expect(page.locator('dialog.help-dialog')).toBeHidden();
  await page.keyboard.press('b');
  await expect(page.locator('.blank')).toBeVisible();
  await page.keyboard.press('b');
  await expect(page.locator('.blank')).toBeHidden();
  // 1–9 jump to a scene (the second one, when there is one).
  const ids = await sceneIds(page);
  if (ids.length > 1) {
    await page.keyboard.press('2');
    await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', ids[1], { timeout: 30_000 });
    await expect(page.locator('.view-message')).toBeHidden();
    expect(new URL(page.url()).searchParams.get('scene')).toBe(ids[1]);
    await page.keyboard.press('1');
    await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra', { timeout: 30_000 });
  }
  consoleWatch.expectNone();
});

test('embed mode hides the chrome, fills the frame, and zooms with the wheel only after a click', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&embed=1&lang=en', 'algebra');
  await expect(page.locator('.app-header')).toBeHidden();
  await expect(page.locator('.scene-menu')).toBeHidden();
  await expect(page.locator('canvas.qlab-canvas')).toBeVisible();
  await expectDrawn(page, 1500);
  await expectFormulas(page);
  const wheel = (): Promise<boolean> =>
    page.evaluate(() => (window as unknown as { __qlab: { wheelZoom: boolean } }).__qlab.wheelZoom);
  expect(await wheel()).toBe(false);
  const box = (await page.locator('canvas.qlab-canvas').boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  expect(await wheel()).toBe(true);
  await page.mouse.move(box.x + box.width + 40, box.y + box.height + 40);
  await page.mouse.move(1, 1);
  await expect.poll(wheel).toBe(false);
  consoleWatch.expectNone();
});

test('lang=es switches the text and <html lang>; the language menu switches back', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&lang=es', 'algebra');
  await expect(page.locator('html')).toHaveAttribute('lang', 'es');
  await expect(page.locator('.step-indicator')).toContainText('Paso 1 de 9');
  await expect(page.locator('.deriv-title').first()).toContainText('Los cuaterniones de Hamilton');
  await expect(page.locator('[data-tool="conventions"]')).toHaveText('Convenciones');
  await page.locator('select[data-tool="lang"]').selectOption('en');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.locator('.step-indicator')).toContainText('Step 1 of 9');
  await expect.poll(() => new URL(page.url()).searchParams.get('lang')).toBe('en');
  consoleWatch.expectNone();
});

test('a WebGL context lost and restored (WEBGL_lose_context) draws again', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&step=2&lang=en', 'algebra');
  await expectDrawn(page, 1500);
  await page.evaluate(() => {
    const c = document.querySelector('canvas.qlab-canvas') as HTMLCanvasElement;
    const gl = c.getContext('webgl2')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose = gl.getExtension('WEBGL_lose_context')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
  });
  await expect(page.locator('.view-message')).toBeVisible();
  const before = await framesDrawn(page);
  await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
  await expect(page.locator('.view-message')).toBeHidden();
  await expect.poll(() => framesDrawn(page)).toBeGreaterThan(before);
  await expectDrawn(page, 1500);
  consoleWatch.expectNone();
});

test('without WebGL the derivation and controls still work and a message says so', async ({ page }) => {
  await page.addInitScript(() => {
    const orig = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement,
      kind: string,
      ...rest: unknown[]
    ) {
      if (/webgl/.test(kind)) return null;
      return (orig as (...a: unknown[]) => RenderingContext | null).call(this, kind, ...rest);
    } as typeof orig;
  });
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&step=3&lang=en', 'algebra');
  await expect(page.locator('.view-message')).toContainText('3D view is unavailable');
  await expect(page.locator('canvas.qlab-canvas')).toHaveCount(0);
  await expectFormulas(page);
  const field = page.locator('.ctl[data-param="p"] input[type="number"]').first();
  await field.fill('2');
  await field.press('Enter');
  await expect.poll(async () => (await getState(page)).params.p).toEqual([2, 1, 0, 0]);
  consoleWatch.expectNone();
});

test('the protocol from a real host page: two iframes kept in sync (public/embed-example.html)', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await page.goto('./embed-example.html');
  const left = page.frameLocator('#left');
  const right = page.frameLocator('#right');
  await expect(left.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra');
  await expect(right.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra');
  await expect(left.locator('.app-header')).toBeHidden();
  await expect(page.locator('#log')).toContainText('left: ready');
  await expect(page.locator('#log')).toContainText(/left: content height \d+ px/);
  // The host asks the left frame to change q; the right frame follows through the host page.
  await page.locator('#set-i').click();
  const stateOf = (frameId: string): Promise<unknown> =>
    page.evaluate(
      (fid) =>
        new Promise((resolve) => {
          const f = document.getElementById(fid) as HTMLIFrameElement;
          // An id of our own: the host page forwards only change notifications and the answers
          // to its own buttons, and we take only the answer to this request.
          const id = `test-${Math.random()}`;
          const on = (e: MessageEvent): void => {
            if (e.source === f.contentWindow && e.data?.type === 'qlab:state' && e.data.id === id) {
              window.removeEventListener('message', on);
              resolve(e.data);
            }
          };
          window.addEventListener('message', on);
          f.contentWindow!.postMessage({ type: 'qlab:get-state', id }, location.origin);
        }),
      frameId,
    );
  const rightState = (): Promise<unknown> => stateOf('right');
  await expect
    .poll(async () => ((await rightState()) as { params: { q: number[] } }).params.q)
    .toEqual([0, 1, 0, 0]);
  const s = (await rightState()) as { scene: string; derived: { pq: number[]; quaternion: number[] } };
  expect(s.scene).toBe('algebra');
  expect(s.derived.quaternion).toEqual([0, 1, 0, 0]);
  expect(s.derived.pq).toEqual([...mul([0.5, 1, 0, 0], [0, 1, 0, 0])]);
  // A reader's change inside the right frame (a presenter key) reaches the left one through the
  // right frame's change notification and the host page.
  const stepBefore = ((await stateOf('left')) as { params: { step: number } }).params.step;
  await right.locator('canvas.qlab-canvas').click();
  await page.keyboard.press('ArrowRight');
  await expect
    .poll(async () => ((await stateOf('left')) as { params: { step: number } }).params.step)
    .toBe(stepBefore + 1);
  expect(((await rightState()) as { params: { step: number } }).params.step).toBe(stepBefore + 1);
  // Off-screen embeds give their WebGL contexts back and come back when scrolled into view.
  const mounted = (id: string): Promise<boolean> =>
    page.evaluate((fid) => {
      const w = (document.getElementById(fid) as HTMLIFrameElement).contentWindow as unknown as {
        __qlab: { mounted: boolean };
      };
      return w.__qlab.mounted;
    }, id);
  await page.locator('#end').scrollIntoViewIfNeeded();
  await expect.poll(() => mounted('left'), { timeout: 15_000 }).toBe(false);
  await expect(left.locator('canvas.qlab-canvas')).toHaveCount(0);
  await page.locator('#left').scrollIntoViewIfNeeded();
  await expect.poll(() => mounted('left'), { timeout: 15_000 }).toBe(true);
  await expect(left.locator('canvas.qlab-canvas')).toHaveCount(1);
  consoleWatch.expectNone();
});

test('nothing renders while nothing moves; reduced motion turns the animation into a jump', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openScene(page, 'scene=algebra&step=1&lang=en', 'algebra');
  const idle = await framesDrawn(page);
  await page.waitForTimeout(700);
  expect(await framesDrawn(page)).toBe(idle);
  // Step 2 turns the body from 1 to q/|q|: with reduced motion in one frame or two, not an animation.
  await setState(page, { step: 2 });
  await expect.poll(() => framesDrawn(page)).toBeGreaterThan(idle);
  await page.waitForTimeout(900);
  const after = await framesDrawn(page);
  expect(after - idle).toBeLessThanOrEqual(3);
  await page.waitForTimeout(500);
  expect(await framesDrawn(page)).toBe(after);
  consoleWatch.expectNone();
});

test('Share / embed shows this exact view as a URL and an iframe snippet; Conventions lists them', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&q=0,1,0,0&step=4&lang=en', 'algebra');
  await page.locator('[data-tool="share"]').click();
  const url = page.locator('#share-url');
  await expect(url).toBeVisible();
  const shared = new URL(await url.inputValue());
  expect(shared.searchParams.get('scene')).toBe('algebra');
  expect(shared.searchParams.get('q')).toBe('0,1,0,0');
  expect(shared.searchParams.get('step')).toBe('4');
  expect(shared.searchParams.get('lang')).toBe('en');
  const snippet = await page.locator('#share-iframe').inputValue();
  expect(snippet).toMatch(/^<iframe src="[^"]*&amp;embed=1" title="Quaternion Lab: Quaternion algebra"/);
  await page.keyboard.press('Escape');
  await page.locator('[data-tool="conventions"]').click();
  const conv = page.locator('dialog.conventions-dialog');
  await expect(conv).toBeVisible();
  await expect(conv).toContainText('scalar first');
  await expect(conv).toContainText('counter-clockwise seen from the tip of u');
  await expect(conv).toContainText('Rz(ψ)·Ry(φ)·Rx(θ)');
  consoleWatch.expectNone();
});

test('a burst of 2,000 messages from a host page is absorbed: every id answered, the last values win, the frame keeps drawing', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const consoleWatch = watchConsole(page);
  // A host page of the same origin with one embed (served by the test itself).
  await page.route('**/burst-host.html', (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: '<!doctype html><title>host</title><link rel="icon" href="data:,"><iframe id="f" src="./?scene=algebra&embed=1&lang=en" width="640" height="420" style="border:0"></iframe>',
    }),
  );
  await page.goto('./burst-host.html');
  const frame = page.frameLocator('#f');
  await expect(frame.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra');
  const result = await page.evaluate(async () => {
    const f = (document.getElementById('f') as HTMLIFrameElement).contentWindow!;
    const qlab = (f as unknown as { __qlab: { frames: number } }).__qlab;
    const expected = new Set<string>();
    const answers = new Map<string, { q: number[]; step: number }>();
    let lastQ: number[] = [];
    const done = new Promise<void>((resolve) => {
      window.addEventListener('message', (e) => {
        const d = e.data as { type?: string; id?: string; params?: { q: number[]; step: number } };
        if (e.source !== f || d?.type !== 'qlab:state' || typeof d.id !== 'string') return;
        answers.set(d.id, d.params!);
        if (answers.size === expected.size) resolve();
      });
    });
    // The frame's own animation frames while the burst is absorbed: the page must keep drawing.
    let ticks = 0;
    let ticking = true;
    const tick = (): void => {
      ticks++;
      if (ticking) f.requestAnimationFrame(tick);
    };
    f.requestAnimationFrame(tick);
    const framesBefore = qlab.frames;
    const junk: unknown[] = [
      null,
      42,
      'qlab:set-state',
      [],
      { type: 'qlab:set-state', params: 'q=0,0,0,0', id: 'junk-a' },
      { type: 'qlab:set-state', params: [1, 2], id: 'junk-b' },
      { type: 'other' },
    ];
    const start = performance.now();
    for (let i = 0; i < 2000; i++) {
      if (i % 4 === 3) {
        f.postMessage(junk[i % junk.length], '*');
        continue;
      }
      const id = `burst-${i}`;
      expected.add(id);
      if (i % 10 === 0) {
        // Valid shape, bad values: answered, validated like the URL (a notice, the value kept).
        f.postMessage({ type: 'qlab:set-state', params: { q: [0, 0, 0, 0], step: 99 }, id }, '*');
        continue;
      }
      lastQ = [1, (i % 7) / 4, (i % 5) / 2, 0.5];
      f.postMessage({ type: 'qlab:set-state', params: { q: lastQ, step: 1 + (i % 8) }, id }, '*');
    }
    const lastStep = 1 + (1998 % 8);
    await done;
    const elapsedMs = performance.now() - start;
    // Absorbed within a frame or two on a quiet machine: the draw that shows the final state comes
    // in the frame after the answers, so wait for it before counting what was drawn.
    await new Promise<void>((r) => f.requestAnimationFrame(() => f.requestAnimationFrame(() => r())));
    ticking = false;
    return {
      expected: expected.size,
      answered: [...expected].filter((id) => answers.has(id)).length,
      last: answers.get('burst-1998'),
      lastQ,
      lastStep,
      elapsedMs,
      ticks,
      drawn: qlab.frames - framesBefore,
    };
  });
  expect(result.expected).toBe(1500);
  expect(result.answered).toBe(result.expected);
  // The answer to the last request says the final state: the last valid values won.
  expect(result.last!.q).toEqual(result.lastQ);
  expect(result.last!.step).toBe(result.lastStep);
  // The frame kept producing animation frames and drew the changes while it absorbed the burst.
  test.info().annotations.push({
    type: 'burst',
    description: `${result.elapsedMs.toFixed(0)} ms, ${result.ticks} animation frames, ${result.drawn} drawn`,
  });
  expect(result.ticks).toBeGreaterThan(0);
  expect(result.drawn).toBeGreaterThan(0);
  // A generous bound (about a second here on a free machine; software GL, shared cores).
  expect(result.elapsedMs).toBeLessThan(60_000);
  const s = await frame.locator('html').evaluate(() => location.search);
  expect(new URLSearchParams(s).get('q')).toBe(result.lastQ.join(','));
  consoleWatch.expectNone();
});

test('the derivation re-typesets only the lines whose TeX changed', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=algebra&step=1&lang=en', 'algebra');
  await expectFormulas(page);
  // Tag every typeset formula and remember its TeX (KaTeX keeps the source in the MathML annotation).
  const before = await page.evaluate(() =>
    [...document.querySelectorAll('.deriv-math')].map((m, i) => {
      const k = m.querySelector('.katex') as (HTMLElement & { __tag?: number }) | null;
      if (k) k.__tag = i;
      return m.querySelector('annotation')?.textContent ?? '';
    }),
  );
  expect(before.length).toBeGreaterThan(1);
  // Change q only: the lines that do not mention q's numbers keep their typeset nodes.
  await setState(page, { q: [2, 0, 1, 1] });
  await expect
    .poll(() => page.evaluate(() => document.querySelector('.deriv-math annotation')?.textContent ?? ''))
    .not.toBe('');
  const after = await page.evaluate(() =>
    [...document.querySelectorAll('.deriv-math')].map((m) => ({
      tex: m.querySelector('annotation')?.textContent ?? '',
      tag: (m.querySelector('.katex') as (HTMLElement & { __tag?: number }) | null)?.__tag ?? null,
    })),
  );
  expect(after.length).toBe(before.length);
  let kept = 0;
  let redone = 0;
  after.forEach((line, i) => {
    if (line.tex === before[i]) {
      expect(line.tag, `line ${i} kept its TeX, so it must not be typeset again`).toBe(i);
      kept++;
    } else {
      expect(line.tag, `line ${i} changed, so it is typeset again`).toBeNull();
      redone++;
    }
  });
  expect(kept).toBeGreaterThan(0);
  expect(redone).toBeGreaterThan(0);
  consoleWatch.expectNone();
});
