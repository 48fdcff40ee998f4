/**
 * The scene's own panel (DOM only): the ladder S¹ → ℝ, S² → ℂ, S³ → ℝ³ as three small figures (the
 * current rung marked), a hint for the step, Play, and per step: the claim and how it holds side by
 * side, with what each of the two pictures shows (step 4), the base-point presets (step 5).
 */
import { fill, fmtDeg } from '../../kit/format';
import { fmtComplex } from './describe';
import { h, svg } from '../../kit/dom';
import type { Lang } from '../../kit/types';
import type { StereoSnapshot } from './model';
import { PANEL, type PanelKey } from './strings';

export type BasePreset = 'one' | 'circle' | 'few' | 'clear';

export interface PanelHandlers {
  play(): void;
  basePreset(kind: BasePreset): void;
}

export interface Panel {
  update(snap: StereoSnapshot, playing: boolean): void;
  dispose(): void;
}

function ladderFigure(n: 1 | 2 | 3): SVGSVGElement {
  const parts: SVGElement[] = [];
  if (n === 1) {
    parts.push(svg('line', { x1: 4, y1: 40, x2: 76, y2: 40, class: 'st-ink' }));
    parts.push(svg('circle', { cx: 40, cy: 26, r: 14, class: 'st-ink st-none' }));
    parts.push(svg('line', { x1: 40, y1: 12, x2: 70, y2: 40, class: 'st-ray' }));
    parts.push(svg('circle', { cx: 40, cy: 12, r: 2.6, class: 'st-pole' }));
  } else if (n === 2) {
    parts.push(svg('polygon', { points: '6,44 26,30 78,30 58,44', class: 'st-ink st-sheet' }));
    parts.push(svg('circle', { cx: 42, cy: 24, r: 14, class: 'st-ink st-none' }));
    parts.push(svg('ellipse', { cx: 42, cy: 24, rx: 14, ry: 4, class: 'st-ink st-none st-thin' }));
    parts.push(svg('line', { x1: 42, y1: 10, x2: 70, y2: 40, class: 'st-ray' }));
    parts.push(svg('circle', { cx: 42, cy: 10, r: 2.6, class: 'st-pole' }));
  } else {
    parts.push(svg('circle', { cx: 40, cy: 26, r: 18, class: 'st-ink st-ball' }));
    parts.push(svg('circle', { cx: 40, cy: 26, r: 8, class: 'st-ink st-none st-thin' }));
    parts.push(svg('line', { x1: 22, y1: 26, x2: 58, y2: 26, class: 'st-ink st-thin' }));
    parts.push(svg('circle', { cx: 40, cy: 26, r: 2.2, class: 'st-pole' }));
  }
  return svg('svg', { viewBox: '0 0 80 50', width: 80, height: 50, 'aria-hidden': 'true' }, ...parts);
}

export function createPanel(host: HTMLElement, on: PanelHandlers): Panel {
  let lang: Lang = 'en';
  const texts: { el: HTMLElement; key: PanelKey }[] = [];
  const tx = <E extends HTMLElement>(el: E, key: PanelKey): E => {
    texts.push({ el, key });
    return el;
  };

  const rungs = ([1, 2, 3] as const).map((n) =>
    h(
      'figure',
      { class: 'st-rung' },
      ladderFigure(n),
      h(
        'figcaption',
        {},
        tx(h('strong'), `ladder${n}` as PanelKey),
        h('br'),
        tx(h('span'), `ladder${n}Note` as PanelKey),
      ),
    ),
  );
  const ladder = h('div', { class: 'st-ladder', role: 'group' }, ...rungs);
  const ladderHeading = tx(h('h3', { class: 'st-heading' }), 'ladder');
  const hint = h('p', { class: 'st-hint' });
  const play = h('button', { type: 'button', class: 'st-play' });
  play.addEventListener('click', () => on.play());

  const claim = h(
    'div',
    { class: 'st-side st-claim' },
    tx(h('h3', { class: 'st-heading' }), 'claimHeading'),
    tx(h('blockquote'), 'claim'),
  );
  const fix = h(
    'div',
    { class: 'st-side st-fix' },
    tx(h('h3', { class: 'st-heading' }), 'fixHeading'),
    tx(h('p'), 'fix'),
  );
  const leftStatus = h('p', { class: 'st-status' });
  const rightStatus = h('p', { class: 'st-status' });
  const step4 = h(
    'section',
    { class: 'st-step4' },
    h('div', { class: 'st-columns' }, claim, fix),
    h('div', { class: 'st-statuses', role: 'status' }, leftStatus, rightStatus),
  );

  const presetButtons = (
    [
      ['one', 'baseOne'],
      ['circle', 'baseCircle'],
      ['few', 'baseFew'],
      ['clear', 'baseClear'],
    ] as const
  ).map(([kind, key]) => {
    const b = tx(h('button', { type: 'button', class: `st-base-${kind}` }), key);
    b.addEventListener('click', () => on.basePreset(kind));
    return b;
  });
  const count = h('p', { class: 'st-count' });
  const step5 = h(
    'section',
    { class: 'st-step5' },
    tx(h('h3', { class: 'st-heading' }), 'baseHeading'),
    tx(h('p', { class: 'st-hint' }), 'baseHint'),
    h('div', { class: 'st-buttons' }, ...presetButtons),
    count,
  );

  const root = h('section', { class: 'st-panel' }, ladderHeading, ladder, hint, play, step4, step5);
  host.append(root);

  return {
    update(snap, playing) {
      lang = snap.lang;
      for (const { el, key } of texts) el.textContent = PANEL[key][lang];
      ladder.setAttribute('aria-label', PANEL.ladder[lang]);
      const rung = snap.step === 1 ? 0 : snap.step === 5 ? 2 : 1;
      rungs.forEach((r, i) => r.classList.toggle('st-current', i === rung));
      const hintKey: PanelKey | null = snap.step === 1 ? 's1Hint' : snap.step === 2 ? 'dragHint' : null;
      hint.textContent = hintKey ? PANEL[hintKey][lang] : '';
      hint.hidden = hintKey === null;
      play.hidden = snap.step === 5;
      play.textContent = (playing ? PANEL.pause : PANEL.play)[lang];
      play.setAttribute('aria-pressed', playing ? 'true' : 'false');
      step4.hidden = snap.step !== 4;
      step5.hidden = snap.step !== 5;
      const m = snap.model;
      const alpha = fmtDeg(m.centreTurnRad);
      const what = (m.euclidean ? PANEL.euclideanYes : PANEL.euclideanNo)[lang];
      leftStatus.textContent = fill(PANEL.leftMap[lang], { alpha, what });
      rightStatus.textContent = fill(PANEL.rightMap[lang], { alpha, c: fmtComplex(m.centre) });
      count.textContent = fill(PANEL.baseCount[lang], { n: m.base.length });
    },
    dispose() {
      root.remove();
    },
  };
}
