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
import {
  AEROSPACE_WORD,
  ANGLE_SYMBOLS,
  AXIS_NAMES,
  DEG,
  LECTURE_WORD,
  lockExpression,
  type GimbalModel,
} from './model';
import { createRatePlot } from './plot';
import { APOLLO, AXES_KIND, LIBS, PANEL as P, RING_NAMES } from './strings';

export interface NudgeReport {
  axis: 0 | 1 | 2;
  deltaDeg: number;
  /** Change of each Euler angle along the tracked path, degrees. */
  jumpsDeg: [number, number, number];
  /** |q1 − q0| with q1 on q0's side. */
  dq: number;
  /** Largest ratio of a ring's angular speed to the body's during the move. */
  maxSpeedRatio: number;
}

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
  const status = h(
    'div',
    { class: 'gimbal-status', 'data-testid': 'gimbal-status' },
    statusBig,
    statusDof,
    statusMid,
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
  const plotNote = h('p', { class: 'gimbal-note' });

  // Notes.
  const libsSummary = h('summary');
  const libsBody = LIBS.map(() => h('p'));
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
    h('details', { class: 'gimbal-note' }, apolloSummary, ...apolloBody),
  );
  host.appendChild(root);

  let plotAxis: 0 | 1 | 2 = 0;
  let last: { m: GimbalModel; view: PanelView } | null = null;
  let nudge: NudgeReport | null = null;

  function renderNudge(lang: Lang): void {
    if (!nudge) {
      nudgeOut.textContent = tr(P.nudgeIdle, lang);
      return;
    }
    const jumps = nudge.jumpsDeg.map((d, k) => `Δ${ANGLE_SYMBOLS[k]} = ${fmt(d, 1)}°`).join(', ');
    nudgeOut.textContent = fill(tr(P.nudgeDone, lang), {
      delta: fmt(nudge.deltaDeg, 0),
      axis: AXIS_NAMES[nudge.axis],
      jumps,
      ratio: fmt(nudge.maxSpeedRatio, 1),
      dq: fmt(nudge.dq, 4),
    });
  }

  function update(m: GimbalModel, view: PanelView): void {
    last = { m, view };
    const { lang, busy } = view;
    root.setAttribute('data-projector', view.projector ? '1' : '0');
    status.setAttribute('data-state', m.gimbalLock ? 'lock' : m.nearLock ? 'near' : 'ok');
    status.setAttribute('data-lock', m.gimbalLock ? 'true' : 'false');
    // det J = ε cos φ (Tait–Bryan, ε the sign of the order's permutation) or ±sin φ (proper Euler).
    const negative = m.seq.proper ? m.seq.intrinsic : (m.seq.intrinsic ? m.seq.parity : -m.seq.parity) < 0;
    const detName = `${negative ? '−' : ''}${m.seq.proper ? 'sin' : 'cos'} ${ANGLE_SYMBOLS[1]}`;
    if (m.gimbalLock) {
      statusBig.textContent = tr(P.lockBig, lang);
      statusDof.textContent = fill(tr(P.lockDof, lang), {
        expr: lockExpression(m, m.lock),
        value: fmt(m.lock.combinationRad / DEG, 1),
      });
    } else {
      statusBig.textContent = tr(P.freeBig, lang);
      statusDof.textContent = fill(tr(P.freeDof, lang), { detName, det: fmt(m.determinant, 3) });
    }
    statusMid.textContent = fill(tr(P.middle, lang), {
      sym: ANGLE_SYMBOLS[1],
      deg: fmt(m.anglesDeg[1], 1),
      dist: fmt(m.lockDistanceDeg, 1),
      lock: fmt(m.lockAngleDeg, 0),
      near: m.nearLock && !m.gimbalLock ? tr(P.approaching, lang) : '',
    });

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
    renderNudge(lang);

    plot.update(m, plotAxis, lang, view.projector);
    plotNote.textContent = tr(P.plotNote, lang);

    libsSummary.textContent = tr(P.libsSummary, lang);
    libsBody.forEach((p, k) => (p.textContent = tr(LIBS[k], lang)));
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
