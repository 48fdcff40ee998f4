/**
 * The layout measured, for every scene and every step, at four page sizes and two embed
 * sizes: the document never scrolls as a whole (desktop and embeds; a phone only never scrolls
 * sideways), every visible slider at least 96 px wide, every display formula either fits its box or
 * scrolls sideways inside it with a visible cue (nothing clips it), the 3D view's share of the page or
 * frame, tap targets of at least 44x44 CSS px on the phone, and no two visible 3D labels overlapping
 * by more than 20 % of the smaller. One page per size: the scenes are switched and the steps moved
 * with `qlab:set-state` (no reload per shot), with reduced motion so that each step shows its end.
 * Every problem is collected and reported at once. `QLAB_LAYOUT_SHOTS=1` also writes a screenshot of
 * every step into screenshots/layout/ (git-ignored) to look at.
 */
import { expect, test, type Page } from '@playwright/test';
import { openScene, setState, watchConsole } from './helpers';

interface Size {
  name: string;
  width: number;
  height: number;
  query: string;
  /** The least share of the page (width on a desktop, height on a phone, area in an embed) for the view. */
  view: { kind: 'width' | 'height' | 'area'; min: number } | null;
  /** The document may scroll vertically (a phone: stacked). */
  docScrolls: boolean;
  phone: boolean;
  /** Stage mode: a one-line header and the key formula as the view's caption. */
  stage?: boolean;
}

const SIZES: Size[] = [
  {
    name: '1280x720',
    width: 1280,
    height: 720,
    query: 'lang=en&theme=light',
    view: { kind: 'width', min: 0.6 },
    docScrolls: false,
    phone: false,
  },
  {
    name: '1920x1080-projector',
    width: 1920,
    height: 1080,
    query: 'lang=en&theme=projector',
    view: { kind: 'width', min: 0.6 },
    docScrolls: false,
    phone: false,
  },
  {
    name: 'stage-1920x1080',
    width: 1920,
    height: 1080,
    query: 'lang=en&theme=projector&layout=stage',
    view: { kind: 'width', min: 0.95 },
    docScrolls: false,
    phone: false,
    stage: true,
  },
  {
    name: '1024x768',
    width: 1024,
    height: 768,
    query: 'lang=en&theme=light',
    view: null,
    docScrolls: false,
    phone: false,
  },
  {
    name: '390x844',
    width: 390,
    height: 844,
    query: 'lang=es&theme=light',
    view: { kind: 'height', min: 0.45 },
    docScrolls: true,
    phone: true,
  },
  {
    name: 'embed-700x450',
    width: 700,
    height: 450,
    query: 'lang=en&theme=light&embed=1',
    view: { kind: 'area', min: 0.55 },
    docScrolls: false,
    phone: false,
  },
  {
    name: 'embed-480x320',
    width: 480,
    height: 320,
    query: 'lang=en&theme=light&embed=1',
    view: { kind: 'area', min: 0.55 },
    docScrolls: false,
    phone: false,
  },
];

interface Measured {
  problems: string[];
  sliders: number;
  formulas: number;
  labels: number;
}

