/**
 * The derivation panel's lines: TeX templates filled with the model's numbers (src/math), never
 * user text; the prose, in both languages, is the catalogue's DERIVATION table (strings.json). Spanish TeX
 * writes "sen" and has no English inside \text{}.
 */
import { degTex, gathered, num, quatTex, sinTex, textTex, vecTex } from '../../kit/tex';
import type { DerivationLine, Lang } from '../../kit/types';
import type { Complex, PlaneCurve, SpaceCurve } from '../../math';
import type { StereoModel, StereoSnapshot } from './model';
import { DERIVATION, DERIVATION_TEX as W } from './strings';

/** Which lines (by key) each presenter step highlights. */
const STEP_HIGHLIGHT: readonly (readonly string[])[] = [
  ['ladder', 's1'],
  ['s2', 'circle'],
  ['c2', 'mobius', 'fixed'],
  ['anyCentre', 'onePole'],
  ['hopf', 'fibre'],
];

/** A line with its key (what the steps highlight by); its `tex` is a getter, built only when read. */
type Keyed = Omit<DerivationLine, 'highlight'> & { readonly key: string; highlight?: boolean };

/** A complex number x + y i. */
export function cTex(z: Complex | null, digits = 3, unit = 'i'): string {
  if (z === null) return '\\infty';
  const re = num(z[0], digits);
  const im = num(Math.abs(z[1]), digits);
  if (im === '0') return re;
  const sign = z[1] < 0 ? '-' : '+';
  return re === '0' ? `${z[1] < 0 ? '-' : ''}${im}\\,${unit}` : `${re} ${sign} ${im}\\,${unit}`;
}

/** The rows that give the image p(C): a circle, or a line (said in words on a row of its own). */
function curveRows(k: PlaneCurve, lang: Lang): string[] {
  if (k.kind === 'circle') return [`p(C):\\quad |\\zeta - (${cTex(k.centre)})| = ${num(k.radius)}`];
  const n: Complex = [-k.direction[1], k.direction[0]];
  const d = k.point[0] * n[0] + k.point[1] * n[1];
  return [
    `p(C):\\quad ${num(n[0])}\\,\\operatorname{Re} \\zeta + ${num(n[1])}\\,\\operatorname{Im} \\zeta = ${num(d)}`,
    `(${textTex(W.aLine, lang)})`,
  ];
}

function spaceCurveTex(k: SpaceCurve, lang: Lang): string {
  if (k.kind === 'circle')
    return `${textTex(W.centre, lang)}\\ ${vecTex(k.centre)},\\ ${textTex(W.radius, lang)}\\ ${num(k.radius)},\\ \\mathbf n = ${vecTex(k.normal)}`;
  return `${textTex(W.lineThrough, lang)}\\ ${vecTex(k.point)}\\ ${textTex(W.along, lang)}\\ ${vecTex(k.direction)}`;
}

/** The projections: the ladder, S¹ → ℝ, S² → ℂ and the images of circles (steps 1 and 2). */
function projectionLines(m: StereoModel, lang: Lang, out: Keyed[]): void {
  const sin = sinTex(lang);

  out.push({
    key: 'ladder',
    title: DERIVATION.ladderTitle,
    get tex() {
      return gathered(
        `S^1 \\to \\mathbb R:\\quad (x_1, x_2) \\mapsto \\dfrac{x_1}{1 - x_2}`,
        `S^2 \\to \\mathbb C:\\quad (x_1, x_2, x_3) \\mapsto \\dfrac{x_1 + i\\,x_2}{1 - x_3}`,
        `S^3 \\to \\mathbb R^3:\\quad (a_0, \\mathbf x) \\mapsto \\dfrac{\\mathbf x}{1 + a_0}`,
      );
    },
    note: DERIVATION.ladderNote,
  });

  const t = m.s1.image;
  out.push({
    key: 's1',
    title: DERIVATION.s1Title,
    get tex() {
      return gathered(
        `x = (\\cos\\varphi,\\ ${sin}\\varphi) = (${num(m.s1.x[0])},\\ ${num(m.s1.x[1])})`,
        `p(x) = \\dfrac{x_1}{1 - x_2} = ${t === null ? '\\infty' : num(t)}`,
      );
    },
    note: DERIVATION.s1Note,
  });

  out.push({
    key: 's2',
    title: DERIVATION.s2Title,
    get tex() {
      return gathered(
        `\\zeta = p(x) = \\dfrac{x_1 + i\\,x_2}{1 - x_3}`,
        `x = p^{-1}(\\zeta) = \\dfrac{(2\\operatorname{Re} \\zeta,\\ 2\\operatorname{Im} \\zeta,\\ |\\zeta|^2 - 1)}{|\\zeta|^2 + 1}`,
      );
    },
    note: DERIVATION.s2Note,
  });

  const n = m.circle.normal;
  out.push({
    key: 'circle',
    title: DERIVATION.circleTitle,
    get tex() {
      return gathered(
        `C = \\{x \\in S^2 : \\mathbf n\\cdot x = d\\}`,
        `\\mathbf n = ${vecTex(n)},\\quad d = ${num(m.circle.offset)}`,
        `(n_3 - d)\\,|\\zeta|^2 + 2(n_1 \\operatorname{Re} \\zeta + n_2 \\operatorname{Im} \\zeta) - (n_3 + d) = 0`,
        ...curveRows(m.circle.image, lang),
      );
    },
    note: DERIVATION.circleNote,
  });
}

