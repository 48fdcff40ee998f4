/**
 * Scene `stereographic` in a real Chromium, through `qlab:state`: each step's `derived` says what the
 * step shows (steps opened by URL with only `step` get their preset; reached by messages they play
 * to it), every derived field checked against src/math here in Node; the presenter keys play the
 * rotation with live values that agree with the panel and the derivation; Spanish; embed; the 3D
 * labels do not overlap; the step's objects fill at least half of the view's shorter side.
 */
import { expect, test, type Page } from '@playwright/test';

// Software WebGL on shared cores: a page load alone can take half a minute here.
test.setTimeout(180_000);
import {
  fromAxisAngle,
  hopf,
  inverseStereographic,
  inverseStereographicS2,
  mobiusApply,
  rotate,
  stereographicS2,
  type Mobius,
  type Quat,
  type Vec3,
} from '../../src/math';
import {
  drawnPixels,
  expectDrawn,
  expectFormulas,
  getState,
  openScene,
  setState,
  watchConsole,
} from './helpers';

type D = Record<string, unknown>;
const mob = (d: D): Mobius => {
  const m = d.mobius as Record<string, [number, number]>;
  return [...m.a, ...m.b, ...m.c, ...m.d];
};

/** Waits until the state satisfies `ok` (an animation or a queued change may still be on its way). */
async function until(page: Page, ok: (d: D, p: D) => boolean): Promise<{ derived: D; params: D }> {
  let last: { derived: D; params: D } | null = null;
  for (let i = 0; i < 150; i++) {
    const s = await getState(page);
    last = { derived: s.derived, params: s.params };
    if (ok(s.derived, s.params)) return last;
    await page.waitForTimeout(100);
  }
  throw new Error(`state never satisfied the condition: ${JSON.stringify(last?.params)}`);
}

/** No two visible 3D labels overlap by more than 20 % of the smaller; returns how many are shown. */
async function expectLabelsApart(page: Page): Promise<number> {
  const r = await page.evaluate(() => {
    const boxes = [...document.querySelectorAll<HTMLElement>('.qlab-label')]
      .filter(
        (el) =>
          el.offsetParent !== null &&
          getComputedStyle(el).display !== 'none' &&
          getComputedStyle(el).visibility !== 'hidden' &&
          el.textContent!.trim() !== '',
      )
      .map((el) => ({ t: el.textContent, r: el.getBoundingClientRect() }));
    const bad: string[] = [];
    for (let i = 0; i < boxes.length; i++)
      for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i].r;
        const b = boxes[j].r;
        const ow = Math.min(a.right, b.right) - Math.max(a.left, b.left);
        const oh = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
        if (ow > 0 && oh > 0 && ow * oh > 0.2 * Math.min(a.width * a.height, b.width * b.height))
          bad.push(`${boxes[i].t} / ${boxes[j].t}`);
      }
    return { bad, n: boxes.length };
  });
  expect(r.bad).toEqual([]);
  return r.n;
}

/** The bounding box of the drawn pixels (away from the background) spans at least half the shorter side. */
async function expectFilled(page: Page): Promise<void> {
  const p = await drawnPixels(page, { background: 'corner', threshold: 40, edge: 0 });
  expect(Math.max(p.x1 - p.x0, p.y1 - p.y0) / Math.min(p.w, p.h)).toBeGreaterThan(0.5);
}