/** Measures the page as it is now; every finding is a sentence naming what and where. */
function measure(page: Page, size: Size, tab: string | null): Promise<Measured> {
  return page.evaluate(
    ([sz, tab]) => {
      const problems: string[] = [];
      const W = window.innerWidth;
      const H = window.innerHeight;
      const doc = document.documentElement;
      const shown = (el: Element): boolean => {
        const r = el.getBoundingClientRect();
        if (r.width === 0 && r.height === 0) return false;
        const cs = getComputedStyle(el);
        if (cs.visibility === 'hidden' || Number(cs.opacity) === 0) return false;
        // Inside a closed panel (a tab not shown) or a closed <details>.
        return (el as HTMLElement).offsetParent !== null || cs.position === 'fixed';
      };
      const name = (el: Element): string => {
        const id = el.id ? `#${el.id}` : '';
        const cls = el.className && typeof el.className === 'string' ? `.${el.className.split(' ')[0]}` : '';
        const lab =
          el.getAttribute('aria-label') ??
          (el.id ? document.querySelector(`label[for="${el.id}"]`)?.textContent : null) ??
          el.textContent?.trim().slice(0, 30) ??
          '';
        return `${el.tagName.toLowerCase()}${id}${cls} "${lab}"`;
      };

      // The document as a whole.
      if (doc.scrollWidth > W + 1) problems.push(`page scrolls sideways: ${doc.scrollWidth} > ${W}`);
      if (!sz.docScrolls && doc.scrollHeight > H + 1)
        problems.push(`document scrolls: ${doc.scrollHeight} > ${H}`);

      // Sliders.
      let sliders = 0;
      for (const el of document.querySelectorAll('input[type="range"]')) {
        if (!shown(el)) continue;
        sliders++;
        const w = el.getBoundingClientRect().width;
        if (w < 96) problems.push(`slider ${name(el)} is ${w.toFixed(0)} px wide`);
      }
      // Menus: within their column.
      for (const el of document.querySelectorAll('.side select, .scene-panel select, .controls select')) {
        if (!shown(el)) continue;
        const r = el.getBoundingClientRect();
        const col = (el.closest('.side, .embed-panel') ?? document.body).getBoundingClientRect();
        if (r.right > col.right + 1 || r.left < col.left - 1)
          problems.push(`menu ${name(el)} runs past its column (${r.left.toFixed(0)}–${r.right.toFixed(0)})`);
      }

      // Display formulas: fit, or scroll inside their own box with a cue; never clipped.
      let formulas = 0;
      for (const el of document.querySelectorAll('.katex-display')) {
        if (!shown(el)) continue;
        formulas++;
        const inner = (el.querySelector('.katex-html') ?? el) as HTMLElement;
        const r = inner.getBoundingClientRect();
        let a: HTMLElement | null = el as HTMLElement;
        let scroller: HTMLElement | null = null;
        while (a && a !== document.body) {
          const cs = getComputedStyle(a);
          const ox = cs.overflowX;
          if (ox === 'auto' || ox === 'scroll') {
            scroller = a;
            break;
          }
          if ((ox === 'hidden' || ox === 'clip') && a !== el) {
            const b = a.getBoundingClientRect();
            if (r.right > b.right + 1 || r.left < b.left - 1) {
              problems.push(`formula clipped by ${name(a)}: "${el.textContent?.slice(0, 40)}"`);
              break;
            }
          }
          a = a.parentElement;
        }
        if (scroller) {
          if (scroller.scrollWidth > scroller.clientWidth + 1) {
            const cs = getComputedStyle(scroller);
            const cue =
              cs.backgroundImage !== 'none' ||
              scroller.classList.contains('is-overflowing') ||
              scroller.dataset.overflow === 'x';
            if (!cue) problems.push(`formula scrolls without a cue: "${el.textContent?.slice(0, 40)}"`);
          }
          if (
            getComputedStyle(scroller).overflowY === 'hidden' &&
            scroller.scrollHeight > scroller.clientHeight + 2
          )
            problems.push(
              `formula cut at top or bottom (${scroller.scrollHeight} > ${scroller.clientHeight}): "${el.textContent?.slice(0, 40)}"`,
            );
        } else if (r.right > W + 1) {
          problems.push(`formula runs off the page: "${el.textContent?.slice(0, 40)}"`);
        }
      }

      // Derivation lines not hidden under the sticky step header: the current line is in sight.
      const head = document.querySelector('.side-head');
      const cur = document.querySelector('.deriv-line.is-current');
      if (head && cur && shown(head) && shown(cur) && !sz.docScrolls) {
        const hr = head.getBoundingClientRect();
        const cr = cur.getBoundingClientRect();
        if (cr.top < hr.bottom - 2 && cr.bottom > hr.top)
          problems.push(`current derivation line starts under the step header (${cr.top} < ${hr.bottom})`);
      }

      // The view's share.
      const view = document.querySelector('.view');
      if (sz.view && view && (tab === null || tab === 'view')) {
        const r = view.getBoundingClientRect();
        const share =
          sz.view.kind === 'width'
            ? r.width / W
            : sz.view.kind === 'height'
              ? r.height / H
              : (r.width * r.height) / (W * H);
        if (share < sz.view.min)
          problems.push(
            `view is ${(share * 100).toFixed(0)} % of the ${sz.view.kind} (< ${sz.view.min * 100} %)`,
          );
      }

      // Tap targets on the phone.
      if (sz.phone) {
        for (const el of document.querySelectorAll(
          'button, [role="tab"], .scene-link, select, summary, input[type="range"], input[type="checkbox"]',
        )) {
          if (!shown(el)) continue;
          const r = el.getBoundingClientRect();
          // A checkbox counts with its label (the label is the target too).
          let w = r.width;
          let hgt = r.height;
          if (el instanceof HTMLInputElement && el.type === 'checkbox' && el.labels?.[0]) {
            const l = el.labels[0].getBoundingClientRect();
            w = Math.max(r.right, l.right) - Math.min(r.left, l.left);
            hgt = Math.max(r.bottom, l.bottom) - Math.min(r.top, l.top);
          }
          if (w < 44 - 0.5 || hgt < 44 - 0.5)
            problems.push(`tap target ${name(el)} is ${w.toFixed(0)}x${hgt.toFixed(0)}`);
        }
      }

      // Tabs on one row (the scene menu).
      const links = [...document.querySelectorAll('.scene-link')].filter(shown);
      if (links.length > 1) {
        const tops = new Set(links.map((l) => Math.round(l.getBoundingClientRect().top)));
        if (tops.size > 1) problems.push(`scene tabs wrap onto ${tops.size} rows`);
      }

      // 3D labels: no two visible ones overlap by more than 20 % of the smaller.
      const boxes = [...document.querySelectorAll('.qlab-label')]
        .filter((el) => shown(el) && (el.textContent ?? '').trim() !== '')
        .map((el) => ({ el, r: el.getBoundingClientRect() }));
      for (let i = 0; i < boxes.length; i++)
        for (let j = i + 1; j < boxes.length; j++) {
          const a = boxes[i].r;
          const b = boxes[j].r;
          const ow = Math.min(a.right, b.right) - Math.max(a.left, b.left);
          const oh = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
          if (ow <= 0 || oh <= 0) continue;
          const smaller = Math.min(a.width * a.height, b.width * b.height);
          if (ow * oh > 0.2 * smaller)
            problems.push(
              `labels overlap: "${boxes[i].el.textContent}" and "${boxes[j].el.textContent}" (${((ow * oh * 100) / smaller).toFixed(0)} %)`,
            );
        }
      // Stage mode: one line of header, the key formula under the view.
      if (sz.stage) {
        const header = document.querySelector('.app-header')!.getBoundingClientRect();
        if (header.height > 0.08 * H) problems.push(`stage header is ${header.height.toFixed(0)} px tall`);
        if (!document.querySelector('.stage-caption .katex'))
          problems.push('stage mode shows no key formula');
      }
      return { problems, sliders, formulas, labels: boxes.length };
    },
    [size, tab] as const,
  );
}

