/**
 * The algebra scene's derivation: the lecture's introduction, 1.1 and 1.2, corrected where
 * docs/lecture-notes.md says so, with live numbers from the model. TeX comes only from templates and
 * formatted numbers (src/kit/tex.ts); prose is in strings.ts. The colours of x, y and x×y are the
 * arrows' in the view. Naming, the same in every step: p = (p₀, x), q = (q₀, y). One function per
 * presenter step builds its lines.
 */
import { fill, fmt } from '../../kit/format';
import {
  colored,
  degTex,
  gathered,
  matTex,
  num,
  quatIjkTex,
  quatTex,
  sinTex,
  textTex,
  vecTex,
} from '../../kit/tex';
import type { DerivationLine, Text } from '../../kit/types';
import { unitName, type AlgebraSnapshot } from './model';
import { DERIVATION, DERIVATION_TEX } from './strings';
import { D_SYMBOLIC, L_SYMBOLIC, R_SYMBOLIC, symbolicBlockTex, symbolicTex } from './derivation-symbolic';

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

/** Step 1: the definition, the Hamilton product, and p, q, pq with the current numbers. */
function definitionLines({ model: m }: AlgebraSnapshot): DerivationLine[] {
  return [
    line(
      DERIVATION.defTitle,
      gathered(
        '\\mathbb{H} = \\{\\, (a_0, (a_1, a_2, a_3)) : a_0, \\dots, a_3 \\in \\mathbb{R} \\,\\}',
        `(a_0, (a_1, a_2, a_3)) = a_0 + a_1 ${I} + a_2 ${J} + a_3 ${K}`,
      ),
      { note: DERIVATION.defNote },
    ),
    line(
      DERIVATION.productTitle,
      `\\begin{aligned} pq &= (p_0, ${X})\\,(q_0, ${Y}) \\\\ &= \\bigl(p_0 q_0 - ${X}\\cdot${Y},\\; p_0 ${Y} + q_0 ${X} + ${XY}\\bigr) \\end{aligned}`,
      { highlight: true, note: DERIVATION.productNote },
    ),
    line(
      DERIVATION.numbersTitle,
      `\\begin{aligned} p &= ${quatIjkTex(m.p)} \\\\ q &= ${quatIjkTex(m.q)} \\\\ pq &= ${quatIjkTex(m.pq)} \\end{aligned}`,
      { note: DERIVATION.numbersNote },
    ),
  ];
}

/** Step 2: ℍ as the real vector space ℝ⁴ and as pairs of complex numbers. */
function vectorSpaceLines({ model: m }: AlgebraSnapshot): DerivationLine[] {
  const [Z, W] = [complexTex(m.pq[0], m.pq[1]), complexTex(m.pq[2], m.pq[3])];
  return [
    line(
      DERIVATION.sumTitle,
      `\\begin{aligned} p + q &= (p_0 + q_0,\\ ${X} + ${Y}) = ${quatTex(m.sum)} \\\\ \\lambda p &= (\\lambda p_0,\\ \\lambda ${X}), \\quad 2p = ${quatTex(m.twoP)} \\end{aligned}`,
      { note: DERIVATION.sumNote },
    ),
    line(
      DERIVATION.c2Title,
      `\\begin{aligned} a_0 + a_1 ${I} + a_2 ${J} + a_3 ${K} &= z + w\\,${J}, \\\\ &\\quad z = a_0 + a_1 ${I},\\ w = a_2 + a_3 ${I} \\\\ (z_1 + w_1 ${J})(z_2 + w_2 ${J}) &= (z_1 z_2 - w_1 \\bar w_2) \\\\ &\\quad + (z_1 w_2 + w_1 \\bar z_2)\\,${J} \\end{aligned}`,
      { highlight: true, note: DERIVATION.c2Note },
    ),
    line(
      DERIVATION.c2NumbersTitle,
      `\\begin{aligned} p &= (${complexTex(m.p[0], m.p[1])}) + (${complexTex(m.p[2], m.p[3])})\\,${J} \\\\ q &= (${complexTex(m.q[0], m.q[1])}) + (${complexTex(m.q[2], m.q[3])})\\,${J} \\\\ pq &= (${Z}) + (${W})\\,${J} \\end{aligned}`,
    ),
  ];
}

