/**
 * The `screw` scene's own DOM in the shell's panel (no three.js): play / pause / back to pose A with
 * the live t (steps 3–5), the speed chart (step 4; scene.ts shows it below the bodies in the view),
 * the four planes of the screw with the link that opens the reflections scene at them (step 3), the
 * table of what each blend keeps (step 6) and a collapsed "How this is computed". Only the current
 * step's parts are shown.
 *
 * Rebuilt only when what they show changes (the poses, the twist, the language), never per frame;
 * per frame `setFrame` moves the chart's cursor and writes the t readout when its two decimals change.
 */
import { h, setAttr, setHidden, setText } from '../../kit/dom';
import { fill, fmt, fmtVec } from '../../kit/format';
import type { Lang } from '../../kit/types';
import type { ScrewSnapshot } from './model';
import { BLEND_STEP, MOTION_STEPS, SPEED_STEP } from './params';
import { speedChart, type SpeedChart } from './panel-plot';
import { PANEL } from './strings';

export interface PanelHandlers {
  onPlay(): void;
  onRewind(): void;
}

export interface Panel {
  /** Shows a new state (rebuilding what changed). */
  update(snap: ScrewSnapshot, playing: boolean): void;
  /** The frame on screen: the t readout and the chart's cursor. Allocation-free. */
  setFrame(t: number): void;
  /** The speed figure, to show in the view's region or put back. */
  readonly speedFigure: HTMLElement;
  restoreSpeed(): void;
  dispose(): void;
}

/** t as the readout writes it, t = 0.00 … t = 1.00: made once, so the frame loop builds no string. */
const T_TEXT: readonly string[] = Array.from(
  { length: 101 },
  (_, k) => `t = ${fmt(k / 100, 2, { trim: false })}`,
);

/** The planes and the link to the reflections scene. */
function planesPart(): { element: HTMLElement; update(snap: ScrewSnapshot): void } {
  const caption = h('h3', { class: 'screw-part-title' });
  const list = h('ol', { class: 'screw-planes' });
  const link = h('a', { class: 'screw-reflections-link' });
  const note = h('p', { class: 'screw-note' });
  let key = '';
  return {
    element: h('section', { class: 'screw-part screw-planes-part' }, caption, list, link, note),
    update(snap) {
      const { lang } = snap;
      const r = snap.model.poses.reflections;
      const next = `${snap.model.path.key}|${lang}`;
      if (next === key) return;
      key = next;
      setText(caption, PANEL.planesTitle[lang]);
      list.replaceChildren(
        ...r.planes.map((pl, i) =>
          h(
            'li',
            {},
            fill(PANEL.plane[lang], {
              i: i + 1,
              n: fmtVec(pl.normal, 3, { trim: false }),
              d: fmt(pl.offset, 3, { trim: false }),
            }),
          ),
        ),
      );
      setText(link, PANEL.openReflections[lang]);
      setHidden(link, r.query === null);
      setAttr(link, 'href', r.query === null ? null : `${r.query}&lang=${lang}`);
      const why =
        r.planes.length === 0 ? PANEL.noPlanes[lang] : r.query === null ? PANEL.farPlanes[lang] : '';
      setText(note, why);
      setHidden(note, why === '');
    },
  };
}

