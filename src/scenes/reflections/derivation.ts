/**
 * The derivation panel of `reflections`: lecture 2.1 d)–g) and the proof of Theorem 2.1, corrected
 * as docs/lecture-notes.md says (W1 the reflection's minus sign, W2 the proof's −q̄, W3 the sense of
 * rotation, W5 Chasles' screw), with live numbers from the model. Data only: TeX templates filled
 * with formatted numbers (src/kit/tex.ts); prose comes from strings.ts.
 */
import { colored, degTex, gathered, matTex, num, quatIjkTex, quatTex, sinTex, vecTex } from '../../kit/tex';
import { fmt } from '../../kit/format';
import { plainNum, typeName } from './describe';
import type { DerivationLine, Lang, Snapshot } from '../../kit/types';
import { reflectPure, type Quat } from '../../math';
import { EPS_NORMAL, type Composite, type Model } from './model';
import type { Params } from './params';
import { DERIVATION as D, fillText, joinText, THEOREM_STATEMENT_STEP } from './strings';

const PLANE_TOKENS = ['plane1', 'plane2', 'plane3', 'plane4'] as const;

/** n_i in its plane's colour. */
function nTex(i: number): string {
  return colored(PLANE_TOKENS[i - 1], `\\mathbf n_{${i}}`);
}

function compositeTex(count: number): string {
  const parts: string[] = [];
  for (let i = count; i >= 1; i--) parts.push(`S_{${nTex(i)}}`);
  return parts.join(' \\circ ');
}

/** A number as TeX, in scientific notation (2.5 × 10⁻⁴) when it is very small or large. */
function sciTex(x: number, digits = 3): string {
  if (x === 0 || (Math.abs(x) >= 1e-3 && Math.abs(x) < 1e4)) return num(x, digits);
  const [m, e] = x.toExponential(Math.max(0, digits - 1)).split('e');
  return `${m} \\times 10^{${Number(e)}}`;
}

/** An angle in degrees, or in radians in scientific notation when it is too small to show in degrees. */
function angleTex(rad: number): string {
  if (Math.abs(rad) >= 1e-3 || rad === 0) return degTex(rad);
  return `${sciTex(rad)}\\,\\text{rad}`;
}

/** A pure quaternion with integer parts, as ±i, ±j, ±k (the worked examples). */
function pureTex(q: Quat): string {
  const names = ['', '\\mathbf i', '\\mathbf j', '\\mathbf k'];
  for (let c = 1; c < 4; c++) {
    if (Math.abs(q[c]) > 0.5)
      return `${q[c] < 0 ? '-' : ''}${colored((['i', 'j', 'k'] as const)[c - 1], names[c])}`;
  }
  return quatIjkTex(q, 0);
}

const I: Quat = [0, 1, 0, 0];
const J: Quat = [0, 0, 1, 0];
const K: Quat = [0, 0, 0, 1];

