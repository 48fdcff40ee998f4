/**
 * Scene `gimbal` in a real Chromium. `derived` is checked against src/math computed here, in Node:
 * the quaternion is fromEuler of the angles for seeded random angles in several orders, set by URL
 * and by qlab:set-state; gimbalLock is true at pitch ±90° in the default order and false at 60°, and
 * the lock indicator says so; pixels are drawn, formulas render, the console stays clean; bad input
 * falls back to the defaults with a notice; the three animations commit what they should (a small
 * rotation about x at the lock makes the Euler angles jump while q moves by 2 sin(δ/4); the sweep at
 * the lock leaves the orientation unchanged; "go to the lock" ends locked).
 */
import { expect, test, type Page } from '@playwright/test';
import {
  expectDrawn,
  expectFormulas,
  getState,
  maxAbsDiff,
  openScene,
  setState,
  watchConsole,
} from './helpers';
import { fromAxisAngle, fromEuler, mul, sameRotation, type EulerOrder, type Quat } from '../../src/math';
import { mulberry32 as rng } from '../seeded-random';

test.use({ viewport: { width: 1000, height: 640 } });

const DEG = Math.PI / 180;

interface Derived {
  quaternion: number[];
  matrix3: number[];
  gimbalLock: boolean;
  rank: number;
  determinant: number;
  order: string;
  anglesDeg: number[];
}

async function derived(page: Page): Promise<Derived> {
  return (await getState(page)).derived as unknown as Derived;
}

function expectQuat(d: Derived, anglesDeg: number[], order: EulerOrder): void {
  const q = fromEuler([anglesDeg[0] * DEG, anglesDeg[1] * DEG, anglesDeg[2] * DEG], order);
  // fromEuler is deterministic: componentwise equal (same sign), and of course the same rotation.
  expect(maxAbsDiff(d.quaternion, [...q])).toBeLessThan(1e-12);
  expect(sameRotation(d.quaternion as unknown as Quat, q)).toBe(true);
}

test('set-state in several orders, the lock at ±90° and not at 60°, bad input falls back with a notice', async ({
  page,
}) => {
  const console = watchConsole(page);
  // Bad URL values: the defaults, with a notice naming each parameter.
  await openScene(page, 'scene=gimbal&order=bogus&pitch=NaN&yaw=500&step=4', 'gimbal');
  let d = await derived(page);
  expect(d.order).toBe('xyz');
  expect(d.anglesDeg).toEqual([30, 40, 20]);
  const notices = page.locator('.notices');
  await expect(notices).toBeVisible();
  await expect(notices).toContainText('order');
  await expect(notices).toContainText('pitch');
  await expect(notices).toContainText('yaw');
  // A bad set-state value is refused the same way; the good ones in the message still apply.
  d = (await setState(page, { order: 'xyx ', roll: 45 })).derived as unknown as Derived;
  expect(d.order).toBe('xyz');
  expect(d.anglesDeg[2]).toBe(45);

  // Seeded random angles in several orders, fixed and moving axes, Tait–Bryan and proper Euler.
  const rand = rng(20261214);
  const orders: EulerOrder[] = ['zyx', 'XYZ', 'zxz', 'YXY'];
  for (const order of orders) {
    const a = [0, 1, 2].map(() => Math.round((rand() * 360 - 180) * 1000) / 1000);
    d = (await setState(page, { yaw: a[0], pitch: a[1], roll: a[2], order })).derived as unknown as Derived;
    expect(d.order, order).toBe(order);
    expect(d.anglesDeg).toEqual(a);
    expectQuat(d, a, order);
  }

  // The lock, in the default order, and the indicator in the panel.
  const status = page.getByTestId('gimbal-status');
  d = (await setState(page, { order: 'xyz', yaw: 25, pitch: 90, roll: -70 })).derived as unknown as Derived;
  expect(d.gimbalLock).toBe(true);
  expect(d.rank).toBe(2);
  expect(Math.abs(d.determinant)).toBeLessThan(1e-15);
  expectQuat(d, [25, 90, -70], 'xyz');
  await expect(status).toHaveAttribute('data-lock', 'true');
  await expectDrawn(page);
  d = (await setState(page, { pitch: -90 })).derived as unknown as Derived;
  expect(d.gimbalLock).toBe(true);
  d = (await setState(page, { pitch: 60 })).derived as unknown as Derived;
  expect(d.gimbalLock).toBe(false);
  expect(d.rank).toBe(3);
  expect(d.determinant).toBeCloseTo(Math.cos(60 * DEG), 14);
  await expect(status).toHaveAttribute('data-lock', 'false');
  await expect(status).toContainText('det J = cos φ = 0.5');
  await expectFormulas(page);
  console.expectNone();
});