/** The table of what LBS and DQS keep of the bar. */
function blendPart(): { element: HTMLElement; update(snap: ScrewSnapshot): void } {
  const caption = h('caption');
  const head = [h('th', { scope: 'col' }), h('th', { scope: 'col' }), h('th', { scope: 'col' })];
  const rows = (['jointArea', 'minArea', 'volume'] as const).map((k) => ({
    k,
    th: h('th', { scope: 'row' }),
    lbs: h('td', { 'data-blend': 'lbs', 'data-measure': k }),
    dqs: h('td', { 'data-blend': 'dqs', 'data-measure': k }),
  }));
  const title = h('h3', { class: 'screw-part-title' });
  const table = h(
    'table',
    { class: 'screw-blend-table' },
    caption,
    h('thead', {}, h('tr', {}, ...head)),
    h('tbody', {}, ...rows.map((r) => h('tr', {}, r.th, r.lbs, r.dqs))),
  );
  const pct = (x: number): string => `${fmt(100 * x, 1, { trim: false })} %`;
  return {
    element: h('section', { class: 'screw-part screw-blend-part' }, title, table),
    update(snap) {
      const { lang } = snap;
      const b = snap.model.blend;
      setText(title, PANEL.blendTitle[lang]);
      setText(caption, fill(PANEL.blendCaption[lang], { twist: fmt(b.twistDeg, 0) }));
      setText(head[0], PANEL.blendWhat[lang]);
      setText(head[1], PANEL.lbs[lang]);
      setText(head[2], PANEL.dqs[lang]);
      for (const r of rows) {
        setText(r.th, PANEL[r.k][lang]);
        setText(r.lbs, pct(b.lbs[r.k]));
        setText(r.dqs, pct(b.dqs[r.k]));
      }
    },
  };
}

export function createPanel(host: HTMLElement, handlers: PanelHandlers): Panel {
  const playBtn = h('button', { type: 'button', class: 'screw-play' });
  const rewindBtn = h('button', { type: 'button', class: 'screw-rewind' });
  const tOut = h('output', { class: 'screw-t', 'aria-live': 'off' });
  playBtn.addEventListener('click', handlers.onPlay);
  rewindBtn.addEventListener('click', handlers.onRewind);
  const transport = h('div', { class: 'screw-transport' }, playBtn, rewindBtn, tOut);
  const speedCaption = h('figcaption');
  const speedSlot = h('div', { class: 'screw-fig-body' });
  const speedFigure = h('figure', { class: 'screw-fig screw-speed' }, speedCaption, speedSlot);
  const speedPlace = h('div', { class: 'screw-place' }, speedFigure);
  const planes = planesPart();
  const blend = blendPart();
  const howSummary = h('summary');
  const howList = h('ul');
  const how = h('details', { class: 'screw-how' }, howSummary, howList);
  const root = h(
    'section',
    { class: 'screw-panel', 'data-scene': 'screw' },
    transport,
    speedPlace,
    planes.element,
    blend.element,
    how,
  );
  host.append(root);

  let chart: SpeedChart | null = null;
  let chartKey = '';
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
    speedFigure,
    update(snap, playing) {
      const { lang, step, model: m } = snap;
      setPlaying(playing, lang);
      if (lang !== lastLang) {
        lastLang = lang;
        rewindBtn.textContent = PANEL.toStart[lang];
        speedCaption.textContent = PANEL.speedTitle[lang];
        howSummary.textContent = PANEL.howTitle[lang];
        howList.replaceChildren(...PANEL.how.map((t) => h('li', {}, t[lang])));
      }
      const key = `${m.path.key}|${lang}`;
      if (key !== chartKey) {
        chartKey = key;
        chart = speedChart(m.path, lang);
        speedSlot.replaceChildren(chart.element);
        tIndex = -1;
      }
      setHidden(transport, !MOTION_STEPS.includes(step));
      setHidden(speedPlace, step !== SPEED_STEP);
      setHidden(planes.element, step !== 3);
      setHidden(blend.element, step !== BLEND_STEP);
      if (step === 3) planes.update(snap);
      if (step === BLEND_STEP) blend.update(snap);
    },
    setFrame(t) {
      const k = Math.round(t * 100);
      if (k !== tIndex) {
        tIndex = k;
        tOut.textContent = T_TEXT[k];
      }
      chart?.setT(t);
    },
    restoreSpeed() {
      if (speedFigure.parentElement !== speedPlace) speedPlace.append(speedFigure);
    },
    dispose() {
      playBtn.removeEventListener('click', handlers.onPlay);
      rewindBtn.removeEventListener('click', handlers.onRewind);
      root.remove();
    },
  };
}