test('step 4 opened by URL with only step: the one projection’s map fixes c but is no rotation of the plane; the sphere over c turns the plane about c', async ({
  page,
}) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=stereographic&step=4', 'stereographic');
  const s = await getState(page);
  const d = s.derived;
  expect(d.euclidean).toBe(false);
  // M(p(x)) = p(R_q x), ad − bc = 1
  const m = mob(d);
  const q = d.quaternion as Quat;
  for (const x of [
    [0, 0.6, -0.8],
    [0.36, 0.48, 0.8],
    [-1, 0, 0],
  ] as Vec3[]) {
    const w = mobiusApply(m, stereographicS2(x))!;
    const want = stereographicS2(rotate(q, x))!;
    expect(Math.hypot(w[0] - want[0], w[1] - want[1])).toBeLessThan(1e-9);
  }
  expect(m[0] * m[6] - m[1] * m[7] - (m[2] * m[4] - m[3] * m[5])).toBeCloseTo(1, 9);
  // c is fixed by M_q and lies over the lower end of the axis; ∞ is moved (the grid bends)
  const c = d.centre as [number, number];
  const fixed = mobiusApply(m, c)!;
  expect(Math.hypot(fixed[0] - c[0], fixed[1] - c[1])).toBeLessThan(1e-9);
  expect(d.infinityImage).not.toBeNull();
  // the sphere over c: p_c(R x) = c + e^{iα}(p_c(x) − c), checked here with src/math's rotation
  const alpha = ((d.centreTurnDeg as number) * Math.PI) / 180;
  const r = d.centreMobius as Record<string, [number, number]>;
  const rot: Mobius = [...r.a, ...r.b, ...r.c, ...r.d];
  for (const zeta of [
    [1, 0],
    [-0.5, 1.2],
  ] as [number, number][]) {
    const x = inverseStereographicS2([zeta[0] - c[0], zeta[1] - c[1]]);
    const y = rotate(fromAxisAngle([0, 0, 1], alpha), x);
    const back = stereographicS2(y)!;
    const got = mobiusApply(rot, zeta)!;
    expect(Math.hypot(got[0] - back[0] - c[0], got[1] - back[1] - c[1])).toBeLessThan(1e-9);
  }
  await expectFormulas(page);
  await expectDrawn(page);
  await expectFilled(page);
  await expectLabelsApart(page);
  await expect(page.locator('.st-step4 .st-claim')).toBeVisible();
  await expect(page.locator('.st-step4 .st-fix')).toBeVisible();
  await expect(page.locator('.st-step4 .st-status').first()).toContainText('fixes c');
  // Both pictures are named, neither as the lecture's: the lecture names no pole.
  await expect(page.locator('.qlab-label', { hasText: 'One projection, from N' })).toBeVisible();
  await expect(page.locator('.qlab-label', { hasText: 'The sphere over c' })).toBeVisible();
  await expect(page.locator('.qlab-label', { hasText: 'As printed' })).toHaveCount(0);
  con.expectNone();
});

test('each step reached by a message shows its preset: derived fields against src/math', async ({ page }) => {
  const con = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openScene(page, 'scene=stereographic&step=1', 'stereographic');
  let s = await until(page, (_d, p) => p.angle === 60);
  expect((s.derived.s1 as { image: number }).image).toBeCloseTo(0.5 / (1 - Math.sqrt(3) / 2), 9);
  await expectLabelsApart(page);

  await setState(page, { step: 2 });
  s = await until(page, (_d, p) => p.step === 2 && p.place === 30 && p.circle === 'latitude');
  const img = (s.derived.circle as { image: { kind: string; radius: number; centre: number[] } }).image;
  expect(img.kind).toBe('circle');
  expect(img.radius).toBeCloseTo(Math.sqrt(3), 9);
  await expectLabelsApart(page);

  await setState(page, { step: 3 });
  s = await until(page, (_d, p) => p.step === 3 && (p.q as number[])[0] === 0.5);
  const fp = s.derived.fixedPoints as ([number, number] | null)[];
  expect(fp).toHaveLength(2);
  const m = mob(s.derived);
  for (const z of fp) {
    const w = mobiusApply(m, z)!;
    expect(Math.hypot(w[0] - z![0], w[1] - z![1])).toBeLessThan(1e-9);
  }
  expect(s.derived.euclidean).toBe(false);
  await expectFilled(page);
  await expectLabelsApart(page);

  await setState(page, { step: 5 });
  s = await until(page, (_d, p) => p.step === 5);
  const base = s.derived.base as Vec3[];
  const fibres = s.derived.fibres as { kind: string; centre: Vec3; normal: Vec3; radius: number }[];
  expect(fibres).toHaveLength(base.length);
  for (let i = 0; i < base.length; i++) {
    const f = fibres[i];
    expect(f.kind).toBe('circle');
    // a point of the circle: centre + radius · (a unit vector ⊥ normal)
    const n = f.normal;
    const a: Vec3 = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    const e = [n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]];
    const l = Math.hypot(...e);
    const y: Vec3 = [0, 1, 2].map((j) => f.centre[j] + (f.radius * e[j]) / l) as unknown as Vec3;
    const h = hopf(inverseStereographic(y));
    for (let j = 0; j < 3; j++) expect(h[j]).toBeCloseTo(base[i][j], 7);
  }
  await page.locator('.st-base-circle').click();
  s = await until(page, (d) => (d.base as unknown[]).length === 8);
  await expectDrawn(page);
  await expectLabelsApart(page);
  con.expectNone();
});

