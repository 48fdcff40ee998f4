/**
 * Browser tests of the `reflections` scene, driven through its URL, `qlab:set-state`, the presenter
 * keys, the panel and a pointer drag. `derived` is checked against src/math computed here in Node
 * (composeReflections, classifyIsometry, screwOf, screwMatrix), never against hard-coded results.
 */
import { expect, test, type Page } from '@playwright/test';
import * as THREE from 'three';
import { classifyIsometry, composeReflections, screwMatrix, screwOf, type Plane } from '../../src/math';
import { boundingSphere, fitDistance } from '../../src/render/framing';
import { compose } from '../../src/scenes/reflections/model';
import { FRAME_SHARE } from '../../src/scenes/reflections/model-layout';
import { PARAMS, STEPS, type Params } from '../../src/scenes/reflections/params';
import { PNG } from 'pngjs';
import {
  expectDrawn,
  expectFormulas,
  expectLabelsApart,
  getState,
  heapGrowthPerWindow,
  maxAbsDiff,
  openScene,
  setState,
  watchConsole,
  type QlabState,
} from './helpers';

type Derived = {
  type: string;
  matrix: number[];
  angleRad: number;
  axisPoint: number[] | null;
  axisDirection: number[] | null;
  translation: number[] | null;
  slide: number;
  illConditioned: boolean;
  axisInView: boolean | null;
  planes: { normal: number[]; offset: number }[];
  screw: {
    angleRad: number;
    axisDirection: number[] | null;
    axisPoint: number[] | null;
    slide: number;
  } | null;
};

const defaults = Object.fromEntries(Object.entries(PARAMS).map(([k, spec]) => [k, spec.default]));

function derivedOf(s: QlabState): Derived {
  expect(s.scene).toBe('reflections');
  return s.derived as unknown as Derived;
}

/** The acting planes as the state's params give them (x·n = d, as src/math reads them). */
function planesOf(params: Record<string, unknown>): Plane[] {
  const count = Number(params.count);
  const out: Plane[] = [];
  for (let i = 1; i <= count; i++) {
    const n = params[`n${i}`] as number[];
    out.push({ normal: [n[0], n[1], n[2]], offset: Number(params[`d${i}`]) });
  }
  return out;
}

/** derived agrees with src/math on the state's own params. */
function expectMatchesMath(s: QlabState): Derived {
  const d = derivedOf(s);
  const m = composeReflections(planesOf(s.params));
  expect(maxAbsDiff(d.matrix, m)).toBeLessThan(1e-12);
  const info = classifyIsometry(m);
  expect(d.type).toBe(info.type);
  if (info.angleRad !== undefined) expect(d.angleRad).toBeCloseTo(info.angleRad, 10);
  if (info.axisDirection) expect(maxAbsDiff(d.axisDirection!, info.axisDirection)).toBeLessThan(1e-9);
  if (info.translation) expect(maxAbsDiff(d.translation!, info.translation)).toBeLessThan(1e-9);
  return d;
}

async function waitForType(page: Page, type: string): Promise<QlabState> {
  let last: QlabState | null = null;
  await expect
    .poll(async () => {
      last = await getState(page);
      return (last.derived as { type?: string }).type;
    })
    .toBe(type);
  return last!;
}