/** The scenes, from the menu (present, if hidden, in an embed too). */
async function sceneIds(page: Page): Promise<string[]> {
  return page.locator('.scene-link').evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.scene!));
}

async function stepCount(page: Page): Promise<number> {
  return page.evaluate(() => {
    const t = document.querySelector('.step-indicator')?.textContent ?? '';
    const m = /(\d+)\s*(?:\/|of|de)\s*(\d+)/.exec(t);
    return m ? Number(m[2]) : 1;
  });
}

/** Waits for the state's frame: two animation frames and the fonts. */
async function settle(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) =>
        requestAnimationFrame(() =>
          requestAnimationFrame(() => void document.fonts.ready.then(() => resolve())),
        ),
      ),
  );
}

for (const size of SIZES) {
  test(`layout at ${size.name}: every scene, every step`, async ({ page }) => {
    test.setTimeout(600_000);
    const console = watchConsole(page);
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.setViewportSize({ width: size.width, height: size.height });
    await openScene(page, `scene=algebra&${size.query}`, 'algebra');
    const problems: string[] = [];
    let measured = 0;
    for (const id of await sceneIds(page)) {
      await setState(page, { scene: id, step: 1 });
      await expect(page.locator('html')).toHaveAttribute('data-qlab-ready', id);
      const steps = await stepCount(page);
      for (let step = 1; step <= steps; step++) {
        if (step > 1) await setState(page, { step });
        await settle(page);
        // A narrow embed shows View · Derivation · Controls as tabs: each is measured.
        const tabs = await page
          .locator('.embed-tabs [role="tab"]')
          .evaluateAll((els) =>
            els
              .filter((e) => (e as HTMLElement).offsetParent !== null)
              .map((e) => (e as HTMLElement).dataset.tab!),
          );
        for (const tab of tabs.length > 0 ? tabs : [null]) {
          if (tab) {
            await page.locator(`.embed-tabs [data-tab="${tab}"]`).click();
            await settle(page);
          }
          const m = await measure(page, size, tab);
          measured++;
          for (const p of m.problems) problems.push(`${id} step ${step}${tab ? ` (${tab})` : ''}: ${p}`);
          if (process.env.QLAB_LAYOUT_SHOTS)
            await page.screenshot({
              path: `screenshots/layout/${size.name}-${id}-${step}${tab ? `-${tab}` : ''}.png`,
            });
        }
        if (tabs.length > 0) await page.locator('.embed-tabs [data-tab="view"]').click();
      }
    }
    expect(measured).toBeGreaterThanOrEqual(5);
    expect(problems, problems.join('\n')).toEqual([]);
    console.expectNone();
  });
}

test('stage mode: V turns it on and off, the URL says layout=stage, the derivation opens as a drawer', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const console = watchConsole(page);
  await page.setViewportSize({ width: 1280, height: 720 });
  await openScene(page, 'scene=algebra&lang=en', 'algebra');
  const html = page.locator('html');
  await expect(html).not.toHaveClass(/is-stage/);
  await page.keyboard.press('v');
  await expect(html).toHaveClass(/is-stage/);
  await expect(page).toHaveURL(/layout=stage/);
  await expect(page.locator('.stage-caption .katex').first()).toBeVisible();
  await expect(page.locator('.side')).toBeHidden();
  const drawer = page.locator('[data-tool="drawer"]');
  await drawer.click();
  await expect(drawer).toHaveAttribute('aria-expanded', 'true');
  await expect(page.locator('.side')).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(page.locator('.side')).toBeHidden();
  // The caption follows the step.
  const before = await page.locator('.stage-caption').textContent();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => page.locator('.stage-caption').textContent()).not.toBe(before);
  await page.keyboard.press('v');
  await expect(html).not.toHaveClass(/is-stage/);
  await expect(page).not.toHaveURL(/layout=stage/);
  await expect(page.locator('.side')).toBeVisible();
  console.expectNone();
});
