/**
 * The derivation panel's lines: data, not code paths. TeX templates get their numbers from the model
 * (src/math), never from user text; the prose, plain text in both languages, is the catalogue's DERIVATION
 * table (strings.json), but for the quotient's, whose set braces {±1} the catalogue keeps for its
 * `{slot}`s. Spanish TeX writes "sen" and has no English word inside \text{}.
 */
import { colored, degreesTex, gathered, matTex, num, quatTex, sinTex, textTex, vecTex } from '../../kit/tex';
import { fill } from '../../kit/format';
import type { DerivationLine, Lang, Text } from '../../kit/types';
import { atInfinity, type DoubleCoverModel, type DoubleCoverSnapshot } from './model';
import { sciText } from './describe';
import { DERIVATION } from './strings';

/** Which derivation lines (by key) each presenter step highlights. */
const STEP_HIGHLIGHT: readonly (readonly string[])[] = [
  ['projection'],
  ['antipode', 'sameMatrix'],
  ['loop'],
  ['loop'],
  ['belt'],
  ['quotient'],
];

const Q = colored('q', 'q');
const MQ = colored('minusQ', '-q');
const PQ = `p(${Q})`;
const PMQ = `p(${MQ})`;

function pointTex(p: readonly number[] | null): string {
  return p === null ? '\\infty' : vecTex(p);
}

/**
 * The quotient's prose, kept here rather than in the catalogue: its set braces {±1} are not
 * `{slot}`s, and the catalogue holds braces for slots only.
 */
const QUOTIENT = {
  title: { en: 'SO(3) ≅ S³/{±1} ≅ ℝP³', es: 'SO(3) ≅ S³/{±1} ≅ ℝP³' },
  onto: { en: 'onto', es: 'sobreyectiva' },
  note: {
    en: 'Onto: every rotation has an axis and an angle (Euler’s rotation theorem), and Theorem 2.1 gives a q for them. Kernel: R_q = I only for real q, so q = ±1 on S³. A rotation is a pair {q, −q} of antipodal points: as a manifold SO(3) is ℝP³, as a group S³/{±1}.',
    es: 'Sobreyectividad: todo giro tiene eje y ángulo (teorema de rotación de Euler), y el teorema 2.1 da un q para ellos. Núcleo: R_q = I solo para q real, así que q = ±1 en S³. Un giro es un par {q, −q} de puntos antípodas: como variedad SO(3) es ℝP³, como grupo S³/{±1}.',
  },
  erratum: {
    en: 'The lecture credits the identification to Theorem 2.1 alone. The theorem gives a q for each axis and angle; that the map is onto SO(3) needs Euler’s rotation theorem as well (every rotation has an axis and an angle), and the kernel {±1} (observation (b) and its converse) is the other half.',
    es: 'El texto atribuye la identificación solo al teorema 2.1. El teorema da un q para cada eje y ángulo; que la aplicación sea sobreyectiva sobre SO(3) requiere además el teorema de rotación de Euler (todo giro tiene eje y ángulo), y el núcleo {±1} (la observación (b) y su recíproco) es la otra mitad.',
  },
} as const satisfies Readonly<Record<string, Text>>;

/** A line with its key (what the steps highlight by); its `tex` is a getter, built only when read. */
type Keyed = Omit<DerivationLine, 'highlight'> & { readonly key: string; highlight?: boolean };

/**
 * `text` with its `{slot}`s filled in each language: a number or a string goes into both, a `Text`
 * gives each language its own words.
 */
function filled(text: Text, slots: Readonly<Record<string, string | number | Text>>): Text {
  const inLang = (lang: Lang): Record<string, string | number> => {
    const out: Record<string, string | number> = {};
    for (const [k, v] of Object.entries(slots)) out[k] = typeof v === 'object' ? v[lang] : v;
    return out;
  };
  return { en: fill(text.en, inLang('en')), es: fill(text.es, inLang('es')) };
}