test('two planes: intersecting, parallel, coincident and nearly parallel, through the URL and set-state', async ({
  page,
}) => {
  test.setTimeout(150_000); // software WebGL on two shared cores
  const console = watchConsole(page);
  // Intersecting, from the URL: rotation by 2φ = 2·acos(0.6) about (0, −0.6, 0.8).
  await openScene(page, 'scene=reflections&count=2&n1=1,0,0&d1=0&n2=0.6,0.64,0.48&d2=0', 'reflections');
  let s = await getState(page);
  let d = expectMatchesMath(s);
  expect(d.type).toBe('rotation');
  expect(d.angleRad).toBeCloseTo(2 * Math.acos(0.6), 12);
  expect(maxAbsDiff(d.axisDirection!, [0, -0.6, 0.8])).toBeLessThan(1e-12);
  await expectDrawn(page);
  await expectFormulas(page);

  // Parallel: translation by twice the distance, from plane 1 towards plane 2.
  s = await setState(page, { count: 2, n1: [0, 1, 0], d1: 0.25, n2: '0,1,0', d2: 1 });
  d = expectMatchesMath(s);
  expect(d.type).toBe('translation');
  expect(maxAbsDiff(d.translation!, [0, 1.5, 0])).toBeLessThan(1e-12);

  // Coincident (written the other way round): the identity.
  s = await setState(page, { n2: [0, -2, 0], d2: -0.5 });
  d = expectMatchesMath(s);
  expect(d.type).toBe('identity');

  // Nearly parallel: a rotation by 2e-6 rad about an axis 5e5 away; the view draws it from the
  // composed matrix, marks the axis ill-conditioned and does not draw it.
  s = await setState(page, { n1: [1, 0, 0], d1: 0, n2: [1, 1e-6, 0], d2: 1 });
  d = expectMatchesMath(s);
  expect(d.type).toBe('rotation');
  expect(d.illConditioned).toBe(true);
  expect(d.axisInView).toBe(false);
  await expect(page.locator('.refl-notes')).toContainText('outside the view');
  await expect(page.locator('.refl-view-note')).toContainText('outside the view');
  await expect(page.locator('.refl-notes')).toContainText('Ill-conditioned');
  await expectDrawn(page);
  await expectFormulas(page);
  console.expectNone();
});

test('four planes make a screw; a rigid motion typed in the panel comes back as four planes', async ({
  page,
}) => {
  test.setTimeout(150_000); // software WebGL on two shared cores
  const console = watchConsole(page);
  await openScene(page, 'scene=reflections&step=5', 'reflections');
  // The URL gave no planes: step 5's own are applied.
  let s = await waitForType(page, 'screw');
  let d = expectMatchesMath(s);
  const screw = screwOf(composeReflections(planesOf(s.params)));
  expect(d.screw!.angleRad).toBeCloseTo(screw.angleRad, 10);
  expect(d.screw!.slide).toBeCloseTo(screw.slide, 10);
  expect(maxAbsDiff(d.screw!.axisPoint!, screw.axisPoint!)).toBeLessThan(1e-9);
  expect(s.params.count).toBe(4);
  await expectDrawn(page);

  // The panel: axis (1, 1, 0), point (0, 1, 0.5), 120°, slide −1.2.
  await page.locator('.refl-summary').click();
  const inputs = page.locator('.refl-form input');
  const values = ['1', '1', '0', '0', '1', '0.5', '120', '-1.2'];
  for (let i = 0; i < values.length; i++) await inputs.nth(i).fill(values[i]);
  await page.locator('.refl-decompose').click();
  await expect.poll(async () => (await getState(page)).params.n1).not.toEqual(s.params.n1);
  s = await getState(page);
  d = expectMatchesMath(s);
  expect(s.params.count).toBe(4);
  expect(d.type).toBe('screw');
  const target = screwMatrix({
    angleRad: (120 * Math.PI) / 180,
    axisDirection: [1, 1, 0],
    axisPoint: [0, 1, 0.5],
    slide: -1.2,
  });
  // The planes travel through the URL rounded to 6 digits.
  expect(maxAbsDiff(d.matrix, target)).toBeLessThan(1e-4);
  expect(new URL(page.url()).searchParams.get('count')).toBe('4');

  // A zero axis is refused in the panel, and nothing changes.
  await inputs.nth(0).fill('0');
  await inputs.nth(1).fill('0');
  await page.locator('.refl-decompose').click();
  await expect(page.locator('.refl-error')).toBeVisible();
  expect(maxAbsDiff(derivedOf(await getState(page)).matrix, d.matrix)).toBe(0);
  console.expectNone();
});

