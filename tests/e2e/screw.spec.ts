/**
 * Browser tests of the `screw` scene, each step's claim in Chromium: every step draws and typesets
 * with no console error and its labels apart; `derived` matches src/math computed here, in the test
 * process (σ(t) = ScLERP, Δ's screw, the products, σ and −σ); the helix (the live point keeps its
 * distance to the axis, its height and angle linear in t) and its constant speed while playing, the
 * frame loop's flat heap and that nothing is drawn once paused; the link that opens the reflections
 * scene at the same screw; and the candy wrapper's pinch in the derived numbers and the panel.
 */
import { expect, test } from '@playwright/test';
import {
  dualQuatConj,
  dualQuatFromRotationTranslation,
  dualQuatMul,
  dualQuatToRotationTranslation,
  dualQuatToScrew,
  dualQuatTransformPoint,
  normalize,
  sclerp,
  type Quat,
  type Vec3,
} from '../../src/math';
import { MARKER } from '../../src/scenes/screw/model-path';
import {
  expectDrawn,
  expectFormulas,
  expectLabelsApart,
  framesDrawn,
  getState,
  heapGrowthPerWindow,
  maxAbsDiff,
  openScene,
  setState,
  visibleLabelBoxes,
  watchConsole,
} from './helpers';

interface Screw {
  axisPoint: number[];
  axisDirection: number[];
  angleRad: number;
  slide: number;
  reflectionsQuery: string | null;
}
interface PathDerived {
  point: number[];
  distanceToAxis: number;
  height: number;
  angleRad: number;
  radius: number;
  helixSpeed: number;
  speed: { sclerp: number; lerp: number };
}

/** A seeded generator, so that the "random" poses are the same on every run. */
function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 4294967296;
  };
}

function finiteDeep(x: unknown, path = '$'): string[] {
  if (typeof x === 'number') return Number.isFinite(x) ? [] : [path];
  if (Array.isArray(x)) return x.flatMap((v, i) => finiteDeep(v, `${path}[${i}]`));
  if (x && typeof x === 'object')
    return Object.entries(x as object).flatMap(([k, v]) => finiteDeep(v, `${path}.${k}`));
  return [];
}

const dot3 = (a: readonly number[], b: readonly number[]): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

test('every step draws, typesets its formulas and keeps its labels apart, in both languages, with no console error', async ({
  page,
}) => {
  test.setTimeout(240_000);
  const con = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openScene(page, 'scene=screw&step=1&lang=en', 'screw');
  for (const lang of ['en', 'es'])
    for (const step of [1, 2, 3, 4, 5, 6]) {
      await setState(page, { step, lang });
      await expectFormulas(page);
      await expectDrawn(page);
      await page.waitForTimeout(200); // the labels are placed after the next frame
      expectLabelsApart(await visibleLabelBoxes(page), `step ${step} ${lang}`);
      const st = await getState(page);
      expect(finiteDeep(st.derived), `step ${step}`).toEqual([]);
    }
  // The speed chart stands in the view at step 4, and goes back to the panel after it.
  await setState(page, { step: 4 });
  await expect(page.locator('.screw-region .screw-speed polyline[data-series="sclerp"]')).toHaveCount(1);
  await setState(page, { step: 5 });
  await expect(page.locator('.screw-region')).toBeHidden();
  con.expectNone();
});

