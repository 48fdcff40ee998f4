/**
 * The derivation panel of the `slerp` scene: the lecture's SLERP derivation (Lecture 2.2) with live
 * numbers, corrected where docs/lecture-notes.md says (the ℝ⁴ dot, θ as the S³ angle, the short arc;
 * §1 SLERP row, §3.8, §4.1–§4.4), one group of lines per presenter step. Pure: reads the snapshot's
 * model.
 */
import type { DerivationLine, Lang, Text } from '../../kit/types';
import { fill, fmt } from '../../kit/format';
import { colored, degTex, gathered, num, quatTex, sinTex, textTex } from '../../kit/tex';
import { maxOf, PRECISION_FRAMES, showsEuler, showsNlerp, type SlerpSnapshot } from './model';
import { DERIVATION } from './strings';

/** Scientific notation for tiny errors, as TeX: 3.1 \times 10^{-7}. */
export function sciTex(x: number, digits = 1): string {
  if (!Number.isFinite(x)) return num(x);
  if (x === 0) return '0';
  const e = Math.floor(Math.log10(Math.abs(x)));
  if (e >= -2 && e <= 3) return num(x, 3);
  const m = x / Math.pow(10, e);
  return `${num(m, digits)} \\times 10^{${e}}`;
}

const SUPERSCRIPT: Readonly<Record<string, string>> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/**
 * Scientific notation for prose, as a reader writes it: 3.1·10⁻⁷, −1.1·10⁻¹⁶ (a real minus, the
 * exponent in superscript digits); 0 and non-finite values as `fmt` writes them.
 */