test('one plane: the mirror image; a zero normal falls back to the default with a notice', async ({
  page,
}) => {
  test.setTimeout(150_000); // software WebGL on two shared cores
  const console = watchConsole(page);
  await openScene(page, 'scene=reflections&count=1&n1=0,0,0&d1=0.5', 'reflections');
  await expect(page.locator('.notice').first()).toContainText('n1');
  const s = await getState(page);
  expect(s.params.n1).toEqual([1, 0, 0]);
  const d = expectMatchesMath(s);
  expect(d.type).toBe('reflection');
  await expect(page.locator('.refl-notes')).toContainText('Orientation-reversing');
  await expect(page.locator('.deriv-erratum').first()).toContainText('minus sign');
  await expectDrawn(page);
  await expectFormulas(page);
  console.expectNone();
});

test('presenter keys apply each step’s planes; the proof of Theorem 2.1 says −q̄', async ({ page }) => {
  test.setTimeout(150_000); // software WebGL on two shared cores
  const console = watchConsole(page);
  await openScene(page, 'scene=reflections', 'reflections');
  expect(derivedOf(await getState(page)).type).toBe('reflection');
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('ArrowRight');
  await expect(page).toHaveURL(/step=2/);
  let s = await waitForType(page, 'rotation');
  expect(derivedOf(s).angleRad).toBeCloseTo(Math.PI / 3, 10);
  await page.keyboard.press('End');
  await expect(page).toHaveURL(/step=6/);
  await expect.poll(async () => (await getState(page)).params.n2).toEqual([0.6, 0.64, 0.48]);
  s = await getState(page);
  expectMatchesMath(s);
  await expect(page.locator('.deriv-erratum', { hasText: '−q̄, not −q' })).toHaveCount(1);
  await expectFormulas(page);
  // A step change that comes with planes keeps them.
  s = await setState(page, { step: 4, count: 2, n1: [0, 0, 1], d1: 0, n2: [0, 1, 0], d2: 0 });
  await page.waitForTimeout(300);
  s = await getState(page);
  expect(s.params.n1).toEqual([0, 0, 1]);
  expect(derivedOf(s).type).toBe('rotation');
  console.expectNone();
});

test('dragging a plane’s handles tilts its normal and slides its offset, committed to the URL', async ({
  page,
}) => {
  test.setTimeout(150_000); // software WebGL on shared cores: each pointer move re-typesets the derivation
  const console = watchConsole(page);
  await openScene(page, 'scene=reflections', 'reflections');
  const box = (await page.locator('canvas.qlab-canvas').boundingBox())!;
  // Where plane 1's handles (n = i, d = 0) are on screen: the viewport's default camera direction,
  // framed on the figure's box as the scene frames it (model-layout.ts), computed here from the same model.
  const figure = (params: Record<string, unknown>) =>
    compose({ ...defaults, ...params } as unknown as Params).layout;
  const start = figure((await getState(page)).params);
  const { centre, radius } = boundingSphere(start.box);
  const dist = fitDistance(radius, 45, box.width / box.height, FRAME_SHARE);
  const dir = new THREE.Vector3(4.5, 3.2, 5.5).normalize();
  const camera = new THREE.PerspectiveCamera(45, box.width / box.height, 0.05, 500);
  const target = new THREE.Vector3(...centre);
  camera.position.copy(target).addScaledVector(dir, dist);
  camera.up.set(0, 0, 1);
  camera.lookAt(target);
  camera.updateMatrixWorld();
  const disc = new THREE.Vector3(...start.discCentres[0]);
  const tip = disc
    .clone()
    .add(new THREE.Vector3(1.16, 0, 0))
    .project(camera);
  const x = box.x + ((tip.x + 1) / 2) * box.width;
  const y = box.y + ((1 - tip.y) / 2) * box.height;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(x + 6 * k, y - 8 * k);
  await page.mouse.up();
  await expect.poll(async () => (await getState(page)).params.n1).not.toEqual([1, 0, 0]);
  const s = await getState(page);
  const n1 = s.params.n1 as number[];
  expect(Math.hypot(n1[0], n1[1], n1[2])).toBeCloseTo(1, 3);
  expectMatchesMath(s);
  expect(new URL(page.url()).searchParams.get('n1')).not.toBe('1,0,0');

  // The slide handle sits at the disc's centre; dragging it along n's image moves d.
  const screen = (v: THREE.Vector3): [number, number] => {
    const p = v.clone().project(camera);
    return [box.x + ((p.x + 1) / 2) * box.width, box.y + ((1 - p.y) / 2) * box.height];
  };
  const puck = new THREE.Vector3(...figure(s.params).discCentres[0]);
  const [ox, oy] = screen(puck);
  const [nx, ny] = screen(puck.clone().addScaledVector(new THREE.Vector3(n1[0], n1[1], n1[2]), 0.6));
  await page.mouse.move(ox, oy);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(ox + ((nx - ox) * k) / 6, oy + ((ny - oy) * k) / 6);
  await page.mouse.up();
  await expect.poll(async () => Number((await getState(page)).params.d1)).toBeGreaterThan(0.2);
  const after = await getState(page);
  expect(after.params.n1).toEqual(s.params.n1);
  expectMatchesMath(after);
  console.expectNone();
});

