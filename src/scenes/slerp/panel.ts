/**
 * The `slerp` scene's own DOM in the shell's panel (no three.js): play / pause / back to the start
 * with the live t, the axis–angle form for the ends (panel-axisform.ts), the three figures (the
 * speed and precision charts of panel-charts.ts, the great circle of panel-circle.ts) and a
 * collapsed "How this is computed". The figure of the current step comes first and is marked.
 *
 * The figures are rebuilt only when what they show changes (the ends, the comparison, the arithmetic,
 * the language, the step), never per frame; per frame `setFrame` moves the cursor and markers
 * (SVGTransforms) and writes the t readout only when its two decimals change.
 */
import { h } from '../../kit/dom';
import { fmt } from '../../kit/format';
import type { Lang, SceneContext } from '../../kit/types';
import { createAxisAngleForm } from './panel-axisform';
import { circleFigure, type CircleFigure } from './panel-circle';
import { chartOf, type Sample, type SlerpSnapshot } from './model';
import type { Params } from './params';
import { precisionChart, speedChart, type SpeedChart } from './panel-charts';
import { richNodes, setRich } from './panel-rich';
import { PANEL } from './strings';

export interface PanelHandlers {
  onPlay(): void;
  onRewind(): void;
}

export type FigureName = 'speed' | 'circle' | 'precision';

export interface Panel {
  /** Shows a new state (rebuilding the figures only when what they show changed). */
  update(snap: SlerpSnapshot, playing: boolean): void;
  /** The frame on screen: the t readout, the cursor, the markers. Allocation-free. */
  setFrame(t: number, sample: Sample): void;
  /** The figure element of a chart, to show elsewhere (the view's second panel) or put back. */
  figure(name: FigureName): HTMLElement;
  /** Puts a figure back in its place in the panel. */
  restore(name: FigureName): void;
  dispose(): void;
}

/** t as the readout writes it, t = 0.00 … t = 1.00: made once, so the frame loop builds no string. */
const T_TEXT: readonly string[] = Array.from(
  { length: 101 },
  (_, k) => `t = ${fmt(k / 100, 2, { trim: false })}`,
);

export function createPanel(host: HTMLElement, ctx: SceneContext<Params>, handlers: PanelHandlers): Panel {
  const playBtn = h('button', { type: 'button', class: 'slerp-play' });
  const rewindBtn = h('button', { type: 'button', class: 'slerp-rewind' });
  const tOut = h('output', { class: 'slerp-t', 'aria-live': 'off' });
  playBtn.addEventListener('click', handlers.onPlay);
  rewindBtn.addEventListener('click', handlers.onRewind);
  const axisForm = createAxisAngleForm(ctx);
  const caption = {
    speed: h('figcaption'),
    circle: h('figcaption'),
    precision: h('figcaption'),
  };
  const slot = {
    speed: h('div', { class: 'slerp-fig-body' }),
    circle: h('div', { class: 'slerp-fig-body' }),
    precision: h('div', { class: 'slerp-fig-body' }),
  };
  const circleNote = h('p', { class: 'slerp-circle-note' });
  const figs = {
    speed: h('figure', { class: 'slerp-fig slerp-speed' }, caption.speed, slot.speed),
    circle: h('figure', { class: 'slerp-fig slerp-circle' }, caption.circle, slot.circle, circleNote),
    precision: h('figure', { class: 'slerp-fig slerp-precision' }, caption.precision, slot.precision),
  };
  const howSummary = h('summary');
  const howList = h('ul');
  const how = h('details', { class: 'slerp-how' }, howSummary, howList);
  const places = {
    speed: h('div', { class: 'slerp-place' }, figs.speed),
    circle: h('div', { class: 'slerp-place' }, figs.circle),
    precision: h('div', { class: 'slerp-place' }, figs.precision),
  };
  const root = h(
    'section',
    { class: 'slerp-panel', 'data-scene': 'slerp' },
    h('div', { class: 'slerp-transport' }, playBtn, rewindBtn, tOut),
    places.speed,
    places.circle,
    places.precision,
    axisForm.element,
    how,
  );
  host.append(root);

  let speed: SpeedChart | null = null;
  let circle: CircleFigure | null = null;
  let keys = { speed: '', circle: '', precision: '', lang: '' };
  let tIndex = -1;
  let lastPlaying: boolean | null = null;
  let lastLang: Lang | null = null;

  function setPlaying(playing: boolean, lang: Lang): void {
    if (playing === lastPlaying && lang === lastLang) return;
    lastPlaying = playing;
    playBtn.textContent = playing ? `⏸ ${PANEL.pause[lang]}` : `▶ ${PANEL.play[lang]}`;
    playBtn.setAttribute('aria-pressed', playing ? 'true' : 'false');
    playBtn.setAttribute('aria-label', playing ? PANEL.pause[lang] : PANEL.play[lang]);
  }

  return {
    update(snap, playing) {
      const { lang, params, step, model: m } = snap;
      setPlaying(playing, lang);
      if (lang !== lastLang) {
        lastLang = lang;
        rewindBtn.textContent = PANEL.toStart[lang];
        caption.speed.textContent = `${PANEL.speedTitle[lang]}`;
        setRich(caption.circle, PANEL.circleTitle[lang]);
        setRich(circleNote, PANEL.circleDesc[lang]);
        caption.precision.textContent = PANEL.precisionTitle[lang];
        howSummary.textContent = PANEL.howTitle[lang];
        howList.replaceChildren(...PANEL.how.map((t) => h('li', {}, ...richNodes(t[lang]))));
      }
      const k = m.path.key;
      const next = {
        speed: `${k}|${params.compare}|${lang}`,
        circle: `${k}|${params.compare}|${lang}`,
        precision: `${k}|${params.precision}|${lang}`,
        lang,
      };
      if (next.speed !== keys.speed) {
        speed = speedChart(m.path, params.compare, lang);
        slot.speed.replaceChildren(speed.element);
      }
      if (next.circle !== keys.circle) {
        circle = circleFigure(m.path, params.compare, lang);
        slot.circle.replaceChildren(circle.element);
      }
      if (next.precision !== keys.precision)
        slot.precision.replaceChildren(precisionChart(m.drift, params.precision, lang));
      keys = next;
      tIndex = -1;
      // The current step's figure first, marked.
      const current = chartOf(step);
      for (const name of ['speed', 'circle', 'precision'] as const) {
        figs[name].classList.toggle('is-current', name === current);
        places[name].classList.toggle('is-first', name === current);
      }
      axisForm.update(params.qs, params.qf, lang);
    },
    setFrame(t, sample) {
      const k = Math.round(t * 100);
      if (k !== tIndex) {
        tIndex = k;
        tOut.textContent = T_TEXT[k];
      }
      speed?.setT(t);
      circle?.setSample(sample);
    },
    figure(name) {
      return figs[name];
    },
    restore(name) {
      if (figs[name].parentElement !== places[name]) places[name].append(figs[name]);
    },
    dispose() {
      axisForm.dispose();
      playBtn.removeEventListener('click', handlers.onPlay);
      rewindBtn.removeEventListener('click', handlers.onRewind);
      root.remove();
    },
  };
}