test('derived matches src/math for random poses: ScLERP’s σ(t) and pose, Δ’s screw, the products, σ and −σ', async ({
  page,
}) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=screw&step=4', 'screw');
  const r = rng(28);
  const q = (): number[] => [...normalize([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5] as unknown as Quat)];
  const v = (): number[] => [4 * r() - 2, 4 * r() - 2, 4 * r() - 2];
  for (let k = 0; k < 6; k++) {
    const qa = q();
    const ta = v();
    const qb = q();
    const tb = v();
    const t = Math.round(r() * 100) / 100;
    const st = await setState(page, { qa, ta, qb, tb, t });
    const sa = dualQuatFromRotationTranslation(qa as unknown as Quat, ta as unknown as Vec3);
    const sb = dualQuatFromRotationTranslation(qb as unknown as Quat, tb as unknown as Vec3);
    const s = sclerp(sa, sb, t);
    const d = st.derived;
    expect(maxAbsDiff(d.dualQuaternion as number[], [...s])).toBeLessThan(1e-12);
    const pose = dualQuatToRotationTranslation(s);
    const at = d.poseAt as { rotation: number[]; translation: number[] };
    expect(maxAbsDiff(at.translation, [...pose.translation])).toBeLessThan(1e-12);
    const flip = qa.reduce((acc, x, i) => acc + x * qb[i], 0) < 0 ? -1 : 1;
    const delta = dualQuatMul(sb.map((x) => flip * x) as unknown as typeof sb, dualQuatConj(sa));
    const want = dualQuatToScrew(delta);
    const screw = d.screw as Screw;
    expect(maxAbsDiff(screw.axisDirection, [...want.axisDirection])).toBeLessThan(1e-12);
    expect(maxAbsDiff(screw.axisPoint, [...want.axisPoint])).toBeLessThan(1e-9);
    expect(Math.abs(screw.angleRad - want.angleRad)).toBeLessThan(1e-12);
    expect(Math.abs(screw.slide - want.slide)).toBeLessThan(1e-12);
    const c = d.compose as { ba: number[]; ab: number[] };
    expect(maxAbsDiff(c.ba, [...dualQuatMul(sb, sa)])).toBeLessThan(1e-12);
    expect(maxAbsDiff(c.ab, [...dualQuatMul(sa, sb)])).toBeLessThan(1e-12);
    const sign = d.sign as { sameMotion: boolean; flipped: boolean; minusB: number[] };
    expect(sign.sameMotion).toBe(true);
    expect(sign.flipped).toBe(flip < 0);
    expect(
      maxAbsDiff(
        sign.minusB,
        [...sb].map((x) => -x),
      ),
    ).toBeLessThan(1e-15);
    expect(finiteDeep(d)).toEqual([]);
  }
  await expectDrawn(page);
  con.expectNone();
});

test('the helix: the marked point keeps its distance to Δ’s axis, its height and angle linear in t', async ({
  page,
}) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=screw&step=3', 'screw');
  const first = await setState(page, { t: 0 });
  const screw = first.derived.screw as Screw;
  const seen: PathDerived[] = [];
  for (const t of [0.1, 0.35, 0.5, 0.8, 1]) {
    const st = await setState(page, { t });
    const p = st.derived.path as PathDerived;
    // The point is σ(t) applied to the body's marked point, as computed here.
    const pose = st.derived.dualQuaternion as number[];
    expect(maxAbsDiff(p.point, [...dualQuatTransformPoint(pose as never, MARKER)])).toBeLessThan(1e-12);
    expect(p.distanceToAxis).toBeCloseTo(p.radius, 9);
    expect(p.height).toBeCloseTo(t * screw.slide, 9);
    const off = p.angleRad - t * screw.angleRad;
    expect(Math.abs(Math.atan2(Math.sin(off), Math.cos(off)))).toBeLessThan(1e-9);
    // On the helix about the axis: the point's offset from the axis is ⟂ u.
    const rel = p.point.map((x, i) => x - screw.axisPoint[i]);
    const h = dot3(rel, screw.axisDirection);
    const perp = rel.map((x, i) => x - h * screw.axisDirection[i]);
    expect(Math.hypot(...perp)).toBeCloseTo(p.radius, 9);
    seen.push(p);
  }
  expect(Math.max(...seen.map((p) => p.radius))).toBeGreaterThan(0.5);
  con.expectNone();
});

test('playing moves the body along the helix at constant speed, keeps the heap flat, and draws nothing once paused', async ({
  page,
}) => {
  test.setTimeout(420_000);
  const con = watchConsole(page);
  await page.setViewportSize({ width: 480, height: 320 });
  await openScene(page, 'scene=screw&step=4&play=1&speed=2', 'screw');
  await expect(page.locator('.screw-play')).toHaveAttribute('aria-pressed', 'true');
  // The live t moves; every live pose is ScLERP at that t, on the helix, at the helix's speed.
  const ts = new Set<number>();
  for (let i = 0; i < 40 && ts.size < 5; i++) {
    await page.waitForTimeout(250);
    const st = await getState(page);
    const t = (st.derived.poseAt as { t: number }).t;
    const p = st.derived.path as PathDerived;
    ts.add(t);
    expect(p.speed.sclerp).toBeCloseTo(p.helixSpeed, 5);
    expect(p.distanceToAxis).toBeCloseTo(p.radius, 9);
  }
  expect(ts.size, 'live values of t while playing').toBeGreaterThanOrEqual(5);
  // The speed chart shows the same: ScLERP flat, SLERP + LERP not.
  const range = (await getState(page)).derived.path as { speedRange: { sclerp: number[]; lerp: number[] } };
  expect(range.speedRange.sclerp[1] - range.speedRange.sclerp[0]).toBeLessThan(1e-6);
  expect(range.speedRange.lerp[1] - range.speedRange.lerp[0]).toBeGreaterThan(0.5);
  // The heap grows once over the first ~1800 frames (the JIT, three.js's caches; measured: about
  // 800 KiB in the first 600, 170 KiB once more before frame 1800), then stays flat (±25 KiB per
  // 600 frames). Three windows after 1200 frames: a per-frame leak grows all of them.
  const growth = await heapGrowthPerWindow(page, { warmup: 1200, frames: 600, windows: 3 });
  expect(Math.min(...growth)).toBeLessThan(128 * 1024);
  await page.locator('.screw-play').focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('.screw-play')).toHaveAttribute('aria-pressed', 'false');
  const st = await getState(page);
  expect(st.params.play).toBe(false);
  await page.waitForTimeout(300);
  const f0 = await framesDrawn(page);
  await page.waitForTimeout(1000);
  expect(await framesDrawn(page)).toBe(f0);
  // Reduced motion: play is a step to t = 1.
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.locator('.screw-play').click();
  await expect.poll(async () => (await getState(page)).params.t).toBe(1);
  con.expectNone();
});

