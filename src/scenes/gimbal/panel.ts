/**
 * The gimbal scene's own panel (DOM only, no three.js): the lock indicator and degrees-of-freedom
 * readout, which angle turns which ring, the buttons (go to the lock, sweep at the lock, small
 * rotations about x, y, z), what the last small rotation did to the angles and to q, the rate plot,
 * and two notes (what libraries return at the lock; Apollo). Built once with `h`, updated in place
 * (text and attributes, each written only when it changes); styles in gimbal.css.
 */
import { h, setAttr, setDisabled, setHidden, setText, watchInView } from '../../kit/dom';
import { fill, fmt } from '../../kit/format';
import { tr, type Lang } from '../../kit/types';
import { nudgeText, plotVerdict, statusTexts, type NudgeReport } from './describe';
import { ANGLE_SYMBOLS, AXIS_NAMES, type GimbalModel } from './model';
import { createRatePlot } from './panel-plot';
import {
  PANEL as P,
  PANEL_APOLLO as APOLLO,
  PANEL_HOW as HOW,
  PANEL_LIBS as LIBS,
  PANEL_AEROSPACE_WORDS,
  PANEL_LECTURE_WORDS,
  PANEL_RINGS,
} from './strings';

export type { NudgeReport } from './describe';

export interface PanelHandlers {
  toLock(): void;
  sweep(): void;
  nudge(axis: 0 | 1 | 2): void;
}

export interface PanelState {
  readonly lang: Lang;
  readonly projector: boolean;
  /** An animation is playing: the buttons wait. */
  readonly busy: boolean;
  /**
   * An animation's frame (the live tick): a panel out of view waits, and so does the rate plot, until
   * it is scrolled into view or the animation's end shows the stored state.
   */
  readonly live?: boolean;
}

export interface Panel {
  update(m: GimbalModel, view: PanelState): void;
  setNudge(report: NudgeReport | null): void;
  dispose(): void;
}

const HEADS = [P.headAngle, P.headAxis, P.headRing, P.headLecture, P.headAerospace];

/** "Which angle turns which ring": the angle, its axis, its ring, and the rotation's two names. */
function createRingTable() {
  const title = h('h3');
  const heads = HEADS.map(() => h('th', { scope: 'col' }));
  const rows = [0, 1, 2].map(() => [0, 1, 2, 3, 4].map(() => h('td')));
  const note = h('p', { class: 'gimbal-note' });
  const table = h(
    'table',
    { class: 'gimbal-table' },
    h('thead', {}, h('tr', {}, ...heads)),
    h('tbody', {}, ...rows.map((cells) => h('tr', {}, ...cells))),
  );
  return {
    element: h('div', {}, title, table, note),
    writeFixed(lang: Lang): void {
      heads.forEach((th, k) => setText(th, tr(HEADS[k], lang)));
      setText(note, tr(P.tableNote, lang));
    },
    update(m: GimbalModel, lang: Lang): void {
      setText(title, fill(tr(P.tableTitle, lang), { order: m.order }));
      const s = m.seq;
      rows.forEach((cells, k) => {
        const axis = s.axes[k];
        const ring = k === s.outer.angleIndex ? 0 : k === 1 ? 1 : 2;
        setText(cells[0], `${ANGLE_SYMBOLS[k]} = ${fmt(m.anglesDeg[k], 1)}°`);
        setText(
          cells[1],
          `${AXIS_NAMES[axis]} (${'ijk'[axis]})${tr(s.intrinsic ? P.movingShort : P.fixedShort, lang)}`,
        );
        setAttr(cells[1], 'class', `gimbal-axis-${AXIS_NAMES[axis]}`);
        setText(cells[2], tr(PANEL_RINGS[ring], lang));
        setText(cells[3], tr(PANEL_LECTURE_WORDS[axis], lang));
        setText(cells[4], tr(PANEL_AEROSPACE_WORDS[axis], lang));
      });
    },
  };
}

/** The three folded notes: what libraries return at the lock, how this is computed, Apollo. */
function createNotes() {
  const notes = [
    { summary: P.libsSummary, paragraphs: LIBS },
    { summary: P.howSummary, paragraphs: HOW },
    { summary: P.apolloSummary, paragraphs: APOLLO },
  ].map((n) => ({ ...n, head: h('summary'), body: n.paragraphs.map(() => h('p')) }));
  return {
    elements: notes.map((n) => h('details', { class: 'gimbal-note' }, n.head, ...n.body)),
    write(lang: Lang): void {
      for (const n of notes) {
        setText(n.head, tr(n.summary, lang));
        n.body.forEach((p, k) => setText(p, tr(n.paragraphs[k], lang)));
      }
    },
  };
}