function oneReflection(c: Composite, step: number): DerivationLine[] {
  const p = c.planes[0];
  const n = p.normal;
  const d = p.offset;
  const N = nTex(1);
  const lines: DerivationLine[] = [
    {
      title: D.oneTitle,
      tex: gathered(
        `S(\\mathbf x) = \\mathbf x + 2\\,(d - \\mathbf x\\cdot${N})\\,${N}`,
        `${N} = ${vecTex(n)},\\quad d = ${num(d)}`,
      ),
      note: D.oneNote,
      erratum: D.oneErratum,
      highlight: step === 1,
    },
    {
      title: D.matrixDerivTitle,
      tex: gathered(
        `S(\\mathbf x) = 2d\\,${N} + \\mathbf x - 2\\,${N}\\,(${N}^{\\mathsf T}\\mathbf x)`,
        `= 2d\\,${N} + (I - 2\\,${N}${N}^{\\mathsf T})\\,\\mathbf x`,
        `\\begin{pmatrix}1\\\\ S(\\mathbf x)\\end{pmatrix} = \\begin{pmatrix}1 & 0\\\\ 2d\\,${N} & I - 2\\,${N}${N}^{\\mathsf T}\\end{pmatrix}\\begin{pmatrix}1\\\\ \\mathbf x\\end{pmatrix}`,
      ),
      note: D.matrixDerivNote,
    },
    {
      title: D.matrixTitle,
      tex: `\\begin{pmatrix}1 & 0\\\\ 2d\\,${N} & I - 2\\,${N}${N}^{\\mathsf T}\\end{pmatrix} = ${matTex(c.matrix, 4, 4)}`,
    },
    projectiveLine(),
    {
      title: D.detTitle,
      tex: gathered(
        `\\hat A\\,${N} = ${N} - 2\\,${N}\\,(${N}\\cdot${N}) = -${N}`,
        `\\hat A\\,\\mathbf w = \\mathbf w\\quad (\\mathbf w\\perp${N})`,
        `\\det\\hat A = (-1)\\cdot 1\\cdot 1 = ${num(c.determinant, 0)}`,
      ),
      note: D.detNote,
    },
    {
      title: D.quatTitle,
      tex: gathered(
        `n\\,x = (-\\mathbf n\\cdot\\mathbf x,\\ \\mathbf n\\times\\mathbf x)`,
        `n\\,x\\,n = \\big(-(\\mathbf n\\times\\mathbf x)\\cdot\\mathbf n,\\ -(\\mathbf n\\cdot\\mathbf x)\\,\\mathbf n + (\\mathbf n\\times\\mathbf x)\\times\\mathbf n\\big)`,
        `= \\big(0,\\ \\mathbf x - 2(\\mathbf x\\cdot\\mathbf n)\\,\\mathbf n\\big)`,
      ),
      note: D.quatNote,
    },
  ];
  if (d === 0) {
    const sn = (x: Quat): string => quatIjkTex(reflectPure([0, n[0], n[1], n[2]], x));
    lines.push({
      title: D.quatHereTitle,
      tex: gathered(
        `S_{n}(x) = -n\\,x\\,\\bar n = n\\,x\\,n`,
        `S_n(\\mathbf i) = ${sn(I)}`,
        `S_n(\\mathbf j) = ${sn(J)}`,
        `S_n(\\mathbf k) = ${sn(K)}`,
      ),
      note: D.quatHereNote,
    });
  } else {
    lines.push({
      title: D.quatOffTitle,
      tex: gathered(
        `S(x) = n\\,x\\,n + 2d\\,${N}`,
        `2d\\,${N} = ${vecTex([2 * d * n[0], 2 * d * n[1], 2 * d * n[2]])}`,
      ),
      note: D.quatOffNote,
    });
  }
  lines.push({
    title: D.examplesTitle,
    tex: gathered(
      `S_{\\mathbf i}(\\mathbf j) = \\mathbf{iji} = \\mathbf{ki} = ${pureTex(reflectPure(I, J))}`,
      `S_{\\mathbf i}(\\mathbf k) = \\mathbf{iki} = -\\mathbf{ji} = ${pureTex(reflectPure(I, K))}`,
      `S_{\\mathbf i}(\\mathbf i) = \\mathbf{iii} = ${pureTex(reflectPure(I, I))}`,
    ),
    note: D.examplesNote,
  });
  return lines;
}

function matrixLine(c: Composite): DerivationLine {
  return {
    title: D.compositeTitle,
    tex: `T = ${compositeTex(c.count)} = ${matTex(c.matrix, 4, 4)}`,
    note: D.compositeNote,
  };
}

/**
 * The lecture's closing remark, beside the 4×4 matrices: affine 3-space as the affine part of ℝP³,
 * a point x as (1, x), homogeneous coordinate first.
 */
