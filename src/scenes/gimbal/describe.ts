/**
 * The gimbal scene's words, pure (no DOM): the screen-reader sentence (the shell says it after each
 * change) and the plain readouts the panel shows (lock indicator, lost axis, what the rate plot
 * says, the last small rotation), so that tests can read them without a page.
 */
import { fill, fmt, fmtVec } from '../../kit/format';
import { tr, type Lang, type Snapshot } from '../../kit/types';
import { ANGLE_SYMBOLS, AXIS_NAMES, DEG, lockExpression, type GimbalModel } from './model';
import type { Params } from './params';
import { DESCRIBE as S, PANEL as P, PANEL_PLOT } from './strings';

/** What the last "Turn 10°" did. */
export interface NudgeReport {
  axis: 0 | 1 | 2;
  deltaDeg: number;
  /** Change of each Euler angle along the tracked path, degrees. */
  jumpsDeg: [number, number, number];
  /** |q1 − q0| in ℝ⁴, with q1 on q0's side. */
  dq: number;
  /** Largest ratio of a ring's angular speed to the body's during the move. */
  maxSpeedRatio: number;
}

const vec = (v: ArrayLike<number>): string => fmtVec(v, 2);

/** The outer axis's letter and the outer angle's symbol. */
function outerOf(m: GimbalModel): { outer: string; outerSym: string } {
  return { outer: AXIS_NAMES[m.seq.outer.axis], outerSym: ANGLE_SYMBOLS[m.seq.outer.angleIndex] };
}

export function describe(snap: Snapshot<Params, GimbalModel>): string {
  const m = snap.model;
  const lang = snap.lang;
  const angles = [0, 1, 2]
    .map((k) =>
      fill(tr(S.angle, lang), {
        sym: ANGLE_SYMBOLS[k],
        deg: fmt(m.anglesDeg[k], 1),
        axis: AXIS_NAMES[m.seq.axes[k]],
      }),
    )
    .join(', ');
  const kind = tr(m.seq.intrinsic ? S.movingAxes : S.fixedAxes, lang);
  const head = fill(tr(S.head, lang), { order: m.order, kind, angles });
  if (m.gimbalLock)
    return fill(tr(S.lock, lang), {
      head,
      expr: lockExpression(m, m.lock),
      value: fmt(m.lock.combinationRad / DEG, 1),
      lost: vec(m.lostAxis),
      ...outerOf(m),
    });
  const near = m.nearLock ? fill(tr(S.near, lang), { dist: fmt(m.lockDistanceDeg, 1) }) : '';
  return fill(tr(S.free, lang), { head, det: fmt(m.determinant, 3), near });
}

/** det J's closed form as plain text: ±cos φ (Tait–Bryan) or ±sin φ (proper Euler); "sen" in Spanish. */
export function detName(m: GimbalModel, lang: Lang): string {
  const negative = m.seq.proper ? m.seq.intrinsic : (m.seq.intrinsic ? m.seq.parity : -m.seq.parity) < 0;
  const fn = m.seq.proper ? tr(S.sine, lang) : 'cos';
  return `${negative ? '−' : ''}${fn} ${ANGLE_SYMBOLS[1]}`;
}

/** The lock indicator's lines: the headline, the degrees of freedom, the middle angle, the lost axis. */
export function statusTexts(
  m: GimbalModel,
  lang: Lang,
): { big: string; dof: string; middle: string; lost: string } {
  const middle = fill(tr(P.middle, lang), {
    sym: ANGLE_SYMBOLS[1],
    deg: fmt(m.anglesDeg[1], 1),
    dist: fmt(m.lockDistanceDeg, 1),
    lock: fmt(m.lockAngleDeg, 0),
    near: m.nearLock && !m.gimbalLock ? tr(P.approaching, lang) : '',
  });
  if (m.gimbalLock)
    return {
      big: tr(P.lockBig, lang),
      dof: fill(tr(P.lockDof, lang), {
        expr: lockExpression(m, m.lock),
        value: fmt(m.lock.combinationRad / DEG, 1),
      }),
      middle,
      lost: fill(tr(P.lost, lang), { lost: vec(m.lostAxis), mid: vec(m.middleAxis), ...outerOf(m) }),
    };
  return {
    big: tr(P.freeBig, lang),
    dof: fill(tr(P.freeDof, lang), { detName: detName(m, lang), det: fmt(m.determinant, 3) }),
    middle,
    lost: m.nearLock ? fill(tr(P.nearLost, lang), { lost: vec(m.lostAxis), ...outerOf(m) }) : '',
  };
}

/** The sentence under the "Turn 10°" buttons: nothing done yet, or what the last one did. */
export function nudgeText(m: GimbalModel, report: NudgeReport | null, lang: Lang): string {
  if (!report) return fill(tr(P.nudgeIdle, lang), outerOf(m));
  const jumps = report.jumpsDeg.map((d, k) => `Δ${ANGLE_SYMBOLS[k]} = ${fmt(d, 1)}°`).join(', ');
  return fill(tr(P.nudgeDone, lang), {
    delta: fmt(report.deltaDeg, 0),
    axis: AXIS_NAMES[report.axis],
    jumps,
    ratio: fmt(report.maxSpeedRatio, 1),
    dq: fmt(report.dq, 4),
    arc: fmt(report.deltaDeg / 2, 1),
  });
}

/**
 * What the rate plot shows for a unit rotation rate about `axis`: which rates stay finite at every
 * middle angle, the lock included, and which grow (only those fed by the part along the lost axis).
 */
export function plotVerdict(m: GimbalModel, axis: 0 | 1 | 2, lang: Lang): string {
  const p = m.rateParts[axis];
  const s = m.seq;
  const name = AXIS_NAMES[axis];
  let verdict: string;
  if (p.reachable) {
    const rates: number[] = [0, 0, 0];
    rates[s.outer.angleIndex] = p.outer;
    rates[1] = p.middle;
    const text = rates.map((v, k) => `${ANGLE_SYMBOLS[k]}̇ = ${fmt(v, 2)}`).join(', ');
    verdict = fill(tr(P.plotFree, lang), {
      axis: name,
      rates: text,
      outerNote: axis === s.outer.axis ? tr(P.outerNote, lang) : '',
    });
  } else
    verdict = fill(tr(P.plotLost, lang), {
      axis: name,
      mid: fmt(p.middle, 2),
      o: ANGLE_SYMBOLS[s.outer.angleIndex],
      i: ANGLE_SYMBOLS[s.inner.angleIndex],
      lost: fmt(p.lost, 2),
    });
  return `${tr(P.plotIntro, lang)} ${verdict} ${tr(P.plotQ, lang)}`;
}

/** The plot's accessible description: the rates now, or which are out of reach at the lock. */
export function plotTitle(m: GimbalModel, axis: 0 | 1 | 2, lang: Lang): string {
  const rates = m.rateParts[axis].rates;
  const finite = rates
    .map((v, k) => (v === null ? '' : `${ANGLE_SYMBOLS[k]}̇ = ${fmt(v, 2)}`))
    .filter((x) => x)
    .join(', ');
  const values = rates.every((v) => v !== null)
    ? finite
    : `${finite}; ${fill(tr(PANEL_PLOT.outOfReach, lang), {
        o: ANGLE_SYMBOLS[m.seq.outer.angleIndex],
        i: ANGLE_SYMBOLS[m.seq.inner.angleIndex],
      })}`;
  return fill(tr(PANEL_PLOT.title, lang), {
    axis: AXIS_NAMES[axis],
    sym: ANGLE_SYMBOLS[1],
    deg: fmt(m.anglesDeg[1], 1),
    values,
  });
}