test('the motion’s frame loop allocates nothing: JS heap flat over 600 animated frames', async ({ page }) => {
  // "Flat": over each of two consecutive windows of 600 frames of a repeating screw motion, after a
  // warm-up of 400 frames, the heap after a forced GC grows by less than 200 kB in at least one
  // window (a kept per-frame allocation grows it in both: 40 numbers per frame show as about
  // 600 kB per window; a one-off growth of the JIT or three.js's caches shows in one only).
  test.setTimeout(400_000);
  const console = watchConsole(page);
  await page.setViewportSize({ width: 480, height: 320 });
  await openScene(page, 'scene=reflections&step=5', 'reflections');
  await waitForType(page, 'screw');
  await page.locator('.refl-repeat').click();
  await expect(page.locator('.refl-repeat')).toHaveAttribute('aria-pressed', 'true');
  // The shell pauses a view that is off-screen; at this size the panel sits below the view.
  await page.locator('canvas.qlab-canvas').scrollIntoViewIfNeeded();
  const growth = await heapGrowthPerWindow(page, { warmup: 400, frames: 600 });
  test
    .info()
    .annotations.push({ type: 'heap growth per 600 frames (bytes)', description: growth.join(', ') });
  expect(Math.min(...growth)).toBeLessThan(200_000);
  await page.locator('.refl-repeat').click();
  await expect(page.locator('.refl-repeat')).toHaveAttribute('aria-pressed', 'false');
  const t = Number((await getState(page)).params.t);
  expect(t).toBeGreaterThanOrEqual(0);
  expect(t).toBeLessThanOrEqual(1);
  console.expectNone();
});

