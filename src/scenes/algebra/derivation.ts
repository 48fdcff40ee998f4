/**
 * The algebra scene's derivation: the lecture's introduction, 1.1 and 1.2, corrected where
 * docs/lecture-notes.md says so, with live numbers from the model. TeX comes only from templates and
 * formatted numbers (src/kit/tex.ts); prose is in strings.ts. The colours of x, y and x×y are the
 * arrows' in the view. Naming, the same in every step: p = (p₀, x), q = (q₀, y).
 */
import { fill, fmt } from '../../kit/format';
import { colored, degTex, matTex, num, quatIjkTex, quatTex, vecTex } from '../../kit/tex';
import type { DerivationLine, Lang, Text } from '../../kit/types';
import { unitName, type AlgebraSnapshot } from './model';
import { D, TEX_WORDS } from './strings';
import { D_SYMBOLIC, L_SYMBOLIC, R_SYMBOLIC, symbolicTex } from './symbolic';

const I = colored('i', '\\mathbf{i}');
const J = colored('j', '\\mathbf{j}');
const K = colored('k', '\\mathbf{k}');
const X = colored('p', '\\mathbf{x}');
const Y = colored('q', '\\mathbf{y}');
const XY = colored('cross', '\\mathbf{x}\\times\\mathbf{y}');

interface Extra {
  note?: Text;
  erratum?: Text;
  highlight?: boolean;
}

function line(title: Text, tex: string, extra: Extra = {}): DerivationLine {
  return { title, tex, ...extra };
}

/** A Text with its `{slots}` filled in both languages. */
function filled(t: Text, slots: Readonly<Record<string, string | number>>): Text {
  return { en: fill(t.en, slots), es: fill(t.es, slots) };
}

/** A column vector of four numbers. */
function col4(v: ArrayLike<number>): string {
  return matTex(v, 4, 1);
}

/** sin in the language's spelling (sen in Spanish). */
function sinTex(lang: Lang): string {
  return lang === 'es' ? '\\operatorname{sen}' : '\\sin';
}

/** A complex number re + im i (i the quaternion unit, ℂ = span{1, i}). */
function complexTex(re: number, im: number): string {
  const s = num(Math.abs(im));
  return `${num(re)} ${im < 0 && s !== '0' ? '-' : '+'} ${s}\\,${I}`;
}

function unitTex(u: string): string {
  if (u === 'i') return I;
  if (u === 'j') return J;
  if (u === 'k') return K;
  return '1';
}

function signedUnitTex(name: string): string {
  const neg = name.startsWith('−');
  return `${neg ? '-' : ''}${unitTex(neg ? name.slice(1) : name)}`;
}

/** Boxes the components of a that differ from b (the non-commuting part). */
function quatMarked(a: ArrayLike<number>, b: ArrayLike<number>): string {
  const parts: string[] = [];
  for (let c = 0; c < 4; c++) {
    const s = num(a[c]);
    parts.push(Math.abs(a[c] - b[c]) > 1e-12 ? `\\boxed{${colored('cross', s)}}` : s);
  }
  return `\\left(${parts[0]},\\,(${parts[1]},\\,${parts[2]},\\,${parts[3]})\\right)`;
}