test('angles by URL; the animations: the sweep and a small rotation at the lock, going to the lock', async ({
  page,
}) => {
  const console = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openScene(page, 'scene=gimbal&yaw=30&pitch=90&roll=20&order=xyz&step=4', 'gimbal');
  let d = await derived(page);
  expectQuat(d, [30, 90, 20], 'xyz');
  expect(d.gimbalLock).toBe(true);
  const q0 = d.quaternion as unknown as Quat;
  await expectDrawn(page);

  // The sweep at the lock: θ and ψ change, the orientation does not.
  await page.getByRole('button', { name: /^Sweep .* together/ }).click();
  await expect.poll(async () => (await derived(page)).anglesDeg[0]).not.toBe(30);
  d = await derived(page);
  expect(d.gimbalLock).toBe(true);
  expect(sameRotation(d.quaternion as unknown as Quat, q0, 1e-6)).toBe(true);
  expect(d.anglesDeg[2] - d.anglesDeg[0]).toBeCloseTo(20 - 30, 4); // ψ − θ is what survives at +90°

  // A 10° rotation about x at the lock: q moves by 2 sin(10°/4), the Euler angles jump.
  const qBefore = d.quaternion as unknown as Quat;
  const anglesBefore = d.anglesDeg;
  await page.getByRole('button', { name: 'Turn 10° about x' }).click();
  await expect.poll(async () => (await derived(page)).gimbalLock).toBe(false);
  d = await derived(page);
  const expected = mul(fromAxisAngle([1, 0, 0], 10 * DEG), qBefore);
  expect(sameRotation(d.quaternion as unknown as Quat, expected, 1e-6)).toBe(true);
  const jump = Math.max(...d.anglesDeg.map((a, k) => Math.abs(a - anglesBefore[k])));
  expect(jump).toBeGreaterThan(30);
  await expect(page.getByTestId('gimbal-nudge')).toContainText('|Δq| = 0.0872');

  // Go to the lock, animated this time (frames drawn, then committed).
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  await setState(page, { yaw: 10, pitch: 50, roll: -40 });
  await page.getByRole('button', { name: /Go to the lock/ }).click();
  // The shell pauses a view scrolled out of sight: bring it back so that the animation runs.
  await page.locator('canvas.qlab-canvas').scrollIntoViewIfNeeded();
  await expect.poll(async () => (await derived(page)).gimbalLock, { timeout: 15_000 }).toBe(true);
  d = await derived(page);
  expect(d.anglesDeg).toEqual([10, 90, -40]);
  console.expectNone();
});

test('while the sweep plays, the side panel is written only where something changed', async ({ page }) => {
  const console = watchConsole(page);
  await openScene(page, 'scene=gimbal&yaw=30&pitch=90&roll=20&order=xyz&step=4', 'gimbal');
  // Every write into the side panel (scene panel, derivation, readout) during the sweep: a text put
  // back as it was, or an attribute set to the value it had, still costs a layout and a repaint.
  await page.evaluate(() => {
    const w = window as unknown as { __writes: { noop: string[]; real: number } };
    w.__writes = { noop: [], real: 0 };
    const where = (n: Node): string => {
      const e = n instanceof Element ? n : n.parentElement;
      return e ? `${e.tagName.toLowerCase()}.${e.getAttribute('class') ?? ''}` : '?';
    };
    new MutationObserver((list) => {
      for (const m of list) {
        if (m.type === 'attributes') {
          if ((m.target as Element).getAttribute(m.attributeName!) === m.oldValue)
            w.__writes.noop.push(`${m.attributeName} on ${where(m.target)}`);
          else w.__writes.real++;
        } else if (m.type === 'childList' && m.addedNodes.length === 1 && m.removedNodes.length === 1) {
          if (m.addedNodes[0].textContent === m.removedNodes[0].textContent)
            w.__writes.noop.push(`text of ${where(m.target)}`);
          else w.__writes.real++;
        } else w.__writes.real++;
      }
    }).observe(document.querySelector('.side')!, {
      subtree: true,
      childList: true,
      characterData: true,
      attributes: true,
      attributeOldValue: true,
    });
  });
  await page.getByRole('button', { name: /^Sweep .* together/ }).click();
  await expect.poll(async () => (await derived(page)).anglesDeg[0], { timeout: 15_000 }).not.toBe(30);
  const read = () =>
    page.evaluate(() => (window as unknown as { __writes: { noop: string[]; real: number } }).__writes);
  // The angles moved: the table, the status and the numbers of the derivation lines in view were
  // written (a few live ticks' worth; the sweep lasts 3.2 s at ten ticks a second)...
  await expect.poll(async () => (await read()).real, { timeout: 15_000 }).toBeGreaterThan(20);
  const writes = await read();
  // ...and nothing was written again as it stood (the fixed notes, headings, buttons, hidden parts).
  expect([...new Set(writes.noop)]).toEqual([]);
  console.expectNone();
});

