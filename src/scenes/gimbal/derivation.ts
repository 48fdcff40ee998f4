/**
 * The gimbal scene's derivation lines: TeX from templates and the model's numbers only (the sentences
 * are in strings.ts). Reads the same model as the view; never the three.js scene.
 */
import { fmt } from '../../kit/format';
import {
  colored,
  degreesTex,
  gathered,
  matTex,
  num,
  quatIjkTex,
  sinTex,
  textTex,
  vecTex,
} from '../../kit/tex';
import type { DerivationLine, Snapshot } from '../../kit/types';
import { fromAxisAngle, rotationMatrix3, type Vec3 } from '../../math';
import { ANGLE_SYMBOLS, ANGLE_TEX, AXIS_NAMES, DEG, lockExpression, type GimbalModel } from './model';
import type { Params } from './params';
import { DERIVATION as D, fillText } from './strings';

const AXIS_TOKEN = ['i', 'j', 'k'] as const;
const UNIT: readonly Vec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/** R_x, R_y or R_z with the axis letter in its colour. */
function rTex(axis: number): string {
  return `R_{${colored(AXIS_TOKEN[axis], AXIS_NAMES[axis])}}`;
}
/** The unit vector e_x, e_y or e_z, the letter in its colour. */
function eTex(axis: number): string {
  return `\\mathbf e_{${colored(AXIS_TOKEN[axis], AXIS_NAMES[axis])}}`;
}
function qTex(axis: number): string {
  return `q_{${colored(AXIS_TOKEN[axis], AXIS_NAMES[axis])}}`;
}

/** The factors of M for this order, left to right (outer, middle, inner), as R(angle) or q(angle). */
function productTex(m: GimbalModel, letter: (axis: number) => string, reversed = false): string {
  const s = m.seq;
  const f = [s.outer, s.middle, s.inner];
  if (reversed) f.reverse();
  return f.map((g) => `${letter(g.axis)}(${ANGLE_TEX[g.angleIndex]})`).join('\\,');
}

export function derivation(snap: Snapshot<Params, GimbalModel>): readonly DerivationLine[] {
  const m = snap.model;
  const step = snap.step;
  const lines: DerivationLine[] = [];
  const kind = m.seq.intrinsic ? D.movingAxes : D.fixedAxes;

  // 1. The three elementary rotations, with the live angles.
  lines.push({
    title: D.elementaryTitle,
    get tex() {
      const elementary = [0, 1, 2].map((k) => {
        const axis = m.seq.axes[k];
        const mat = rotationMatrix3(fromAxisAngle(UNIT[axis], m.anglesRad[k]));
        return `${rTex(axis)}(${ANGLE_TEX[k]} = ${degreesTex(m.anglesDeg[k])}) = ${matTex(mat, 3, 3, 2)}`;
      });
      return gathered(...elementary);
    },
    note: D.elementaryNote,
    erratum: D.elementaryErratum,
    highlight: step === 1,
  });

  // 2. The product in the chosen order.
  lines.push({
    title: {
      en: fillText(D.productTitle, { order: m.order, kind: kind.en }).en,
      es: fillText(D.productTitle, { order: m.order, kind: kind.es }).es,
    },
    get tex() {
      return gathered(`M = ${productTex(m, rTex)}`, `= ${matTex(m.matrix3, 3, 3)}`);
    },
    note: D.productNote,
    highlight: step === 1 || step === 2,
  });

  // 3. Order matters: the same angles with the other kind of axes multiply in reverse.
  lines.push({
    title: D.orderTitle,
    get tex() {
      return gathered(
        `M' = ${productTex(m, rTex, true)} \\;(\\text{${m.ghostOrder}})`,
        `\\angle(M, M') = ${degreesTex(m.ghostAngleRad / DEG)}`,
      );
    },
    note: fillText(D.orderNote, { ghost: m.ghostOrder }),
    highlight: step === 2,
  });

  // 4. The angle rates and the angular velocity: det J.
  const [c0, c1, c2] = [0, 1, 2].map((k) => `\\dot{${ANGLE_TEX[k]}}`);
  const negative = m.seq.proper ? m.seq.intrinsic : (m.seq.intrinsic ? m.seq.parity : -m.seq.parity) < 0;
  const sin = sinTex(snap.lang);
  const detFormula = `${negative ? '-' : ''}${m.seq.proper ? sin : '\\cos'} ${ANGLE_TEX[1]}`;
  lines.push({
    title: D.rateTitle,
    get tex() {
      return gathered(
        `\\omega = J\\,(${c0}, ${c1}, ${c2})^{\\mathsf T}`,
        `\\det J = ${detFormula} = ${num(m.determinant)},\\quad \\operatorname{rank} J = ${m.rank}`,
      );
    },
    note: D.rateNote,
    erratum: D.rateErratum,
    highlight: step === 3,
  });

  // 5. At the lock only one combination survives.
  const o = m.seq.outer;
  const i = m.seq.inner;
  const comb = lockExpression(m, m.lockAtNearest, true);
  const lockDeg = degreesTex(m.lockAngleDeg);
  lines.push({
    title: D.lockTitle,
    get tex() {
      const lock = `${rTex(o.axis)}(${ANGLE_TEX[o.angleIndex]})\\,${rTex(m.seq.middle.axis)}(${lockDeg})\\,${rTex(i.axis)}(${ANGLE_TEX[i.angleIndex]})`;
      const value = m.gimbalLock ? `,\\quad ${comb} = ${degreesTex(m.lock.combinationRad / DEG)}` : '';
      return gathered(
        lock,
        `= ${rTex(o.axis)}(${comb})\\,${rTex(m.seq.middle.axis)}(${lockDeg})${value}`,
        `\\ell = ${eTex(o.axis)} \\times ${rTex(o.axis)}(${ANGLE_TEX[o.angleIndex]})\\,${eTex(m.seq.middle.axis)} = ${vecTex(m.lostAxis, 2)}`,
      );
    },
    note: fillText(D.lockNote, {
      lockDeg: fmt(m.lockAngleDeg, 0),
      expr: lockExpression(m),
      outer: AXIS_NAMES[o.axis],
      outerSym: ANGLE_SYMBOLS[o.angleIndex],
    }),
    highlight: step === 4,
  });

  // 6. The quaternion and its R_q.
  lines.push({
    title: D.quatTitle,
    get tex() {
      return gathered(
        `q = ${productTex(m, qTex)}`,
        `= ${quatIjkTex(m.quaternion)}`,
        `R_q = ${matTex(m.rq, 3, 3)} = M`,
      );
    },
    note: D.quatNote,
    highlight: step === 5,
  });

  // 7. The angles recovered from q.
  const rec = m.recovered.angles;
  const lockWord = m.recovered.gimbalLock ? `\\quad${textTex(D.recoveredLock, snap.lang)}` : '';
  lines.push({
    title: D.recoveredTitle,
    get tex() {
      return `(${ANGLE_TEX.join(',')}) = (${rec.map((a) => degreesTex(a / DEG)).join(',\\,')})${lockWord}`;
    },
    note: m.recovered.gimbalLock
      ? fillText(D.recoveredNoteLock, { expr: lockExpression(m, m.lock) })
      : D.recoveredNote,
    highlight: step === 4 || step === 5,
  });

  // 8. The quaternion has no lock.
  lines.push({
    title: D.neverTitle,
    tex: `\\dot q = \\tfrac12\\,\\omega\\, q,\\qquad |\\dot q| = \\tfrac12\\,|\\omega|`,
    note: D.neverNote,
    highlight: step === 5,
  });
  return lines;
}
