/**
 * Scene `double-cover` in a real Chromium: `derived` against src/math (computed here, in Node) for
 * random axes and angles and at the special angles 0°, 360°, 720° and next to −1; pixels drawn,
 * formulas rendered, no console error; a zero axis falls back with a notice; "use −q" keeps the
 * body; the loop plays and commits its angle; the belt trick untwists only at 720°.
 */
import { expect, test, type Page } from '@playwright/test';
import {
  expectDrawn,
  expectFormulas,
  getState,
  maxAbsDiff,
  openScene,
  setState,
  waitFrames,
  watchConsole,
} from './helpers';
import {
  fromAxisAngle,
  rotationMatrix3,
  stereographic,
  vec3Normalize,
  type Quat,
  type Vec3,
} from '../../src/math';
import { mulberry32 as rng } from '../seeded-random';

test.use({ viewport: { width: 1000, height: 640 } });

type Derived = {
  quaternion: number[];
  antipode: number[];
  projected: number[] | null;
  projectedAntipode: number[] | null;
  axis: number[];
  rotationMatrix: number[];
  rotationMatrixAntipode: number[];
  normProduct: number | null;
  untwist: number;
};

async function derived(page: Page): Promise<Derived> {
  return (await getState(page)).derived as unknown as Derived;
}

/**
 * Sets parameters and reads the state back once it shows them (a `qlab:state` that was already on
 * its way, throttled, may answer the set-state message first).
 */
async function setAndRead(page: Page, params: { axis: Vec3; angle: number }): Promise<Derived> {
  await setState(page, { axis: params.axis.join(','), angle: String(params.angle) });
  for (let i = 0; i < 50; i++) {
    const s = await getState(page);
    const axis = s.params.axis as number[];
    if (s.params.angle === params.angle && maxAbsDiff(axis, params.axis) === 0) {
      return s.derived as unknown as Derived;
    }
    await page.waitForTimeout(20);
  }
  throw new Error(`the state never showed ${JSON.stringify(params)}`);
}

/** Relative difference of two projected points, scaled by their size. */
function relDiff(a: readonly number[], b: readonly number[]): number {
  return maxAbsDiff(a, b) / Math.max(1, Math.hypot(...b));
}

test('a zero axis falls back with a notice; derived agrees with src/math, exact at 0°, 360°, 720°', async ({
  page,
}) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=double-cover&axis=0,0,0&angle=90&lang=en', 'double-cover');
  await expectDrawn(page, 3000);
  await expectFormulas(page);
  // The zero axis from the URL: the default (0, 0, 1) and a notice that names the parameter.
  await expect(page.locator('.notice').filter({ hasText: 'axis' })).toBeVisible();
  const first = await getState(page);
  expect(first.params.axis).toEqual([0, 0, 1]);
  const d90 = first.derived as unknown as Derived;
  expect(maxAbsDiff(d90.quaternion, fromAxisAngle([0, 0, 1], Math.PI / 2))).toBeLessThan(1e-15);
  // The same through a message.
  await setState(page, { axis: '1,0,0' });
  await expect.poll(async () => (await getState(page)).params.axis).toEqual([1, 0, 0]);
  await setState(page, { axis: '0,0,0' });
  await expect(page.locator('.notice').filter({ hasText: 'axis' })).toBeVisible();
  const after = await getState(page);
  expect(Math.hypot(...(after.params.axis as number[]))).toBeGreaterThan(0);
  expect(Math.hypot(...(after.derived as unknown as Derived).axis)).toBeCloseTo(1, 15);

  const random = rng(20261214);
  const cases: { axis: Vec3; angle: number }[] = [];
  for (let i = 0; i < 6; i++) {
    const axis: Vec3 = [random() * 4 - 2, random() * 4 - 2, random() * 4 - 2];
    cases.push({ axis, angle: Math.round(random() * 720 * 1000) / 1000 });
  }
  for (const angle of [0, 180, 360, 540, 720, 359.9999, 360.0001, 719.9999])
    cases.push({ axis: [1, -2, 2], angle });

  for (const { axis, angle } of cases) {
    const d = await setAndRead(page, { axis, angle });
    const u = vec3Normalize(axis);
    const q = fromAxisAngle(axis, (angle * Math.PI) / 180);
    const mq = q.map((x) => -x) as unknown as Quat;
    expect(maxAbsDiff(d.axis, u), `axis ${axis} at ${angle}°`).toBeLessThan(1e-12);
    expect(maxAbsDiff(d.quaternion, q), `q for ${axis} at ${angle}°`).toBeLessThan(1e-12);
    expect(maxAbsDiff(d.antipode, mq)).toBeLessThan(1e-12);
    expect(maxAbsDiff(d.rotationMatrix, rotationMatrix3(q))).toBeLessThan(1e-12);
    // Observation (b): R_−q = R_q, each computed from its own quaternion.
    expect(maxAbsDiff(d.rotationMatrixAntipode, d.rotationMatrix)).toBeLessThan(1e-14);

    const whole = angle % 360 === 0;
    if (whole) {
      // Exact: 0° and 720° are exactly 1, 360° exactly −1; the pole projects to null.
      const sign = angle % 720 === 0 ? 1 : -1;
      expect(d.quaternion).toEqual([sign, 0, 0, 0]);
      expect(sign > 0 ? d.projected : d.projectedAntipode).toEqual([0, 0, 0]);
      expect(sign > 0 ? d.projectedAntipode : d.projected).toBeNull();
      expect(d.normProduct).toBeNull();
      continue;
    }
    if (angle % 180 === 0) {
      expect(d.quaternion[0]).toBe(0);
      expect(maxAbsDiff(d.quaternion.slice(1), angle % 720 === 180 ? u : u.map((x) => -x))).toBeLessThan(
        1e-15,
      );
    }
    // p(q) against src/math's stereographic of the independent fromAxisAngle quaternion. Near −1
    // that oracle is only good to ~1e-16·|p|² (its sin(π − ε)); a sharp oracle follows.
    const p = stereographic(q)!;
    const pm = stereographic(mq)!;
    expect(relDiff(d.projected!, p)).toBeLessThan(1e-12 * Math.max(1, Math.hypot(...p)));
    expect(relDiff(d.projectedAntipode!, pm)).toBeLessThan(1e-12 * Math.max(1, Math.hypot(...pm)));
    // p(q) = tan(θ/4) u = cot((360° − θ)/4) u, with 360 − θ exact: accurate right next to −1.
    const cot = 1 / Math.tan((((360 - angle) / 4) * Math.PI) / 180);
    expect(
      relDiff(
        d.projected!,
        u.map((x) => x * cot),
      ),
    ).toBeLessThan(1e-9);
    expect(Math.abs(d.normProduct! - 1)).toBeLessThan(1e-9);
  }
  await expectFormulas(page);
  consoleWatch.expectNone();
});

