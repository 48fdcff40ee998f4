/**
 * The derivation panel of the `slerp` scene: the lecture's SLERP derivation (Lecture 2.2) with live
 * numbers, corrected where docs/lecture-notes.md says (the ℝ⁴ dot, θ as the S³ angle, the short arc;
 * §1 SLERP row, §3.8, §4.1–§4.4), one group of lines per presenter step. Pure: reads the snapshot's
 * model.
 */
import type { DerivationLine, Lang, Text } from '../../kit/types';
import { fill, fmt } from '../../kit/format';
import { colored, degTex, num, quatTex } from '../../kit/tex';
import { maxOf, PRECISION_FRAMES, showsEuler, showsNlerp, type SlerpSnapshot } from './model';
import { DERIV } from './strings';

/** Scientific notation for tiny errors, as TeX: 3.1 \times 10^{-7}. */
export function sciTex(x: number, digits = 1): string {
  if (!Number.isFinite(x)) return num(x);
  if (x === 0) return '0';
  const e = Math.floor(Math.log10(Math.abs(x)));
  if (e >= -2 && e <= 3) return num(x, 3);
  const m = x / Math.pow(10, e);
  return `${num(m, digits)} \\times 10^{${e}}`;
}

/** Plain-text scientific notation for prose: 3.1e-7 (−0 and non-finite values as `fmt` writes them). */
export function sciText(x: number): string {
  if (!Number.isFinite(x) || x === 0) return fmt(x);
  return x.toExponential(1).replace('-', '−');
}

const FRAMES: Text = {
  en: PRECISION_FRAMES.toLocaleString('en-US'),
  es: PRECISION_FRAMES.toLocaleString('es-ES'),
};

function deg(rad: number, digits = 1): string {
  return fmt((rad * 180) / Math.PI, digits, { trim: false });
}

/** A Text with its slots filled, in both languages. */
function filled(text: Text, slots: Readonly<Record<string, string | number>>): Text {
  return { en: fill(text.en, slots), es: fill(text.es, slots) };
}

/** `\sin` in English, `\operatorname{sen}` in Spanish (the Spanish name of the sine). */
function sinTex(lang: Lang): string {
  return lang === 'es' ? '\\operatorname{sen}' : '\\sin';
}

/** `\text{...}` of a phrase in the reader's language. */
function textTex(t: Text, lang: Lang): string {
  return `\\text{${t[lang]}}`;
}