function projectiveLine(): DerivationLine {
  return {
    title: D.projTitle,
    tex: gathered(
      `\\mathbf x \\mapsto [1 : \\mathbf x] \\in \\mathbb{RP}^3,\\quad [x_0 : \\mathbf x] = [\\lambda x_0 : \\lambda\\mathbf x]\\ (\\lambda \\neq 0)`,
      `\\begin{pmatrix}1 & 0\\\\ \\mathbf v & \\hat A\\end{pmatrix}\\begin{pmatrix}1\\\\ \\mathbf x\\end{pmatrix} = \\begin{pmatrix}1\\\\ \\hat A\\mathbf x + \\mathbf v\\end{pmatrix}`,
    ),
    note: D.projNote,
  };
}

/**
 * An ill-conditioned axis: an error ε in a normal (ε = 10⁻⁷, a float32-sized error) turns the axis by
 * up to about 2ε/θ (for two planes ε/φ, φ = θ/2 the angle between them) and moves its point p by up
 * to about |p|·2ε/θ (docs/lecture-notes.md §4.8).
 */
function conditioningLine(c: Composite): DerivationLine | null {
  if (!c.illConditioned) return null;
  const theta = c.info.angleRad ?? 0;
  const dist = c.axisDistance ?? 0;
  const rel = (2 * EPS_NORMAL) / theta;
  const two = c.count === 2;
  return {
    title: D.condTitle,
    tex: gathered(
      `\\theta = ${two ? '2\\varphi = ' : ''}${sciTex(theta)}\\ \\text{rad},\\quad |\\mathbf p| = ${sciTex(dist)}`,
      `\\tfrac{2\\varepsilon}{\\theta} = ${two ? '\\tfrac{\\varepsilon}{\\varphi} = ' : ''}${sciTex(rel)}\\quad(\\varepsilon = 10^{-7})`,
      `|\\mathbf p|\\,\\tfrac{2\\varepsilon}{\\theta} = ${sciTex(dist * rel)}`,
    ),
    note: fillText(two ? D.condNote : D.condScrewNote, { shift: plainNum(rel, 3, { below: 0.1 }) }),
  };
}

function twoPlanes(c: Composite, step: number, lang: Lang): DerivationLine[] {
  const [p1, p2] = c.planes;
  const lines: DerivationLine[] = [matrixLine(c), projectiveLine()];
  if (c.pair === 'coincident') {
    lines.push({
      title: D.coincidentTitle,
      tex: `S_{${nTex(2)}}\\circ S_{${nTex(1)}} = S\\circ S = I`,
      note: D.coincidentNote,
    });
    return lines;
  }
  if (c.pair === 'parallel') {
    const v = c.info.translation ?? [0, 0, 0];
    // With n2 = −n1 the second plane is (n1, −d2): the same plane written the other way.
    const same = p1.normal[0] * p2.normal[0] + p1.normal[1] * p2.normal[1] + p1.normal[2] * p2.normal[2] > 0;
    const d2 = same ? p2.offset : -p2.offset;
    const note = fillText(D.parallelNote, {
      len: fmt(c.info.slide ?? 0),
      dist: fmt(Math.abs(d2 - p1.offset)),
    });
    lines.push({
      title: D.parallelTitle,
      tex: gathered(
        `T(\\mathbf x) = \\mathbf x + 2\\,(d_2 - d_1)\\,${nTex(1)}`,
        `= \\mathbf x + 2\\,(${num(d2)} - ${num(p1.offset)})\\,${vecTex(p1.normal)} = \\mathbf x + ${vecTex(v)}`,
      ),
      note: same ? note : joinText(note, D.parallelFlipped),
      highlight: step === 4,
    });
    return lines;
  }
  // Intersecting.
  const phi = c.phiRad ?? 0;
  const u = c.pairAxis ?? [0, 0, 1];
  const pnt = c.info.axisPoint ?? [0, 0, 0];
  const obtuse = phi > Math.PI / 2;
  const obtuseNote = fillText(D.obtuseNote, {
    twoPhi: `${fmt((360 * phi) / Math.PI, 1)}°`,
    rest: `${fmt(360 - (360 * phi) / Math.PI, 1)}°`,
  });
  const phiRow = `\\varphi = \\angle(${nTex(1)}, ${nTex(2)}) = ${angleTex(phi)}`;
  const uRow = `\\mathbf u = \\frac{${nTex(1)}\\times ${nTex(2)}}{|${nTex(1)}\\times ${nTex(2)}|} = ${vecTex(u)}`;
  const pRow = `\\mathbf p = ${vecTex(pnt)}`;
  // An angle too small for degrees is written in radians, and its axis point lies far away: one
  // statement a row, so that the side panel holds them.
  const tiny = Math.abs(phi) < 1e-3;
  lines.push({
    title: D.intersectTitle,
    tex: tiny
      ? gathered(phiRow, `2\\varphi = ${angleTex(2 * phi)}`, uRow, pRow)
      : gathered(`${phiRow},\\quad 2\\varphi = ${angleTex(2 * phi)}`, `${uRow},\\quad ${pRow}`),
    note: obtuse ? joinText(D.intersectNote, obtuseNote) : D.intersectNote,
    highlight: step === 2 || step === 3,
  });
  if (c.n2n1) {
    const q: Quat = [-c.n2n1[0], -c.n2n1[1], -c.n2n1[2], -c.n2n1[3]];
    lines.push({
      title: D.quatRotTitle,
      tex: gathered(
        `q = -n_2 n_1 = (${nTex(1)}\\cdot ${nTex(2)},\\; ${nTex(1)}\\times ${nTex(2)})`,
        `= ${quatTex(q)} = (\\cos\\varphi,\\ ${sinTex(lang)}\\varphi\\,\\mathbf u)`,
      ),
      note: D.quatRotNote,
    });
  } else {
    lines.push({
      title: D.linearTitle,
      tex: `T(\\mathbf x) = R_q(\\mathbf x - \\mathbf p) + \\mathbf p,\\quad q = ${quatTex(c.quaternion ?? [1, 0, 0, 0])}`,
      note:
        p1.offset !== 0 && p2.offset !== 0
          ? D.linearNoteBoth
          : p1.offset !== 0
            ? D.linearNote1
            : D.linearNote2,
    });
  }
  const cond = conditioningLine(c);
  if (cond) lines.push(cond);
  if (step === 6) lines.push(...proof(c, lang));
  return lines;
}