/** Step 3: the norm, the conjugate and the polar form of q/|q|. */
function polarLines({ model: m, lang }: AlgebraSnapshot): DerivationLine[] {
  const deg = (m.angleRad * 180) / Math.PI;
  const polarNote: Text =
    m.q[0] < 0
      ? {
          en: `${DERIVATION.polarNote.en} ${fill(DERIVATION.polarCanonical.en, { deg: fmt(360 - deg, 1) })}`,
          es: `${DERIVATION.polarNote.es} ${fill(DERIVATION.polarCanonical.es, { deg: fmt(360 - deg, 1) })}`,
        }
      : DERIVATION.polarNote;
  const sin = sinTex(lang);
  return [
    line(
      DERIVATION.normTitle,
      gathered(
        `|q| = \\sqrt{q_0^2 + |${Y}|^2} = ${num(m.normQ)}`,
        `\\bar q = (q_0, -${Y}) = ${quatTex(m.qBar)}, \\qquad |\\bar q| = |q|`,
      ),
      { note: DERIVATION.normNote },
    ),
    line(
      DERIVATION.polarTitle,
      `\\begin{aligned} \\frac{q}{|q|} &= \\Bigl(\\cos\\tfrac{\\theta}{2},\\ ${sin}\\tfrac{\\theta}{2}\\,\\mathbf{n}\\Bigr) \\\\ &= ${quatTex(m.qUnit)} \\\\ \\theta &= ${degTex(m.angleRad)}, \\qquad \\mathbf{n} = ${colored('axis', vecTex(m.axis))} \\end{aligned}`,
      { highlight: true, note: polarNote },
    ),
  ];
}

/** Step 4: pq ≠ qp, and their difference 2 x×y. */
function commuteLines({ model: m }: AlgebraSnapshot): DerivationLine[] {
  return [
    line(
      DERIVATION.twoProductsTitle,
      `\\begin{aligned} pq &= ${quatMarked(m.pq, m.qp)} \\\\ qp &= ${quatMarked(m.qp, m.pq)} \\end{aligned}`,
      { note: DERIVATION.twoProductsNote },
    ),
    line(
      DERIVATION.diffTitle,
      gathered(`pq - qp = (0,\\ 2\\,${XY}) = ${quatTex(m.diff)}`, `${XY} = ${vecTex(m.cross)}`),
      { highlight: true, note: DERIVATION.diffNote },
    ),
  ];
}

/** Step 5: (1)–(4), the conjugate, the inverse, the multiplicative norm and the group. */
function groupLines({ model: m }: AlgebraSnapshot): DerivationLine[] {
  const q = m.q;
  return [
    line(
      DERIVATION.conjTitle,
      gathered(
        `q\\bar q = ${quatTex(m.qqBar)} = \\bar q q = (|q|^2, \\mathbf{0})`,
        `|q|^2 = ${num(m.normQ * m.normQ)}`,
      ),
    ),
    line(DERIVATION.inverseTitle, `q^{-1} = \\frac{\\bar q}{|q|^2} = ${quatTex(m.qInv)}`, {
      note: DERIVATION.inverseNote,
    }),
    line(
      DERIVATION.multTitle,
      gathered(
        '|pq|^2 = pq\\,\\overline{pq} = p\\,q\\,\\bar q\\,\\bar p = p\\,|q|^2\\,\\bar p = |p|^2\\,|q|^2',
        `\\overline{pq} = \\bar q\\,\\bar p = ${quatTex(m.qBarpBar)}`,
        `|pq| = ${num(m.normPQ)} = |p|\\,|q| = ${num(m.normP)} \\cdot ${num(m.normQ)}`,
      ),
      { highlight: true, note: DERIVATION.multNote },
    ),
    line(
      DERIVATION.groupTitle,
      gathered(
        `q = z + w\\,${J} \\;\\longmapsto\\; \\begin{pmatrix} z & w \\\\ -\\bar w & \\bar z \\end{pmatrix}`,
        `= \\begin{pmatrix} ${complexTex(q[0], q[1])} & ${complexTex(q[2], q[3])} \\\\ ${complexTex(-q[2], q[3])} & ${complexTex(q[0], -q[1])} \\end{pmatrix}`,
        '\\det = |z|^2 + |w|^2 = |q|^2, \\qquad \\mathbb{S}^3 \\cong SU(2)',
      ),
      { note: DERIVATION.groupNote },
    ),
  ];
}