test('use −q keeps the body and swaps the lift; the loop plays and commits', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await openScene(page, 'scene=double-cover&axis=1,1,0&angle=100&lang=en', 'double-cover');
  const before = await derived(page);
  await page.getByRole('button', { name: /Use −q/ }).click();
  await expect.poll(async () => (await getState(page)).params.angle).toBe(460);
  const after = await derived(page);
  expect(maxAbsDiff(after.quaternion, before.antipode)).toBeLessThan(1e-15);
  expect(maxAbsDiff(after.rotationMatrix, before.rotationMatrix)).toBeLessThan(1e-15);
  expect(page.url()).toContain('angle=460');

  // Play from 460°, let some frames pass, pause: the angle moved on and was committed.
  const play = page.getByRole('button', { name: /Play θ/ });
  await play.click();
  await waitFrames(page, 8);
  await page.getByRole('button', { name: 'Pause', exact: true }).first().click();
  const paused = (await getState(page)).params.angle as number;
  expect(paused).toBeGreaterThan(460);
  expect(paused).toBeLessThanOrEqual(720);

  // Leaving the scene disposes it: its panel and labels go, the next scene draws, no errors.
  await page.locator('.scene-menu a[data-scene="algebra"]').click();
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'algebra');
  await expect(page.locator('.dc-panel')).toHaveCount(0);
  await expect(page.locator('.qlab-label', { hasText: 'body: R' })).toHaveCount(0);
  await expectDrawn(page, 1500);
  consoleWatch.expectNone();
});

test('the belt untwists at 720° only; presenter steps play the loop and the belt trick', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  // Reduced motion: every animation jumps to its end, so the test does not wait for frames.
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openScene(page, 'scene=double-cover&axis=1,1,0&angle=100&lang=en', 'double-cover');
  // At 100° there is nothing the belt trick can do with the body still: it says so.
  const untwist = page.getByRole('button', { name: /Untwist the belt/ });
  await untwist.click();
  expect((await derived(page)).untwist).toBe(0);
  await expect(page.locator('[aria-live]').filter({ hasText: 'cannot be untwisted' }).first()).toBeAttached();
  // At 360° the attempt flattens the belt only by turning the body once more: that is 720°, untwisted.
  await setState(page, { angle: '360' });
  await expect.poll(async () => (await getState(page)).params.angle).toBe(360);
  await page.getByRole('button', { name: /Try to untwist at 360°/ }).click();
  await expect.poll(async () => (await getState(page)).params.angle).toBe(720);
  expect((await derived(page)).untwist).toBe(1);
  expect((await derived(page)).quaternion).toEqual([1, 0, 0, 0]);
  await setState(page, { angle: '700' });
  await expect.poll(async () => (await getState(page)).params.untwist).toBe(0);
  await setState(page, { angle: '720' });
  await expect.poll(async () => (await getState(page)).params.angle).toBe(720);
  await untwist.click();
  await expect.poll(async () => (await derived(page)).untwist).toBe(1);
  await expectDrawn(page, 3000);
  // Moving the angle away starts the belt twisted again.
  await setState(page, { angle: '700' });
  await expect.poll(async () => (await getState(page)).params.angle).toBe(700);
  await expect.poll(async () => (await getState(page)).params.untwist).toBe(0);

  // Presenter steps (reduced motion: each step's animation jumps to its end): step 3 plays the loop
  // to 360°, step 4 on to 720°, step 5 the belt trick.
  const next = page.locator('button[data-step="next"]');
  await next.click();
  await next.click();
  await expect.poll(async () => (await getState(page)).params.angle).toBe(360);
  expect((await derived(page)).quaternion).toEqual([-1, 0, 0, 0]);
  await next.click();
  await expect.poll(async () => (await getState(page)).params.angle).toBe(720);
  expect((await derived(page)).quaternion).toEqual([1, 0, 0, 0]);
  await next.click();
  await expect.poll(async () => (await derived(page)).untwist).toBe(1);
  await expect(page).toHaveURL(/step=5/);
  consoleWatch.expectNone();
});

test('on a phone the link to Theorem 2.1’s proof is a tap target at least 44 px tall', async ({ page }) => {
  const consoleWatch = watchConsole(page);
  await page.setViewportSize({ width: 390, height: 844 });
  await openScene(page, 'scene=double-cover&lang=en', 'double-cover');
  const link = page.locator('.dc-proof');
  await link.scrollIntoViewIfNeeded();
  const box = (await link.boundingBox())!;
  expect(box.height).toBeGreaterThanOrEqual(44);
  await expect(link).toHaveAttribute('href', /scene=reflections&step=6/);
  consoleWatch.expectNone();
});
