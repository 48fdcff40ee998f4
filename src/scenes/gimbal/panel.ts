/**
 * The gimbal scene's own panel (DOM only, no three.js): the lock indicator and degrees-of-freedom
 * readout, which angle turns which ring, the buttons (go to the lock, sweep at the lock, small
 * rotations about x, y, z), what the last small rotation did to the angles and to q, the rate plot,
 * and two notes (what libraries return at the lock; Apollo). Built once with `h`, updated in place
 * (textContent only); styles in gimbal.css.
 */
import { h } from '../../app/dom';
import { fill, fmt } from '../../app/format';
import { tr, type Lang } from '../../app/types';
import { nudgeText, plotVerdict, statusTexts, type NudgeReport } from './describe';
import { AEROSPACE_WORD, ANGLE_SYMBOLS, AXIS_NAMES, LECTURE_WORD, type GimbalModel } from './model';
import { createRatePlot } from './plot';
import { APOLLO, AXES_KIND, HOW, LIBS, PANEL as P, RING_NAMES } from './strings';

export type { NudgeReport } from './describe';

export interface PanelHandlers {
  toLock(): void;
  sweep(): void;
  nudge(axis: 0 | 1 | 2): void;
}

export interface PanelView {
  readonly lang: Lang;
  readonly projector: boolean;
  /** An animation is playing: the buttons wait. */
  readonly busy: boolean;
}

export interface GimbalPanel {
  update(m: GimbalModel, view: PanelView): void;
  setNudge(report: NudgeReport | null): void;
  dispose(): void;
}

const HEADS = [P.headAngle, P.headAxis, P.headRing, P.headLecture, P.headAerospace];

export function createGimbalPanel(host: HTMLElement, handlers: PanelHandlers): GimbalPanel {
  // Lock indicator and degrees of freedom.
  const statusBig = h('div', { class: 'big' });
  const statusDof = h('div');
  const statusMid = h('div');
  const statusLost = h('div', { class: 'gimbal-lost', 'data-testid': 'gimbal-lost' });
  const status = h(
    'div',
    { class: 'gimbal-status', 'data-testid': 'gimbal-status' },
    statusBig,
    statusDof,
    statusMid,
    statusLost,
  );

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

  // Which angle turns which ring.
  const tableTitle = h('h3');
  const heads = HEADS.map(() => h('th', { scope: 'col' }));
  const rows = [0, 1, 2].map(() => [0, 1, 2, 3, 4].map(() => h('td')));
  const tableNote = h('p', { class: 'gimbal-note' });
  const table = h(
    'table',
    { class: 'gimbal-table' },
    h('thead', {}, h('tr', {}, ...heads)),
    h('tbody', {}, ...rows.map((cells) => h('tr', {}, ...cells))),
  );
  const tableWrap = h('div', {}, tableTitle, table, tableNote);

  // The plot.
  const plot = createRatePlot();
  const plotNote = h('p', { class: 'gimbal-note', 'data-testid': 'gimbal-plot-note' });

  // Notes.
  const libsSummary = h('summary');
  const libsBody = LIBS.map(() => h('p'));
  const howSummary = h('summary');
  const howBody = HOW.map(() => h('p'));
  const apolloSummary = h('summary');
  const apolloBody = APOLLO.map(() => h('p'));

  const root = h(
    'section',
    { class: 'gimbal-panel' },
    status,
    btnWrap,
    tableWrap,
    plot.element,
    plotNote,
    h('details', { class: 'gimbal-note' }, libsSummary, ...libsBody),
    h('details', { class: 'gimbal-note' }, howSummary, ...howBody),
    h('details', { class: 'gimbal-note' }, apolloSummary, ...apolloBody),
  );
  host.appendChild(root);

  let plotAxis: 0 | 1 | 2 = 0;
  let last: { m: GimbalModel; view: PanelView } | null = null;
  let nudge: NudgeReport | null = null;

  function update(m: GimbalModel, view: PanelView): void {
    last = { m, view };
    const { lang, busy } = view;
    root.setAttribute('data-projector', view.projector ? '1' : '0');
    status.setAttribute('data-state', m.gimbalLock ? 'lock' : m.nearLock ? 'near' : 'ok');
    status.setAttribute('data-lock', m.gimbalLock ? 'true' : 'false');
    const st = statusTexts(m, lang);
    statusBig.textContent = st.big;
    statusDof.textContent = st.dof;
    statusMid.textContent = st.middle;
    statusLost.textContent = st.lost;
    statusLost.hidden = st.lost === '';

    tableTitle.textContent = fill(tr(P.tableTitle, lang), { order: m.order });
    heads.forEach((th, k) => (th.textContent = tr(HEADS[k], lang)));
    const s = m.seq;
    rows.forEach((cells, k) => {
      const axis = s.axes[k];
      const ring = k === s.outer.angleIndex ? 0 : k === 1 ? 1 : 2;
      cells[0].textContent = `${ANGLE_SYMBOLS[k]} = ${fmt(m.anglesDeg[k], 1)}°`;
      cells[1].textContent = `${AXIS_NAMES[axis]} (${'ijk'[axis]})${tr(s.intrinsic ? AXES_KIND.movingShort : AXES_KIND.fixedShort, lang)}`;
      cells[1].className = `gimbal-axis-${AXIS_NAMES[axis]}`;
      cells[2].textContent = tr(RING_NAMES[ring], lang);
      cells[3].textContent = LECTURE_WORD[axis];
      cells[4].textContent = AEROSPACE_WORD[axis];
    });
    tableNote.textContent = tr(P.tableNote, lang);

    btnTitle.textContent = tr(P.tryTitle, lang);
    toLockBtn.textContent = fill(tr(P.toLock, lang), { sym: ANGLE_SYMBOLS[1], lock: fmt(m.lockAngleDeg, 0) });
    toLockBtn.disabled = busy || m.gimbalLock;
    sweepBtn.textContent = fill(tr(P.sweep, lang), {
      o: ANGLE_SYMBOLS[s.outer.angleIndex],
      i: ANGLE_SYMBOLS[s.inner.angleIndex],
    });
    sweepBtn.disabled = busy || !m.gimbalLock;
    sweepBtn.title = tr(P.sweepHelp, lang);
    nudgeBtns.forEach((b, k) => {
      b.textContent = fill(tr(P.nudge, lang), { axis: AXIS_NAMES[k] });
      b.disabled = busy;
      b.setAttribute('aria-pressed', plotAxis === k ? 'true' : 'false');
    });
    nudgeOut.textContent = nudgeText(m, nudge, lang);

    plot.update(m, plotAxis, lang);
    plotNote.textContent = plotVerdict(m, plotAxis, lang);

    libsSummary.textContent = tr(P.libsSummary, lang);
    libsBody.forEach((p, k) => (p.textContent = tr(LIBS[k], lang)));
    howSummary.textContent = tr(P.howSummary, lang);
    howBody.forEach((p, k) => (p.textContent = tr(HOW[k], lang)));
    apolloSummary.textContent = tr(P.apolloSummary, lang);
    apolloBody.forEach((p, k) => (p.textContent = tr(APOLLO[k], lang)));
  }

  return {
    update,
    setNudge(report) {
      nudge = report;
      if (report) plotAxis = report.axis;
      if (last) update(last.m, last.view);
    },
    dispose() {
      root.remove();
    },
  };
}