test('the presenter key plays the rotation: live values in the derivation, the stored state at the end', async ({
  page,
}) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=stereographic&step=2', 'stereographic');
  await page.keyboard.press('ArrowRight');
  // Mid-animation the derivation shows the frame's q (live values), neither the identity nor the end.
  await page.waitForFunction(
    () => {
      const t = document.querySelector('.derivation')?.textContent ?? '';
      const m = /q=\((0\.\d+),/.exec(t.replace(/\s+/g, ''));
      return m !== null && Number(m[1]) < 0.999 && Number(m[1]) > 0.52;
    },
    null,
    { timeout: 60_000, polling: 50 },
  );
  expect((await getState(page)).params.step).toBe(3);
  // The animation ends (its time is the frames' time: slow under software GL) and commits its end.
  await expect(page.locator('.st-play')).toHaveAttribute('aria-pressed', 'false', { timeout: 120_000 });
  const end = await until(
    page,
    (d, p) => (p.q as number[])[0] === 0.5 && (d.quaternion as number[])[0] === 0.5,
  );
  const a = (end.derived.mobius as { a: [number, number] }).a;
  expect(a[0]).toBeCloseTo(0.5, 12);
  await expect(page.locator('.derivation')).toContainText('0.5');
  con.expectNone();
});

test('Spanish, step 4: the claim and its correction in Spanish, formulas typeset', async ({ page }) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=stereographic&step=4&lang=es', 'stereographic');
  await expect(page.locator('.st-claim blockquote')).toContainText('«');
  await expect(page.locator('.st-fix')).toContainText('Una esfera para cada centro');
  await expect(page.locator('.qlab-label', { hasText: 'La esfera sobre c' })).toBeVisible();
  await expectFormulas(page);
  con.expectNone();
});

test('embed, step 5: the fibres drawn with no chrome', async ({ page }) => {
  const con = watchConsole(page);
  await page.setViewportSize({ width: 700, height: 450 });
  await openScene(page, 'scene=stereographic&step=5&embed=1', 'stereographic');
  await expect(page.locator('.app-header')).toBeHidden();
  await expectDrawn(page);
  const s = await getState(page);
  expect((s.derived.fibres as unknown[]).length).toBe(5);
  con.expectNone();
});

/** The side panel's display formulas that need sideways scrolling: `title: scrollWidth > clientWidth`. */
function overflowingFormulas(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.deriv-math .katex-display')]
      .filter((el) => el.scrollWidth > el.clientWidth + 1)
      .map(
        (el) =>
          `${el.closest('.deriv-line')?.querySelector('.deriv-title')?.textContent ?? ''}: ${el.scrollWidth} > ${el.clientWidth}`,
      ),
  );
}

test('at 1280x720 no display formula of the side panel needs sideways scrolling, in either language', async ({
  page,
}) => {
  test.setTimeout(600_000);
  const con = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.setViewportSize({ width: 1280, height: 720 });
  const queries = [1, 2, 3, 4, 5].map((step) => `step=${step}`);
  // Long numbers everywhere: a generic rotation, a circle through N, a point near N.
  queries.push('step=4&q=0.8123,0.3312,-0.2871,0.3978', 'step=2&circle=north&place=17', 'step=1&angle=83');
  for (const lang of ['en', 'es'])
    for (const q of queries) {
      await openScene(page, `scene=stereographic&${q}&lang=${lang}`, 'stereographic');
      expect(await overflowingFormulas(page), `${q} ${lang}`).toEqual([]);
    }
  con.expectNone();
});
