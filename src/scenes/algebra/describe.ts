/**
 * The algebra scene in words: the screen-reader sentence (the shell shows it as the readout and says
 * it after each change). Numbers through src/kit/format.ts; sentences from strings.ts.
 */
import { fill, fmt, fmtQuat, fmtVec } from '../../kit/format';
import { tr } from '../../kit/types';
import { unitName, type AlgebraSnapshot } from './model';
import { DESCRIBE } from './strings';

/** The steps whose figure is the rotation of q/|q| (the polar form and R_q). */
export const ROTATION_STEPS: readonly number[] = [3, 9];
/** The step of the i, j, k table. */
export const UNIT_STEP = 7;

/** The numbers every step shares: p, q, their products and the norm, the same in both languages. */
function numbers(snap: AlgebraSnapshot): string {
  const m = snap.model;
  return `p = ${fmtQuat(m.p)}, q = ${fmtQuat(m.q)}. pq = ${fmtQuat(m.pq)}, qp = ${fmtQuat(m.qp)}; |pq| = ${fmt(m.normPQ)} = |p|·|q|.`;
}

export function describe(snap: AlgebraSnapshot): string {
  const m = snap.model;
  if (snap.step === UNIT_STEP)
    return fill(tr(DESCRIBE.unitPair, snap.lang), { u1: m.u1, u2: m.u2, product: unitName(m.unitProduct) });
  const base = numbers(snap);
  if (!ROTATION_STEPS.includes(snap.step)) return base;
  const turn = fill(tr(DESCRIBE.turns, snap.lang), {
    deg: fmt((m.angleRad * 180) / Math.PI, 1),
    axis: fmtVec(m.axis),
  });
  return `${base} ${turn}`;
}