export function sciText(x: number): string {
  if (!Number.isFinite(x) || x === 0) return fmt(x);
  const [mant, exp] = x.toExponential(1).split('e');
  const power = String(Number(exp)).replace(/[-0-9]/g, (c) => SUPERSCRIPT[c]);
  return `${mant.replace('-', '−')}·10${power}`;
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

/** A Text with slots that differ by language (a phrase of the catalogue in each), filled. */
function filledEach(text: Text, slots: (lang: Lang) => Readonly<Record<string, string | number>>): Text {
  return { en: fill(text.en, slots('en')), es: fill(text.es, slots('es')) };
}

/** Step 1: the two orientations. */
function endsLines({ step, params, model: m }: SlerpSnapshot): DerivationLine[] {
  return [
    {
      title: DERIVATION.endsTitle,
      get tex() {
        return `\\begin{aligned} q_s &= ${quatTex(params.qs)} \\\\ q_f &= ${quatTex(params.qf)} \\end{aligned}`;
      },
      note: filled(DERIVATION.endsNote, { deg: deg(m.path.rotationBetween) }),
      highlight: step === 1,
    },
  ];
}

/** Step 2: the angle on S³, the lecture's system, the weights, q_t and its norm. */
function arcLines({ step, params, lang, model: m }: SlerpSnapshot): DerivationLine[] {
  const { arc } = m.path;
  const sin = sinTex(lang);
  const highlight = step === 2;
  const flipTex = arc.flipped ? '(-q_f)' : 'q_f';
  const lines: DerivationLine[] = [
    {
      title: DERIVATION.angleTitle,
      get tex() {
        return `\\cos\\theta = q_s\\cdot ${flipTex} = ${num(arc.flipped ? -arc.dot : arc.dot, 4)},\\qquad \\theta = ${degTex(arc.theta, 2)}`;
      },
      note: filled(DERIVATION.angleNote, { turn: deg(2 * arc.theta) }),
      highlight,
    },
    {
      title: DERIVATION.systemTitle,
      tex: `\\begin{aligned} \\cos(t\\theta) &= \\alpha + \\mu\\cos\\theta \\\\ \\cos((1-t)\\theta) &= \\alpha\\cos\\theta + \\mu \\end{aligned}`,
      note: DERIVATION.systemNote,
      highlight,
    },
  ];
  if (arc.regime === 'antipodal')
    lines.push({
      title: DERIVATION.antipodalTitle,
      get tex() {
        return `\\begin{aligned} q_f &= -q_s: \\\\ q_t &= \\cos(\\pi t)\\,q_s + ${sin}(\\pi t)\\,q_s\\mathbf{i} \\\\ &= ${quatTex(m.sample.slerp)} \\end{aligned}`;
      },
      note: DERIVATION.antipodalNote,
      highlight,
    });
  else
    lines.push(
      {
        title: filled(DERIVATION.weightsTitle, { t: num(params.t, 2) }),
        get tex() {
          return `\\begin{aligned} \\alpha(t) &= \\frac{${sin}((1-t)\\theta)}{${sin}\\theta} = ${num(m.alpha, 4)} \\\\ \\mu(t) &= \\frac{${sin}(t\\theta)}{${sin}\\theta} = ${num(m.mu, 4)} \\end{aligned}`;
        },
        note: arc.regime === 'near-equal' ? DERIVATION.nearEqualNote : undefined,
        highlight,
      },
      {
        title: DERIVATION.pointTitle,
        get tex() {
          return `\\begin{aligned} q_t &= \\alpha\\,q_s + \\mu\\,${flipTex} \\\\ &= ${colored('slerp', quatTex(m.sample.slerp))} \\end{aligned}`;
        },
        highlight,
      },
    );
  lines.push({
    title: DERIVATION.normTitle,
    get tex() {
      const root = `|q_t| &= ${num(m.norm, 12)}`;
      return arc.regime === 'antipodal'
        ? `\\begin{aligned} |q_t|^2 &= \\cos^2(\\pi t) + ${sin}^2(\\pi t) = ${num(m.normIdentity, 6)} \\\\ ${root} \\end{aligned}`
        : `\\begin{aligned} |q_t|^2 &= \\alpha\\cos(t\\theta) + \\mu\\cos((1-t)\\theta) \\\\ &= \\frac{${sin}((1-t)\\theta)\\cos(t\\theta) + \\cos((1-t)\\theta)\\,${sin}(t\\theta)}{${sin}\\theta} \\\\ &= \\frac{${sin}\\theta}{${sin}\\theta} = ${num(m.normIdentity, 6)} \\\\ ${root} \\end{aligned}`;
    },
    note: filled(DERIVATION.normNote, { err: sciText(m.norm - 1) }),
    highlight,
  });
  return lines;
}

/** Step 3: constant speed, against NLERP and Euler angles. */
function speedLines({ step, params, model: m }: SlerpSnapshot): DerivationLine[] {
  const { totals } = m.path;
  return [
    {
      title: filled(DERIVATION.speedTitle, { t: num(params.t, 2) }),
      get tex() {
        // SLERP's speed on a row of its own, the comparisons on the next (two rows: the stage
        // caption shows this line too, and each row costs the view height there).
        const others: string[] = [];
        if (showsNlerp(params.compare))
          others.push(`|\\omega_{\\mathrm{NLERP}}| = ${colored('nlerp', num(m.speeds.nlerp, 3))}`);
        if (showsEuler(params.compare))
          others.push(`|\\omega_{\\mathrm{Euler}}| = ${colored('euler', num(m.speeds.euler, 3))}`);
        return gathered(
          `|\\omega_{\\mathrm{SLERP}}| = 2|\\dot q_t| = 2\\theta = ${colored('slerp', num(m.speeds.slerp, 3))}`,
          ...(others.length ? [others.join(',\\qquad ')] : []),
        );
      },
      note: filled(DERIVATION.speedNote, {
        slerp: deg(totals.slerp),
        nlerp: deg(totals.nlerp),
        euler: deg(totals.euler),
      }),
      erratum: DERIVATION.speedErratum,
      highlight: step === 3,
    },
  ];
}

/** Step 4: the short arc, and the "double" family x ↦ q_t x q̄_t. */
function shortArcLines({ step, params, lang, model: m }: SlerpSnapshot): DerivationLine[] {
  const { arc, qfEnd } = m.path;
  const d = arc.dot;
  const long = 2 * arc.theta > Math.PI + 1e-12;
  return [
    {
      title: DERIVATION.shortTitle,
      get tex() {
        if (!params.shortest)
          return `${textTex(DERIVATION.raw, lang)} q_s\\cdot q_f = ${num(d, 4)},\\quad 2\\theta = ${degTex(2 * arc.theta, 1)}`;
        if (d < 0)
          return gathered(
            `q_s\\cdot q_f = ${num(d, 4)} < 0`,
            `\\Rightarrow\\; q_f \\to ${colored('minusQ', '-q_f')} = ${quatTex(qfEnd)}`,
          );
        if (d === 0) return `q_s\\cdot q_f = 0:\\ ${textTex(DERIVATION.tie, lang)}`;
        return `q_s\\cdot q_f = ${num(d, 4)} \\ge 0:\\ q_f\\ ${textTex(DERIVATION.kept, lang)}`;
      },
      note: filledEach(DERIVATION.shortNote, (l) => ({
        turn: deg(2 * arc.theta),
        long: long ? DERIVATION.longWay[l] : '',
      })),
      erratum: DERIVATION.shortErratum,
      highlight: step === 4,
    },
    {
      title: DERIVATION.familyTitle,
      tex: `\\mathbf{x} \\mapsto q_t\\,\\mathbf{x}\\,\\bar q_t`,
      note: DERIVATION.familyNote,
      highlight: step === 4,
    },
  ];
}

/** Step 5: the precision experiment, float32 against float64. */
function precisionLines({ step, params, model: m }: SlerpSnapshot): DerivationLine[] {
  const dr = m.drift;
  const direct = maxOf(dr.direct32);
  const acc32 = dr.accumulated32[dr.accumulated32.length - 1];
  const acc64 = dr.accumulated64[dr.accumulated64.length - 1];
  const body = params.precision === '32';
  return [
    {
      title: DERIVATION.precisionTitle,
      get tex() {
        return gathered(
          `\\varepsilon(q_t,\\ \\text{float32}) \\le ${sciTex(direct)}\\ \\text{rad}`,
          `\\varepsilon(q\\leftarrow q\\,dq,\\ \\text{float32}) = ${sciTex(acc32)}\\ \\text{rad}`,
          `\\varepsilon(q\\leftarrow q\\,dq,\\ \\text{float64}) = ${sciTex(acc64)}\\ \\text{rad}`,
        );
      },
      note: filledEach(DERIVATION.precisionNote, (l) => ({
        frames: FRAMES[l],
        direct: sciText(direct),
        acc: sciText(acc32),
        body: body ? DERIVATION.bodyF32[l] : '',
      })),
      highlight: step === 5,
    },
  ];
}

/** Every step's lines, all shown, the current step's highlighted. */
export function derivation(snap: SlerpSnapshot): DerivationLine[] {
  return [
    ...endsLines(snap),
    ...arcLines(snap),
    ...speedLines(snap),
    ...shortArcLines(snap),
    ...precisionLines(snap),
  ];
}