export function derivation(snap: SlerpSnapshot): DerivationLine[] {
  const { step, lang, params } = snap;
  const m = snap.model;
  const { path } = m;
  const { arc } = path;
  const sin = sinTex(lang);
  const fmtT = num(params.t, 2);
  const lines: DerivationLine[] = [];

  // Step 1: the two orientations.
  lines.push({
    title: DERIV.endsTitle,
    get tex() {
      return `q_s = ${quatTex(params.qs)},\\quad q_f = ${quatTex(params.qf)}`;
    },
    note: filled(DERIV.endsNote, { deg: deg(path.rotationBetween) }),
    highlight: step === 1,
  });

  // Step 2: the angle on S³, the weights, q_t and its norm.
  const flipTex = arc.flipped ? '(-q_f)' : 'q_f';
  lines.push({
    title: DERIV.angleTitle,
    get tex() {
      return `\\cos\\theta = q_s\\cdot ${flipTex} = ${num(arc.flipped ? -arc.dot : arc.dot, 4)},\\qquad \\theta = ${degTex(arc.theta, 2)}`;
    },
    note: filled(DERIV.angleNote, { turn: deg(2 * arc.theta) }),
    highlight: step === 2,
  });
  lines.push({
    title: DERIV.systemTitle,
    tex: `\\cos(t\\theta) = \\alpha + \\mu\\cos\\theta,\\qquad \\cos((1-t)\\theta) = \\alpha\\cos\\theta + \\mu`,
    note: DERIV.systemNote,
    highlight: step === 2,
  });
  if (arc.regime === 'antipodal') {
    lines.push({
      title: DERIV.antipodalTitle,
      get tex() {
        return `q_f = -q_s:\\quad q_t = \\cos(\\pi t)\\,q_s + ${sin}(\\pi t)\\,q_s\\mathbf{i} = ${quatTex(m.sample.slerp)}`;
      },
      note: DERIV.antipodalNote,
      highlight: step === 2,
    });
  } else {
    lines.push({
      title: filled(DERIV.weightsTitle, { t: fmtT }),
      get tex() {
        return `\\alpha(t) = \\frac{${sin}((1-t)\\theta)}{${sin}\\theta} = ${num(m.alpha, 4)},\\qquad \\mu(t) = \\frac{${sin}(t\\theta)}{${sin}\\theta} = ${num(m.mu, 4)}`;
      },
      note: arc.regime === 'near-equal' ? DERIV.nearEqualNote : undefined,
      highlight: step === 2,
    });
    lines.push({
      title: DERIV.pointTitle,
      get tex() {
        return `q_t = \\alpha\\,q_s + \\mu\\,${flipTex} = ${colored('slerp', quatTex(m.sample.slerp))}`;
      },
      highlight: step === 2,
    });
  }
  lines.push({
    title: DERIV.normTitle,
    get tex() {
      return arc.regime === 'antipodal'
        ? `|q_t|^2 = \\cos^2(\\pi t) + ${sin}^2(\\pi t) = ${num(m.normIdentity, 6)},\\qquad |q_t| = ${num(m.norm, 12)}`
        : `|q_t|^2 = \\alpha\\cos(t\\theta) + \\mu\\cos((1-t)\\theta) = \\frac{${sin}\\theta}{${sin}\\theta} = ${num(m.normIdentity, 6)},\\qquad |q_t| = ${num(m.norm, 12)}`;
    },
    note: filled(DERIV.normNote, { err: sciText(m.norm - 1) }),
    highlight: step === 2,
  });

  // Step 3: constant speed.
  lines.push({
    title: filled(DERIV.speedTitle, { t: fmtT }),
    get tex() {
      const parts = [
        `|\\omega_{\\mathrm{SLERP}}| = 2|\\dot q_t| = 2\\theta = ${colored('slerp', num(m.speeds.slerp, 3))}`,
      ];
      if (showsNlerp(params.compare))
        parts.push(`|\\omega_{\\mathrm{NLERP}}| = ${colored('nlerp', num(m.speeds.nlerp, 3))}`);
      if (showsEuler(params.compare))
        parts.push(`|\\omega_{\\mathrm{Euler}}| = ${colored('euler', num(m.speeds.euler, 3))}`);
      return parts.join(',\\quad ');
    },
    note: filled(DERIV.speedNote, {
      slerp: deg(path.totals.slerp),
      nlerp: deg(path.totals.nlerp),
      euler: deg(path.totals.euler),
    }),
    erratum: DERIV.speedErratum,
    highlight: step === 3,
  });

  // Step 4: the short arc.
  const d = arc.dot;
  const long = 2 * arc.theta > Math.PI + 1e-12;
  lines.push({
    title: DERIV.shortTitle,
    get tex() {
      return params.shortest
        ? d < 0
          ? `q_s\\cdot q_f = ${num(d, 4)} < 0 \\;\\Rightarrow\\; q_f \\to ${colored('minusQ', '-q_f')} = ${quatTex(path.qfEnd)}`
          : d === 0
            ? `q_s\\cdot q_f = 0:\\ ${textTex(DERIV.tie, lang)}`
            : `q_s\\cdot q_f = ${num(d, 4)} \\ge 0:\\ q_f\\ ${textTex(DERIV.kept, lang)}`
        : `${textTex(DERIV.raw, lang)} q_s\\cdot q_f = ${num(d, 4)},\\quad 2\\theta = ${degTex(2 * arc.theta, 1)}`;
    },
    note: {
      en: fill(DERIV.shortNote.en, { turn: deg(2 * arc.theta), long: long ? DERIV.longWay.en : '' }),
      es: fill(DERIV.shortNote.es, { turn: deg(2 * arc.theta), long: long ? DERIV.longWay.es : '' }),
    },
    erratum: DERIV.shortErratum,
    highlight: step === 4,
  });
  lines.push({
    title: DERIV.familyTitle,
    tex: `\\mathbf{x} \\mapsto q_t\\,\\mathbf{x}\\,\\bar q_t`,
    note: DERIV.familyNote,
    highlight: step === 4,
  });

  // Step 5: precision.
  const dr = m.drift;
  const direct = maxOf(dr.direct32);
  const acc32 = dr.accumulated32[dr.accumulated32.length - 1];
  const acc64 = dr.accumulated64[dr.accumulated64.length - 1];
  const body = params.precision === '32';
  lines.push({
    title: DERIV.precisionTitle,
    get tex() {
      return `\\begin{gathered}\\varepsilon(q_t,\\ \\text{f32}) \\le ${sciTex(direct)}\\ \\text{rad} \\\\ \\varepsilon(q\\leftarrow q\\,dq,\\ \\text{f32}) = ${sciTex(acc32)}\\ \\text{rad} \\\\ \\varepsilon(q\\leftarrow q\\,dq,\\ \\text{f64}) = ${sciTex(acc64)}\\ \\text{rad}\\end{gathered}`;
    },
    note: {
      en: fill(DERIV.precisionNote.en, {
        frames: FRAMES.en,
        direct: sciText(direct),
        acc: sciText(acc32),
        body: body ? DERIV.bodyF32.en : '',
      }),
      es: fill(DERIV.precisionNote.es, {
        frames: FRAMES.es,
        direct: sciText(direct),
        acc: sciText(acc32),
        body: body ? DERIV.bodyF32.es : '',
      }),
    },
    highlight: step === 5,
  });
  return lines;
}