test('while the sweep plays, the panel out of view waits; scrolled into view it shows the frame', async ({
  page,
}) => {
  const console = watchConsole(page);
  await openScene(page, 'scene=gimbal&yaw=30&pitch=90&roll=20&order=xyz&step=4', 'gimbal');
  const cell = page.locator('.gimbal-table tbody tr').first().locator('td').first();
  /** The angle the panel's table shows for θ (degrees). */
  const shown = async () => Number(/(-?[\d.]+)°/.exec((await cell.textContent()) ?? '')?.[1]);
  expect(await shown()).toBe(30);
  const plotPaths = () =>
    page.evaluate(() =>
      [...document.querySelectorAll('.gimbal-plot polyline')].map((p) => p.getAttribute('points')).join('|'),
    );
  const before = await plotPaths();
  expect(before.length).toBeGreaterThan(100); // three curves' points
  // The panel's scroller at its top (the panel below the derivation, out of view), and the sweep
  // started from the page without scrolling to its button (as the presenter's key does).
  await page.evaluate(() => {
    let s: HTMLElement | null = document.querySelector('.scene-panel');
    while (s && !(s.scrollHeight > s.clientHeight && /auto|scroll/.test(getComputedStyle(s).overflowY)))
      s = s.parentElement;
    if (!s) throw new Error('no scroller above the scene panel');
    s.scrollTop = 0;
    const panel = document.querySelector('.scene-panel')!.getBoundingClientRect();
    if (panel.top < s.getBoundingClientRect().bottom) throw new Error('the scene panel is still in view');
    const sweep = [...document.querySelectorAll('button')].find((b) =>
      /^Sweep .* together/.test(b.textContent ?? ''),
    );
    sweep!.click();
  });
  // The frame's angle has moved (qlab:state follows the frame)...
  await expect.poll(async () => (await derived(page)).anglesDeg[0], { timeout: 15_000 }).not.toBe(30);
  // ...and the panel out of view still shows the angle it had, its curves as they were.
  expect(await shown()).toBe(30);
  expect(await plotPaths()).toBe(before);
  // Scrolled into view mid-sweep, it shows the frame: an angle between the start and the end.
  await page.locator('.gimbal-plot').scrollIntoViewIfNeeded();
  await expect
    .poll(async () => {
      const deg = await shown();
      return deg > 30.05 && deg < 149.95 ? 'mid-sweep' : deg;
    })
    .toBe('mid-sweep');
  expect(await plotPaths()).not.toBe(before);
  // The end shows the stored state.
  await expect.poll(async () => (await derived(page)).anglesDeg[0], { timeout: 15_000 }).toBe(150);
  await expect.poll(shown).toBe(150);
  console.expectNone();
});

test.describe('leader lines', () => {
  // A view too narrow for the rings' names to stand in a column left of the rig: each stands on its
  // ring, and the layer moves the inner one off its spot, with a leader.
  test.use({ viewport: { width: 900, height: 700 } });

  test('a shown leader line has its label’s colour, also after the theme changes the label’s colour', async ({
    page,
  }) => {
    const console = watchConsole(page);
    await openScene(page, 'scene=gimbal&yaw=30&pitch=90&roll=20&order=xyz&step=4&theme=light', 'gimbal');
    /** Each shown leader: its label's text, the line's colour and the label's colour (computed). */
    const leaders = () =>
      page.evaluate(() => {
        const out: [string, string, string][] = [];
        for (const layer of document.querySelectorAll('.qlab-labels')) {
          // A layer's lines and labels are made in the same order, one line per label.
          const lines = [...layer.querySelectorAll('.qlab-leaders line')];
          const labels = [...layer.querySelectorAll(':scope > .qlab-label')];
          lines.forEach((l, i) => {
            if (l.getAttribute('visibility') === 'visible')
              out.push([
                labels[i].textContent ?? '',
                getComputedStyle(l).color,
                getComputedStyle(labels[i]).color,
              ]);
          });
        }
        return out;
      });
    // The projector theme (key P) recolours the ring labels (the scene sets their colour) and moves
    // the inner ring's label off its spot, with a leader.
    await page.locator('body').press('p');
    await expect(page.locator('html')).toHaveAttribute('data-theme', 'projector');
    await expect.poll(async () => (await leaders()).map(([text]) => text)).toContain('θ (x) inner');
    const shown = await leaders();
    for (const [text, line, label] of shown) expect(line, text).toBe(label);
    const inner = shown.find(([text]) => text === 'θ (x) inner')!;
    expect(inner[2]).not.toBe('rgb(27, 27, 27)'); // the ring's own colour, not the text's
    console.expectNone();
  });
});