/** Step 6: (5) squares and (6) the product of two pure quaternions. */
function pureLines({ model: m, lang }: AlgebraSnapshot): DerivationLine[] {
  return [
    line(
      DERIVATION.squaresTitle,
      gathered(
        `q^2 = (q_0^2 - |${Y}|^2,\\ 2q_0${Y}) = ${quatTex(m.qSq)}`,
        `q\\ ${textTex(DERIVATION_TEX.pure, lang)} \\iff q^2 = -c^2,\\ c \\in \\mathbb{R}`,
      ),
      { note: DERIVATION.squaresNote, erratum: DERIVATION.squaresErratum },
    ),
    line(
      DERIVATION.pureTitle,
      `\\begin{aligned} (0, ${X})(0, ${Y}) &= (-${X}\\cdot${Y},\\ ${XY}) \\\\ &= ${quatTex(m.xy)} \\\\ (0, ${Y})(0, ${X}) &= (-${X}\\cdot${Y},\\ -${XY}) \\\\ &= ${quatTex(m.yx)} \\end{aligned}`,
      { highlight: true, note: filled(DERIVATION.pureNote, { dot: fmt(-m.dotXY) }) },
    ),
    line(
      DERIVATION.mechanicsTitle,
      gathered(
        '(0, \\mathbf{r})\\,(0, \\mathbf{F}) = (-\\mathbf{r}\\cdot\\mathbf{F},\\ \\mathbf{M})',
        '(0, \\mathbf{F})\\,(0, \\mathbf{d}) = (-W,\\ \\mathbf{F}\\times\\mathbf{d})',
        '\\mathbf{M} = \\mathbf{r}\\times\\mathbf{F}, \\qquad W = \\mathbf{F}\\cdot\\mathbf{d}',
      ),
      { note: DERIVATION.mechanicsNote },
    ),
  ];
}

/** Step 7: (7) Hamilton's rule and the pair picked in the table. */
function unitLines({ model: m }: AlgebraSnapshot): DerivationLine[] {
  return [
    line(
      DERIVATION.ruleTitle,
      gathered(
        `${I}^2 = ${J}^2 = ${K}^2 = ${I}${J}${K} = -1`,
        `${I}${J} = ${K},\\quad ${J}${K} = ${I},\\quad ${K}${I} = ${J}`,
        `${J}${I} = -${K},\\quad ${K}${J} = -${I},\\quad ${I}${K} = -${J}`,
      ),
    ),
    line(
      DERIVATION.pairTitle,
      `${unitTex(m.u1)}\\,${unitTex(m.u2)} = ${signedUnitTex(unitName(m.unitProduct))}`,
      {
        highlight: true,
        note: DERIVATION.pairNote,
      },
    ),
  ];
}

/** Step 8: (8)–(9) the matrices of left and right multiplication by q. */
function multiplicationLines({ model: m }: AlgebraSnapshot): DerivationLine[] {
  return [
    line(
      DERIVATION.leftTitle,
      `\\begin{aligned} L_q &= ${symbolicTex(L_SYMBOLIC)} \\\\ &= ${matTex(m.Lq, 4, 4)} \\\\ L_q\\,p &= L_q ${col4(m.p)} = ${col4(m.qp)} = qp \\\\ L_q^{\\mathsf T} L_q &= |q|^2 I \\end{aligned}`,
      { highlight: true, note: DERIVATION.leftNote },
    ),
    line(
      DERIVATION.rightTitle,
      `\\begin{aligned} D_q &= ${symbolicTex(D_SYMBOLIC)} \\\\ &= ${matTex(m.Dq, 4, 4)} \\\\ D_q\\,p &= D_q ${col4(m.p)} = ${col4(m.pq)} = pq \\end{aligned}`,
      { note: DERIVATION.rightNote },
    ),
  ];
}