test('the link opens the reflections scene at the same screw, made of four planes', async ({ page }) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=screw&step=3&lang=en', 'screw');
  const ours = (await getState(page)).derived.screw as Screw;
  const link = page.locator('.screw-reflections-link');
  await expect(link).toBeVisible();
  await expect(page.locator('.screw-planes li')).toHaveCount(4);
  await link.click();
  await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', 'reflections');
  const theirs = (await getState(page)).derived as { count: number; type: string; screw: Screw };
  expect(theirs.count).toBe(4);
  expect(theirs.type).toBe('screw');
  const sg = Math.sign(dot3(theirs.screw.axisDirection, ours.axisDirection));
  expect(
    maxAbsDiff(
      theirs.screw.axisDirection.map((x) => sg * x),
      ours.axisDirection,
    ),
  ).toBeLessThan(1e-5);
  expect(maxAbsDiff(theirs.screw.axisPoint, ours.axisPoint)).toBeLessThan(1e-4);
  expect(Math.abs(theirs.screw.angleRad - ours.angleRad)).toBeLessThan(1e-5);
  expect(Math.abs(sg * theirs.screw.slide - ours.slide)).toBeLessThan(1e-5);
  con.expectNone();
});

test('step 6: at a twist of 180° the linear blend pinches the joint to nothing, dual quaternions keep it', async ({
  page,
}) => {
  const con = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openScene(page, 'scene=screw&step=6&twist=180&lang=en', 'screw');
  type Measure = { jointArea: number; minArea: number; volume: number };
  const b = (await getState(page)).derived.blend as { lbs: Measure; dqs: Measure };
  expect(b.lbs.jointArea).toBeLessThan(1e-6);
  expect(b.dqs.jointArea).toBeCloseTo(1, 6);
  expect(b.dqs.minArea).toBeCloseTo(1, 6);
  expect(b.lbs.volume).toBeLessThan(0.8);
  expect(b.dqs.volume).toBeGreaterThan(0.99);
  await expect(page.locator('.screw-blend-table td[data-blend="lbs"][data-measure="jointArea"]')).toHaveText(
    '0.0 %',
  );
  await expect(page.locator('.screw-blend-table td[data-blend="dqs"][data-measure="jointArea"]')).toHaveText(
    '100.0 %',
  );
  // Untwisted, the pinch is gone (only the bend's cos 15°).
  const st = await setState(page, { twist: 0 });
  expect((st.derived.blend as { lbs: Measure }).lbs.jointArea).toBeGreaterThan(0.96);
  await expectDrawn(page);
  // Reached by keys, step 6 twists the bars to its preset (180°) and commits it.
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  await setState(page, { step: 5 });
  await setState(page, { step: 6 });
  await expect.poll(async () => (await getState(page)).params.twist, { timeout: 10_000 }).toBe(180);
  con.expectNone();
});

test('a zero rotation falls back to the default and a translation past ±5 is clamped, each with a notice', async ({
  page,
}) => {
  const con = watchConsole(page);
  await openScene(page, 'scene=screw&qa=0,0,0,0&tb=9,0,-7&step=3', 'screw');
  const st = await getState(page);
  expect(maxAbsDiff(st.params.qa as number[], [0.9063, 0.1193, 0.0795, 0.3976])).toBeLessThan(1e-4);
  expect(st.params.tb).toEqual([5, 0, -5]);
  await expect(page.locator('.notices')).toContainText('qa');
  await expect(page.locator('.notices')).toContainText('tb');
  expect(finiteDeep(st.derived)).toEqual([]);
  await expectDrawn(page);
  await expectFormulas(page);
  con.expectNone();
});