/** The lock indicator: the headline, the degrees of freedom, the middle angle, the lost axis. */
function createStatus() {
  const big = h('div', { class: 'big' });
  const dof = h('div');
  const mid = h('div');
  const lost = h('div', { class: 'gimbal-lost', 'data-testid': 'gimbal-lost' });
  const element = h('div', { class: 'gimbal-status', 'data-testid': 'gimbal-status' }, big, dof, mid, lost);
  return {
    element,
    update(m: GimbalModel, lang: Lang): void {
      setAttr(element, 'data-state', m.gimbalLock ? 'lock' : m.nearLock ? 'near' : 'ok');
      setAttr(element, 'data-lock', m.gimbalLock ? 'true' : 'false');
      const st = statusTexts(m, lang);
      setText(big, st.big);
      setText(dof, st.dof);
      setText(mid, st.middle);
      setText(lost, st.lost);
      setHidden(lost, st.lost === '');
    },
  };
}

export function createPanel(host: HTMLElement, handlers: PanelHandlers): Panel {
  const status = createStatus();

  // Buttons.
  const button = (): HTMLButtonElement => h('button', { type: 'button' });
  const toLockBtn = button();
  toLockBtn.addEventListener('click', () => handlers.toLock());
  const sweepBtn = button();
  sweepBtn.addEventListener('click', () => handlers.sweep());
  const nudgeBtns = ([0, 1, 2] as const).map((k) => {
    const b = button();
    b.setAttribute('data-axis', AXIS_NAMES[k]);
    b.addEventListener('click', () => {
      plotAxis = k;
      handlers.nudge(k);
    });
    return b;
  });
  const btnTitle = h('h3');
  const nudgeOut = h('p', { class: 'gimbal-note', 'data-testid': 'gimbal-nudge' });
  const btnWrap = h(
    'div',
    {},
    btnTitle,
    h('div', { class: 'gimbal-buttons' }, toLockBtn, sweepBtn, ...nudgeBtns),
    nudgeOut,
  );

  const table = createRingTable();
  const plot = createRatePlot();
  const plotNote = h('p', { class: 'gimbal-note', 'data-testid': 'gimbal-plot-note' });
  const notes = createNotes();

  const root = h(
    'section',
    { class: 'gimbal-panel' },
    status.element,
    btnWrap,
    table.element,
    plot.element,
    plotNote,
    ...notes.elements,
  );
  host.appendChild(root);

  let plotAxis: 0 | 1 | 2 = 0;
  let last: { m: GimbalModel; view: PanelState } | null = null;

  /** Whether the panel is in view; a live update that waited while it was not. */
  let waited = false;
  const seen = watchInView(root, () => {
    if (waited && last) update(last.m, last.view);
  });
  let nudge: NudgeReport | null = null;

  /** The language the fixed texts (headings, notes) were last written in: they change with it only. */
  let fixedLang: Lang | null = null;

  function writeFixed(lang: Lang): void {
    fixedLang = lang;
    table.writeFixed(lang);
    setText(btnTitle, tr(P.tryTitle, lang));
    sweepBtn.title = tr(P.sweepHelp, lang);
    nudgeBtns.forEach((b, k) => setText(b, fill(tr(P.nudge, lang), { axis: AXIS_NAMES[k] })));
    notes.write(lang);
  }

  // Called at the live rate while the rig moves: every write below is skipped when it would put
  // back what is there (see setText), so only what changed is laid out and repainted again.
  function update(m: GimbalModel, view: PanelState): void {
    last = { m, view };
    waited = view.live === true && !seen.inView;
    if (waited) return;
    const { lang, busy } = view;
    if (lang !== fixedLang) writeFixed(lang);
    setAttr(root, 'data-projector', view.projector ? '1' : '0');
    status.update(m, lang);
    table.update(m, lang);

    const s = m.seq;
    setText(toLockBtn, fill(tr(P.toLock, lang), { sym: ANGLE_SYMBOLS[1], lock: fmt(m.lockAngleDeg, 0) }));
    setDisabled(toLockBtn, busy || m.gimbalLock);
    setText(
      sweepBtn,
      fill(tr(P.sweep, lang), {
        o: ANGLE_SYMBOLS[s.outer.angleIndex],
        i: ANGLE_SYMBOLS[s.inner.angleIndex],
      }),
    );
    setDisabled(sweepBtn, busy || !m.gimbalLock);
    nudgeBtns.forEach((b, k) => {
      setDisabled(b, busy);
      setAttr(b, 'aria-pressed', plotAxis === k ? 'true' : 'false');
    });
    setText(nudgeOut, nudgeText(m, nudge, lang));

    plot.update(m, plotAxis, lang, view.live === true);
    setText(plotNote, plotVerdict(m, plotAxis, lang));
  }

  return {
    update,
    setNudge(report) {
      nudge = report;
      if (report) plotAxis = report.axis;
      if (last) update(last.m, last.view);
    },
    dispose() {
      seen.dispose();
      plot.dispose();
      root.remove();
    },
  };
}