/** Theorem 2.1's statement, as the double-cover scene shows it; the proof below proves it. */
function statementLine(lang: Lang): DerivationLine {
  const s = sinTex(lang);
  return {
    title: D.statementTitle,
    tex: gathered(
      `q = \\left(\\cos\\tfrac\\theta2,\\ ${s}\\tfrac\\theta2\\,\\mathbf u\\right),\\quad |\\mathbf u| = 1`,
      `R_q(x) = q\\,x\\,q^{-1} = \\operatorname{Rot}_{\\mathbf u,\\,\\theta}(x)`,
    ),
    note: fillText(D.statementNote, { step: THEOREM_STATEMENT_STEP }),
  };
}

/** The proof of Theorem 2.1, corrected (docs/lecture-notes.md W2, W3), with the current planes' numbers. */
function proof(c: Composite, lang: Lang): DerivationLine[] {
  const s = sinTex(lang);
  if (!c.n2n1 || c.pair !== 'intersecting') {
    return [
      statementLine(lang),
      {
        title: D.proofTitle,
        tex: `\\mathbf n_1\\cdot\\mathbf n_2 = \\cos\\tfrac\\theta2,\\quad \\mathbf n_1\\times\\mathbf n_2 = ${s}\\tfrac\\theta2\\,\\mathbf u`,
        note: D.proofNeeds,
        highlight: true,
      },
    ];
  }
  const [p1, p2] = c.planes;
  const cosH = p1.normal[0] * p2.normal[0] + p1.normal[1] * p2.normal[1] + p1.normal[2] * p2.normal[2];
  const u = c.pairAxis ?? [0, 0, 1];
  const theta = 2 * (c.phiRad ?? 0);
  const sinH = Math.sin(theta / 2);
  const nq = c.n2n1;
  const q: Quat = [-nq[0], -nq[1], -nq[2], -nq[3]];
  return [
    statementLine(lang),
    {
      title: D.hypTitle,
      tex: gathered(
        `\\mathbf n_1\\cdot\\mathbf n_2 = \\cos\\tfrac\\theta2 = ${num(cosH)},\\quad \\theta = ${degTex(theta)}`,
        `\\mathbf n_1\\times\\mathbf n_2 = ${s}\\tfrac\\theta2\\,\\mathbf u = ${num(sinH)}\\,${vecTex(u)}`,
      ),
      note: D.hypNote,
      erratum: D.hypErratum,
      highlight: true,
    },
    {
      title: D.productTitle,
      tex: gathered(
        `n_2 n_1 = (-\\mathbf n_2\\cdot\\mathbf n_1,\\ \\mathbf n_2\\times\\mathbf n_1)`,
        `= (-\\cos\\tfrac\\theta2,\\ -${s}\\tfrac\\theta2\\,\\mathbf u) = -q`,
        `= ${quatTex(nq)}`,
      ),
      note: D.productNote,
      highlight: true,
    },
    {
      title: D.twoReflTitle,
      tex: gathered(
        `S_{n_2}S_{n_1}(x) = n_2\\,(n_1\\,x\\,n_1)\\,n_2 = (n_2n_1)\\,x\\,(n_2n_1)^{-1}`,
        `= (-q)\\,x\\,(-q)^{-1} = q\\,x\\,q^{-1} = R_q(x)`,
      ),
      note: D.twoReflNote,
      highlight: true,
    },
    {
      title: D.senseTitle,
      tex: gathered(
        `q = ${quatTex(q)}`,
        `= (\\cos ${degTex(theta / 2)},\\ ${s} ${degTex(theta / 2)}\\,${vecTex(u)})`,
      ),
      note: D.senseNote,
      erratum: D.senseErratum,
      highlight: true,
    },
  ];
}