/** The rotation of q as a Möbius map, its fixed points, and the claim of “any centre” (steps 3 and 4). */
function mobiusLines(m: StereoModel, out: Keyed[]): void {
  const z: Complex = [m.mobius[0], m.mobius[1]];
  const w: Complex = [-m.mobius[2], -m.mobius[3]];
  const q = m.q;
  out.push({
    key: 'c2',
    title: DERIVATION.c2Title,
    get tex() {
      return gathered(
        `q = ${quatTex(q)} = z + w\\,j`,
        `z = a_0 + a_3\\,k = ${cTex(z, 3, 'k')}`,
        `w = a_2 - a_1\\,k = ${cTex(w, 3, 'k')}`,
      );
    },
    note: DERIVATION.c2Note,
  });

  out.push({
    key: 'mobius',
    title: DERIVATION.mobiusTitle,
    get tex() {
      return gathered(
        `M_q(\\zeta) = \\dfrac{z\\,\\zeta - w}{\\bar w\\,\\zeta + \\bar z},\\quad M_q(p(x)) = p(R_q\\,x)`,
        `|z|^2 + |w|^2 = ${num(z[0] ** 2 + z[1] ** 2 + w[0] ** 2 + w[1] ** 2, 6)}`,
      );
    },
    note: DERIVATION.mobiusNote,
  });

  const fp = m.fixedPoints;
  out.push({
    key: 'fixed',
    title: DERIVATION.fixedTitle,
    get tex() {
      return fp
        ? gathered(
            `\\mathbf u = ${vecTex(m.axis)}`,
            `p(\\mathbf u) = ${cTex(m.axisImages[0])},\\quad p(-\\mathbf u) = ${cTex(m.axisImages[1])}`,
          )
        : `q = \\pm 1:\\ M_q = \\mathrm{id}`;
    },
    note: DERIVATION.fixedNote,
  });
}

/** Step 4: the lecture's “with any centre”, the sphere over c beside the one projection's map. */
function centreLines(m: StereoModel, lang: Lang, out: Keyed[]): void {
  const alpha = degTex(m.centreTurnRad);
  out.push({
    key: 'anyCentre',
    title: DERIVATION.anyCentreTitle,
    get tex() {
      return gathered(
        `c = ${cTex(m.centre)}:\\quad p_c(x) = c + p(x - c)`,
        `R(\\alpha, \\mathbf k)\\ ${textTex(W.about, lang)}\\ c:\\quad \\zeta \\mapsto c + e^{i\\alpha}(\\zeta - c)`,
        `\\alpha = ${alpha}`,
      );
    },
    note: DERIVATION.anyCentreNote,
    erratum: DERIVATION.anyCentreErratum,
  });

  out.push({
    key: 'onePole',
    title: DERIVATION.onePoleTitle,
    get tex() {
      return gathered(
        `M_q(c) = c,\\quad M_q'(c) = e^{i\\alpha}`,
        `M_q(-1/\\bar c) = -1/\\bar c = ${cTex(m.antiCentre)}`,
        `M_q(\\infty) = z/\\bar w = ${cTex(m.infinityImage)}`,
        `w = 0 \\iff \\mathbf u = \\pm N \\iff c = 0`,
      );
    },
    note: m.euclidean ? DERIVATION.onePolarNote : DERIVATION.onePoleNote,
  });
}

/** The Hopf map and the first base point's fibre (step 5). */
function hopfLines(m: StereoModel, lang: Lang, out: Keyed[]): void {
  const sin = sinTex(lang);
  out.push({
    key: 'hopf',
    title: DERIVATION.hopfTitle,
    get tex() {
      return gathered(
        `h(q) = q\\,i\\,\\bar q = R_q(i) \\in S^2`,
        `h^{-1}(\\mathbf b) = \\{\\, q_0 (\\cos\\psi + i\\,${sin}\\psi) \\,\\},\\quad h(q_0) = \\mathbf b`,
      );
    },
    note: DERIVATION.hopfNote,
  });

  const f0 = m.fibres[0];
  out.push({
    key: 'fibre',
    title: DERIVATION.fibreTitle,
    get tex() {
      return f0
        ? gathered(`\\mathbf b = ${vecTex(m.base[0])}`, spaceCurveTex(f0, lang))
        : textTex(W.noBase, lang);
    },
    note: DERIVATION.fibreNote,
  });
}

function lines(m: StereoModel, lang: Lang): Keyed[] {
  const out: Keyed[] = [];
  projectionLines(m, lang, out);
  mobiusLines(m, out);
  centreLines(m, lang, out);
  hopfLines(m, lang, out);
  return out;
}

/** The derivation panel's lines for this state, the step's own highlighted. */
export function derivation(snap: StereoSnapshot): readonly DerivationLine[] {
  const hl = STEP_HIGHLIGHT[snap.step - 1] ?? [];
  // Marked in place: a copy (`{ ...line }`) would call every line's TeX getter.
  const out = lines(snap.model, snap.lang);
  for (const line of out) line.highlight = hl.includes(line.key);
  return out;
}