test('every step opened by URL with only step=N shows its own figure: planes, type, labels apart, figure filling the view', async ({
  page,
}) => {
  test.setTimeout(400_000);
  const console = watchConsole(page);
  const claims: [string, (d: Derived) => void][] = [
    ['reflection', () => {}],
    ['rotation', (d) => expect(d.angleRad).toBeCloseTo(Math.PI / 3, 10)],
    ['rotation', (d) => expect(d.angleRad).toBeCloseTo(Math.PI / 2, 10)],
    ['translation', (d) => expect(maxAbsDiff(d.translation!, [1.5, 0, 0])).toBeLessThan(1e-12)],
    ['screw', (d) => expect(d.screw!.slide).toBeCloseTo(1.5, 10)],
    ['rotation', (d) => expect(d.angleRad).toBeCloseTo(2 * Math.acos(0.6), 10)],
  ];
  for (let step = 1; step <= claims.length; step++) {
    await openScene(page, `scene=reflections&step=${step}`, 'reflections');
    const [type, check] = claims[step - 1];
    const s = await waitForType(page, type);
    const d = expectMatchesMath(s);
    check(d);
    // The step's own planes, as its preset sets them.
    const preset = STEPS[step - 1].preset as Record<string, unknown>;
    for (const [k, v] of Object.entries(preset)) expect(s.params[k], `step ${step}: ${k}`).toEqual(v);
    // The body stands off every acting plane (its images are never cut by a disc).
    const body = (s.derived as { body: number[] }).body;
    for (const p of d.planes) {
      const gap = Math.abs(p.normal[0] * body[0] + p.normal[1] * body[1] + p.normal[2] * body[2] - p.offset);
      expect(gap, `step ${step}: the body's distance from a plane`).toBeGreaterThan(0.7);
    }
    // Let the framing and the motion settle, then read the labels and the drawn pixels.
    await page.waitForTimeout(3500);
    const boxes = await page.$$eval('.qlab-labels .qlab-label', (els) =>
      els
        .filter((e) => (e.textContent ?? '') !== '' && getComputedStyle(e).display !== 'none')
        .map((e) => {
          const r = e.getBoundingClientRect();
          return { text: e.textContent ?? '', x: r.x, y: r.y, w: r.width, h: r.height };
        }),
    );
    expect(boxes.length).toBeGreaterThan(1);
    expectLabelsApart(boxes, `step ${step}`);
    // What is drawn (everything that is not the background) spans at least half the shorter side.
    const canvas = page.locator('canvas.qlab-canvas');
    const cb = (await canvas.boundingBox())!;
    const png = PNG.sync.read(await canvas.screenshot());
    const bg = [png.data[0], png.data[1], png.data[2]];
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    for (let y = 0; y < png.height; y += 2)
      for (let x = 0; x < png.width; x += 2) {
        const o = 4 * (y * png.width + x);
        const diff =
          Math.abs(png.data[o] - bg[0]) +
          Math.abs(png.data[o + 1] - bg[1]) +
          Math.abs(png.data[o + 2] - bg[2]);
        if (diff > 30) {
          minX = Math.min(minX, x);
          maxX = Math.max(maxX, x);
          minY = Math.min(minY, y);
          maxY = Math.max(maxY, y);
        }
      }
    const shorter = Math.min(png.width, png.height);
    expect(Math.max(maxX - minX, maxY - minY), `step ${step}: the figure's extent`).toBeGreaterThan(
      0.5 * shorter,
    );
    expect(cb.width).toBeGreaterThan(0);
  }
  console.expectNone();
});

/** Display formulas of the side panel wider than their box (they would need sideways scrolling). */
async function overflowingFormulas(page: Page): Promise<string[]> {
  return page.$$eval('.deriv-math .katex-display, .scene-panel .katex-display', (els) =>
    els
      .filter((e) => e.scrollWidth > e.clientWidth + 1)
      .map((e) => `${e.scrollWidth - e.clientWidth}px: ${e.querySelector('annotation')?.textContent ?? ''}`),
  );
}

test('at 1280x720 in the desktop layout no display formula of the side panel needs sideways scrolling', async ({
  page,
}) => {
  test.setTimeout(400_000);
  await page.setViewportSize({ width: 1280, height: 720 });
  const nearlyParallel = 'count=2&n2=1,0.0000001,0&d2=1';
  const offOrigin = 'count=2&n1=1,0,0&d1=0.5&n2=0.6,0.8,0&d2=-0.25';
  const screwIll = 'count=4&n1=1,0,0&d1=0&n2=0.8,0.6,0&d2=0&n3=0.80006,0.59992,0&d3=0.80006&n4=1,0,0&d4=1';
  const queries = [
    ...[1, 2, 3, 4, 5, 6].map((step) => `step=${step}`),
    `step=3&${nearlyParallel}`,
    `step=3&${offOrigin}`,
    `step=5&${screwIll}`,
    'step=1&count=3',
    'step=1&d1=0.75',
  ];
  const failures: string[] = [];
  for (const lang of ['en', 'es'])
    for (const q of queries) {
      await openScene(page, `scene=reflections&lang=${lang}&${q}`, 'reflections', { timeout: 120_000 });
      for (const f of await overflowingFormulas(page)) failures.push(`${lang} ${q}: ${f}`);
    }
  expect(failures).toEqual([]);
});