function threePlanes(c: Composite): DerivationLine[] {
  return [
    matrixLine(c),
    projectiveLine(),
    { title: D.threeTitle, tex: `\\det\\hat A = ${num(c.determinant, 0)}`, note: D.threeNote },
  ];
}

function fourPlanes(c: Composite, step: number): DerivationLine[] {
  const s = c.screw;
  const lines: DerivationLine[] = [matrixLine(c), projectiveLine()];
  if (s) {
    const u = s.axisDirection ?? [0, 0, 1];
    const p = s.axisPoint ?? [0, 0, 0];
    lines.push({
      title: D.screwTitle,
      tex: gathered(
        `T(\\mathbf x) = R(\\mathbf x - \\mathbf p) + \\mathbf p + h\\,\\mathbf u`,
        `\\theta = ${degTex(s.angleRad)},\\quad \\mathbf u = ${vecTex(u)}`,
        `\\mathbf p = ${vecTex(p)},\\quad h = ${num(s.slide)}`,
      ),
      note: D.screwNote,
      erratum: D.screwErratum,
      highlight: step === 5,
    });
  }
  const cond = conditioningLine(c);
  if (cond) lines.push(cond);
  return lines;
}

/** The derivation's lines for a composite at a step (in the language's notation). */
export function derivationOf(c: Composite, step: number, lang: Lang = 'en'): DerivationLine[] {
  const lines =
    c.count === 1
      ? oneReflection(c, step)
      : c.count === 2
        ? twoPlanes(c, step, lang)
        : c.count === 3
          ? threePlanes(c)
          : fourPlanes(c, step);
  return [
    ...lines,
    {
      title: D.classTitle,
      tex: `\\det\\hat A = ${num(c.determinant, 0)}`,
      note: {
        en: fillText(D.classNote, { type: typeName(c.info.type, 'en') }).en,
        es: fillText(D.classNote, { type: typeName(c.info.type, 'es') }).es,
      },
    },
  ];
}

export function derivation(snap: Snapshot<Params, Model>): readonly DerivationLine[] {
  return derivationOf(snap.model, snap.step, snap.lang);
}