/** Step 9: (10) the matrix of r ↦ q r q⁻¹ and the observations (a)–(d). */
function rotationLines({ model: m }: AlgebraSnapshot): DerivationLine[] {
  const deg = (m.angleRad * 180) / Math.PI;
  return [
    line(
      DERIVATION.rotTitle,
      gathered(
        `R_q = \\begin{pmatrix} 1 & 0 \\\\ 0 & \\hat A \\end{pmatrix} = L_q D_{q^{-1}}, \\qquad \\hat A = \\frac{1}{|q|^2}\\,\\times`,
        symbolicBlockTex(R_SYMBOLIC),
        `R_q = ${matTex(m.Rq, 4, 4)}`,
      ),
      { highlight: true, note: DERIVATION.rotNote, erratum: DERIVATION.rotErratum },
    ),
    line(
      DERIVATION.pureStayTitle,
      gathered(
        '\\operatorname{Re}(q\\,r\\,q^{-1}) = \\operatorname{Re}(r)',
        `R_q(0, ${X}) = (0,\\ ${vecTex(m.Rx)})`,
      ),
      { note: DERIVATION.pureStayNote, erratum: DERIVATION.pureStayErratum },
    ),
    line(
      DERIVATION.quotientTitle,
      gathered(
        'R_{\\lambda q} = R_q \\quad (\\lambda \\in \\mathbb{R},\\ \\lambda \\ne 0)',
        '(\\mathbb{H}\\setminus\\{0\\})/\\mathbb{R}^* = \\mathbb{R}P^3 \\cong \\mathbb{S}^3/\\{\\pm 1\\}',
        '[q] \\longmapsto R_q :\\ \\mathbb{R}P^3 \\hookrightarrow SO(3)',
      ),
      { note: DERIVATION.quotientNote },
    ),
    line(
      DERIVATION.blockTitle,
      gathered(
        `\\hat A = ${matTex(m.Ahat, 3, 3)}`,
        `\\hat A^{\\mathsf T}\\hat A = I, \\qquad \\det \\hat A = ${num(m.detA)}`,
      ),
      { note: filled(DERIVATION.blockNote, { deg: fmt(deg, 1) }), erratum: DERIVATION.blockErratum },
    ),
    line(
      DERIVATION.kindsTitle,
      gathered(
        '\\underbrace{\\begin{pmatrix} 1 & 0 \\\\ 0 & \\hat A \\end{pmatrix}}_{R_q :\\, \\mathbb{H} \\to \\mathbb{H}} \\begin{pmatrix} r_0 \\\\ \\mathbf{r} \\end{pmatrix} = \\begin{pmatrix} r_0 \\\\ \\hat A\\,\\mathbf{r} \\end{pmatrix}',
        '\\underbrace{\\begin{pmatrix} 1 & 0 \\\\ \\mathbf{v} & \\hat A \\end{pmatrix}}_{T :\\, \\mathbb{R}^3 \\to \\mathbb{R}^3} \\begin{pmatrix} 1 \\\\ \\mathbf{P} \\end{pmatrix} = \\begin{pmatrix} 1 \\\\ \\hat A\\,\\mathbf{P} + \\mathbf{v} \\end{pmatrix}',
      ),
      { note: DERIVATION.kindsNote },
    ),
  ];
}

/** Each presenter step's lines, in the order of the steps (params.ts). */
const STEP_LINES: readonly ((snap: AlgebraSnapshot) => DerivationLine[])[] = [
  definitionLines,
  vectorSpaceLines,
  polarLines,
  commuteLines,
  groupLines,
  pureLines,
  unitLines,
  multiplicationLines,
  rotationLines,
];

export function derivation(snap: AlgebraSnapshot): DerivationLine[] {
  const build = STEP_LINES[snap.step - 1] ?? STEP_LINES[STEP_LINES.length - 1];
  return build(snap);
}