function lines(m: DoubleCoverModel, lang: Lang): Keyed[] {
  const sin = sinTex(lang);
  const th = degreesTex(m.angleDeg, 4);
  const u = vecTex(m.u);
  const inf = atInfinity(m);
  const out: Keyed[] = [];

  out.push({
    key: 'theorem',
    title: DERIVATION.theoremTitle,
    get tex() {
      return gathered(
        `\\theta = ${th},\\quad \\mathbf u = ${u}`,
        `${Q} = \\left(\\cos\\tfrac{\\theta}{2},\\ ${sin}\\tfrac{\\theta}{2}\\,\\mathbf u\\right) = ${colored('q', quatTex(m.q))}`,
      );
    },
    note: DERIVATION.theoremNote,
    erratum: DERIVATION.theoremErratum,
  });

  out.push({
    key: 'antipode',
    title: DERIVATION.antipodeTitle,
    get tex() {
      return gathered(
        `${MQ} = \\left(\\cos\\tfrac{\\theta + 2\\pi}{2},\\ ${sin}\\tfrac{\\theta + 2\\pi}{2}\\,\\mathbf u\\right)`,
        `= ${colored('minusQ', quatTex(m.minusQ))}`,
      );
    },
    note: DERIVATION.antipodeNote,
  });

  out.push({
    key: 'sameMatrix',
    title: DERIVATION.sameMatrixTitle,
    get tex() {
      return gathered(`R_{${Q}} = ${matTex(m.R, 3, 3)}`, `R_{${MQ}} = ${matTex(m.RMinus, 3, 3)}`);
    },
    note: filled(DERIVATION.sameMatrixNote, {
      agree:
        m.matrixDiff === 0
          ? DERIVATION.sameMatrixExact
          : filled(DERIVATION.sameMatrixUpTo, { diff: sciText(m.matrixDiff) }),
    }),
  });

  out.push({
    key: 'quotient',
    title: QUOTIENT.title,
    get tex() {
      return gathered(
        `S^3 \\to SO(3),\\ q \\mapsto R_q\\ ${textTex(QUOTIENT.onto, lang)},\\quad \\ker = \\{1, -1\\}`,
        `\\Longrightarrow\\ SO(3) \\cong S^3/\\{\\pm 1\\} \\cong \\mathbb{R}P^3`,
      );
    },
    note: QUOTIENT.note,
    erratum: QUOTIENT.erratum,
  });

  const pq = m.p;
  out.push({
    key: 'projection',
    title: DERIVATION.projectionTitle,
    get tex() {
      return pq === null
        ? `${PQ} = \\frac{\\mathbf x}{1 + a_0}:\\quad ${Q} = -1,\\ \\ 1 + a_0 = 0 \\ \\Rightarrow\\ ${PQ} = \\infty`
        : gathered(
            `${PQ} = \\frac{\\mathbf x}{1 + a_0} = \\tan\\tfrac{\\theta}{4}\\,\\mathbf u`,
            `= \\frac{${vecTex(m.q.slice(1))}}{${num(m.partsQ.onePlusA0, 6)}} = ${colored('q', vecTex(pq))}`,
          );
    },
    note: DERIVATION.projectionNote,
  });

  const parts = m.partsQ;
  out.push({
    key: 'projectionAccurate',
    title: DERIVATION.projectionAccurateTitle,
    get tex() {
      return gathered(
        `1 + a_0 = ${num(parts.onePlusA0, 9)},\\quad 1 - a_0 = ${num(parts.oneMinusA0, 9)}`,
        `|\\mathbf x|^2 = ${num(parts.xNormSq, 9)}`,
        ...(pq === null
          ? [`\\mathbf x = 0:\\ ${PQ} = \\infty`]
          : [`${PQ} = \\frac{\\mathbf x\\,(1 - a_0)}{|\\mathbf x|^2}`, `= ${colored('q', vecTex(pq, 6))}`]),
      );
    },
    note: DERIVATION.projectionAccurateNote,
  });

  out.push({
    key: 'antipodeLine',
    title: DERIVATION.antipodeLineTitle,
    get tex() {
      return inf === null
        ? gathered(
            `${PMQ} = -\\frac{${PQ}}{|${PQ}|^2} = ${colored('minusQ', pointTex(m.pMinus))}`,
            `|${PQ}|\\,|${PMQ}| = ${num(m.pNorm ?? 0, 4)} \\times ${num(m.pMinusNorm ?? 0, 4)} = ${num(m.normProduct ?? 0, 12)}`,
          )
        : inf === 'q'
          ? `${Q} = -1:\\ ${PQ} = \\infty,\\quad ${MQ} = 1:\\ ${PMQ} = ${colored('minusQ', pointTex(m.pMinus))}`
          : `${Q} = 1:\\ ${PQ} = ${colored('q', pointTex(m.p))},\\quad ${MQ} = -1:\\ ${PMQ} = \\infty`;
    },
    note: DERIVATION.antipodeLineNote,
  });

  out.push({
    key: 'loop',
    title: DERIVATION.loopTitle,
    get tex() {
      return gathered(
        `${Q}(0) = 1,\\quad ${Q}(2\\pi) = -1,\\quad ${Q}(4\\pi) = 1`,
        `R_{${Q}(2\\pi)} = R_{${Q}(4\\pi)} = I`,
        `${Q}(${th}) = ${colored('q', quatTex(m.q))}`,
      );
    },
    note: DERIVATION.loopNote,
  });

  const tau = m.untwist;
  out.push({
    key: 'belt',
    title: DERIVATION.beltTitle,
    get tex() {
      return gathered(
        `F_\\tau(s) = R(2\\pi s, \\mathbf u)\\,R(2\\pi s, \\mathbf v_\\tau)`,
        `\\mathbf v_\\tau = \\cos(\\pi\\tau)\\,\\mathbf u + ${sin}(\\pi\\tau)\\,\\mathbf w,\\quad \\tau = ${num(tau, 2)}`,
        `f_\\tau(s) = (\\cos\\pi s, ${sin}\\pi s\\,\\mathbf u)(\\cos\\pi s, ${sin}\\pi s\\,\\mathbf v_\\tau)`,
        `R_{f_\\tau(s)} = F_\\tau(s),\\quad f_\\tau(1) = (-1)(-1) = 1`,
      );
    },
    note: filled(DERIVATION.beltNote, {
      now: !m.untwistable
        ? filled(DERIVATION.beltNowStuck, { deg: num(m.angleDeg, 4) })
        : m.angleDeg === 0
          ? DERIVATION.beltNowZero
          : DERIVATION.beltNow720,
    }),
  });

  return out;
}

/** The derivation panel's lines for a state, the current step's lines highlighted. */
export function derivation(snap: DoubleCoverSnapshot): DerivationLine[] {
  const marks = STEP_HIGHLIGHT[Math.min(STEP_HIGHLIGHT.length, Math.max(1, snap.step)) - 1];
  // Marked in place: a copy (`{ ...line }`) would call every line's TeX getter.
  const out = lines(snap.model, snap.lang);
  for (const line of out) line.highlight = marks.includes(line.key);
  return out;
}