export function derivation(snap: AlgebraSnapshot): DerivationLine[] {
  const m = snap.model;
  const deg = (m.angleRad * 180) / Math.PI;
  switch (snap.step) {
    case 1:
      return [
        line(
          D.defTitle,
          `\\begin{gathered} \\mathbb{H} = \\{\\, (a_0, (a_1, a_2, a_3)) : a_0, \\dots, a_3 \\in \\mathbb{R} \\,\\} \\\\ (a_0, (a_1, a_2, a_3)) = a_0 + a_1 ${I} + a_2 ${J} + a_3 ${K} \\end{gathered}`,
          { note: D.defNote },
        ),
        line(
          D.productTitle,
          `pq = (p_0, ${X})\\,(q_0, ${Y}) = \\bigl(p_0 q_0 - ${X}\\cdot${Y},\\; p_0 ${Y} + q_0 ${X} + ${XY}\\bigr)`,
          { highlight: true, note: D.productNote },
        ),
        line(
          D.numbersTitle,
          `\\begin{aligned} p &= ${quatIjkTex(m.p)} \\\\ q &= ${quatIjkTex(m.q)} \\\\ pq &= ${quatIjkTex(m.pq)} \\end{aligned}`,
          { note: D.numbersNote },
        ),
      ];
    case 2: {
      const [Z, W] = [complexTex(m.pq[0], m.pq[1]), complexTex(m.pq[2], m.pq[3])];
      return [
        line(
          D.sumTitle,
          `\\begin{aligned} p + q &= (p_0 + q_0,\\ ${X} + ${Y}) = ${quatTex(m.sum)} \\\\ \\lambda p &= (\\lambda p_0,\\ \\lambda ${X}), \\quad 2p = ${quatTex(m.twoP)} \\end{aligned}`,
          { note: D.sumNote },
        ),
        line(
          D.c2Title,
          `\\begin{aligned} a_0 + a_1 ${I} + a_2 ${J} + a_3 ${K} &= z + w\\,${J}, \\\\ &\\quad z = a_0 + a_1 ${I},\\ w = a_2 + a_3 ${I} \\\\ (z_1 + w_1 ${J})(z_2 + w_2 ${J}) &= (z_1 z_2 - w_1 \\bar w_2) \\\\ &\\quad + (z_1 w_2 + w_1 \\bar z_2)\\,${J} \\end{aligned}`,
          { highlight: true, note: D.c2Note },
        ),
        line(
          D.c2NumbersTitle,
          `\\begin{aligned} p &= (${complexTex(m.p[0], m.p[1])}) + (${complexTex(m.p[2], m.p[3])})\\,${J} \\\\ q &= (${complexTex(m.q[0], m.q[1])}) + (${complexTex(m.q[2], m.q[3])})\\,${J} \\\\ pq &= (${Z}) + (${W})\\,${J} \\end{aligned}`,
        ),
      ];
    }
    case 3: {
      const canonical = m.q[0] < 0;
      const polarNote: Text = canonical
        ? {
            en: `${D.polarNote.en} ${fill(D.polarCanonical.en, { deg: fmt(360 - deg, 1) })}`,
            es: `${D.polarNote.es} ${fill(D.polarCanonical.es, { deg: fmt(360 - deg, 1) })}`,
          }
        : D.polarNote;
      const sin = sinTex(snap.lang);
      return [
        line(
          D.normTitle,
          `\\begin{gathered} |q| = \\sqrt{q_0^2 + |${Y}|^2} = ${num(m.normQ)} \\\\ \\bar q = (q_0, -${Y}) = ${quatTex(m.qBar)}, \\qquad |\\bar q| = |q| \\end{gathered}`,
          { note: D.normNote },
        ),
        line(
          D.polarTitle,
          `\\begin{gathered} \\frac{q}{|q|} = ${quatTex(m.qUnit)} = \\Bigl(\\cos\\tfrac{\\theta}{2},\\ ${sin}\\tfrac{\\theta}{2}\\,\\mathbf{n}\\Bigr) \\\\ \\theta = ${degTex(m.angleRad)}, \\qquad \\mathbf{n} = ${colored('axis', vecTex(m.axis))} \\end{gathered}`,
          { highlight: true, note: polarNote },
        ),
      ];
    }
    case 4:
      return [
        line(
          D.twoProductsTitle,
          `\\begin{aligned} pq &= ${quatMarked(m.pq, m.qp)} \\\\ qp &= ${quatMarked(m.qp, m.pq)} \\end{aligned}`,
          { note: D.twoProductsNote },
        ),
        line(
          D.diffTitle,
          `\\begin{gathered} pq - qp = (0,\\ 2\\,${XY}) = ${quatTex(m.diff)} \\\\ ${XY} = ${vecTex(m.cross)} \\end{gathered}`,
          { highlight: true, note: D.diffNote },
        ),
      ];
    case 5: {
      const q = m.q;
      return [
        line(
          D.conjTitle,
          `\\begin{gathered} q\\bar q = ${quatTex(m.qqBar)} = \\bar q q = (|q|^2, \\mathbf{0}) \\\\ |q|^2 = ${num(m.normQ * m.normQ)} \\end{gathered}`,
        ),
        line(D.inverseTitle, `q^{-1} = \\frac{\\bar q}{|q|^2} = ${quatTex(m.qInv)}`, { note: D.inverseNote }),
        line(
          D.multTitle,
          `\\begin{gathered} |pq| = ${num(m.normPQ)} = |p|\\,|q| = ${num(m.normP)} \\cdot ${num(m.normQ)} \\\\ \\overline{pq} = \\bar q\\,\\bar p = ${quatTex(m.qBarpBar)} \\end{gathered}`,
          { highlight: true, note: D.multNote },
        ),
        line(
          D.groupTitle,
          `\\begin{gathered} q = z + w\\,${J} \\;\\longmapsto\\; \\begin{pmatrix} z & w \\\\ -\\bar w & \\bar z \\end{pmatrix} = \\begin{pmatrix} ${complexTex(q[0], q[1])} & ${complexTex(q[2], q[3])} \\\\ ${complexTex(-q[2], q[3])} & ${complexTex(q[0], -q[1])} \\end{pmatrix} \\\\ \\det = |z|^2 + |w|^2 = |q|^2, \\qquad \\mathbb{S}^3 \\cong SU(2) \\end{gathered}`,
          { note: D.groupNote },
        ),
      ];
    }
    case 6:
      return [
        line(
          D.squaresTitle,
          `\\begin{gathered} q^2 = (q_0^2 - |${Y}|^2,\\ 2q_0${Y}) = ${quatTex(m.qSq)} \\\\ q \\text{ ${TEX_WORDS.pure[snap.lang]}} \\iff q^2 = -c^2,\\ c \\in \\mathbb{R} \\end{gathered}`,
          { note: D.squaresNote, erratum: D.squaresErratum },
        ),
        line(
          D.pureTitle,
          `\\begin{aligned} (0, ${X})(0, ${Y}) &= (-${X}\\cdot${Y},\\ ${XY}) = ${quatTex(m.xy)} \\\\ (0, ${Y})(0, ${X}) &= (-${X}\\cdot${Y},\\ -${XY}) = ${quatTex(m.yx)} \\end{aligned}`,
          { highlight: true, note: filled(D.pureNote, { dot: fmt(-m.dotXY) }) },
        ),
      ];
    case 7:
      return [
        line(
          D.ruleTitle,
          `\\begin{gathered} ${I}^2 = ${J}^2 = ${K}^2 = ${I}${J}${K} = -1 \\\\ ${I}${J} = ${K},\\quad ${J}${K} = ${I},\\quad ${K}${I} = ${J} \\\\ ${J}${I} = -${K},\\quad ${K}${J} = -${I},\\quad ${I}${K} = -${J} \\end{gathered}`,
        ),
        line(D.pairTitle, `${unitTex(m.u1)}\\,${unitTex(m.u2)} = ${signedUnitTex(unitName(m.unitProduct))}`, {
          highlight: true,
          note: D.pairNote,
        }),
      ];
    case 8:
      return [
        line(
          D.leftTitle,
          `\\begin{aligned} L_q &= ${symbolicTex(L_SYMBOLIC)} \\\\ &= ${matTex(m.Lq, 4, 4)} \\\\ L_q\\,p &= L_q ${col4(m.p)} = ${col4(m.qp)} = qp \\\\ L_q^{\\mathsf T} L_q &= |q|^2 I \\end{aligned}`,
          { highlight: true, note: D.leftNote },
        ),
        line(
          D.rightTitle,
          `\\begin{aligned} D_q &= ${symbolicTex(D_SYMBOLIC)} \\\\ &= ${matTex(m.Dq, 4, 4)} \\\\ D_q\\,p &= D_q ${col4(m.p)} = ${col4(m.pq)} = pq \\end{aligned}`,
          { note: D.rightNote },
        ),
      ];
    default:
      return [
        line(
          D.rotTitle,
          `\\begin{gathered} R_q = \\frac{1}{|q|^2} ${symbolicTex(R_SYMBOLIC)} \\\\ = ${matTex(m.Rq, 4, 4)} = L_q D_{q^{-1}} \\end{gathered}`,
          { highlight: true, note: D.rotNote, erratum: D.rotErratum },
        ),
        line(
          D.pureStayTitle,
          `\\begin{gathered} \\operatorname{Re}(q\\,r\\,q^{-1}) = \\operatorname{Re}(r) \\\\ R_q(0, ${X}) = (0,\\ ${vecTex(m.Rx)}) \\end{gathered}`,
          { note: D.pureStayNote, erratum: D.pureStayErratum },
        ),
        line(
          D.blockTitle,
          `\\hat A = ${matTex(m.Ahat, 3, 3)}, \\qquad \\hat A^{\\mathsf T}\\hat A = I, \\quad \\det \\hat A = ${num(m.detA)}`,
          { note: filled(D.blockNote, { deg: fmt(deg, 1) }), erratum: D.blockErratum },
        ),
        line(
          D.kindsTitle,
          `\\underbrace{\\begin{pmatrix} 1 & 0 \\\\ 0 & \\hat A \\end{pmatrix}}_{R_q :\\, \\mathbb{H} \\to \\mathbb{H}} \\begin{pmatrix} r_0 \\\\ \\mathbf{r} \\end{pmatrix} = \\begin{pmatrix} r_0 \\\\ \\hat A\\,\\mathbf{r} \\end{pmatrix} \\qquad \\underbrace{\\begin{pmatrix} 1 & 0 \\\\ \\mathbf{v} & \\hat A \\end{pmatrix}}_{T :\\, \\mathbb{R}^3 \\to \\mathbb{R}^3} \\begin{pmatrix} 1 \\\\ \\mathbf{P} \\end{pmatrix} = \\begin{pmatrix} 1 \\\\ \\hat A\\,\\mathbf{P} + \\mathbf{v} \\end{pmatrix}`,
          { note: D.kindsNote },
        ),
      ];
  }
}
