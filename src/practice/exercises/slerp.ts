/**
 * The slerp scene's exercises (Lecture 2.2): the S³ angle θ between q_s and q_f, q_t at a given t,
 * whether the short arc needs −q_f, how far the body has turned at time t, and the exercise
 * "q_t ∈ S³" as a guided argument whose steps are checked (the weight α(t), then the identity).
 */
import { dot, mul } from '../../math/quat';
import { slerp } from '../../math/slerp';
import type { Quat } from '../../math/types';
import { COORDINATE_AXES, drawRotation } from '../draw';
import { defineExercise } from '../exercise';
import { ANGLE_TOLERANCE_DEG } from '../kind-angle';
import { mistake, radiansAsDegreesMistake, when } from '../mistakes';
import { say } from '../strings';
import { degTex, nTex, qTex, sinName } from '../tex';
import type { Rng } from '../rng';

const DEG = Math.PI / 180;
const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];

interface Ends {
  readonly qs: Quat;
  readonly qf: Quat;
  readonly t: number;
}

/** q_s nice, and q_f = q_s r with r a turn by 2θ′ (so q_s·q_f = cos θ′), maybe negated. */
function drawEnds(
  rng: Rng,
  halfDeg: readonly number[],
  ts: readonly number[],
  flip = rng.next() < 0.5,
): Ends {
  const qs =
    rng.next() < 0.3 ? ([1, 0, 0, 0] as Quat) : drawRotation(rng, 'nice', [90, 180, 270], COORDINATE_AXES).q;
  const r = drawRotation(rng, 'nice', [2 * rng.pick(halfDeg)], COORDINATE_AXES).q;
  const qf = mul(qs, r);
  return { qs, qf: flip ? neg(qf) : qf, t: rng.pick(ts) };
}
const endsTex = (d: Ends): string => `q_s = ${qTex(d.qs)}, \\qquad q_f = ${qTex(d.qf)}`;
const s3Angle = (d: Ends): number => Math.acos(Math.max(-1, Math.min(1, dot(d.qs, d.qf))));

const theta = defineExercise<Ends, 'angle'>({
  id: 'slerp-theta',
  scene: 'slerp',
  title: { en: 'The angle θ on S³', es: 'El ángulo θ en S³' },
  generate: (rng) => drawEnds(rng, [30, 45, 60, 90, 120, 135], [0.5]),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Give the angle θ of the slerp formula: cos θ = q_s·q_f, the dot product of ℝ⁴ (no short-arc flip).',
        es: 'Dé el ángulo θ de la fórmula de slerp: cos θ = q_s·q_f, el producto escalar de ℝ⁴ (sin cambiar q_f de signo).',
      },
      lang,
    ),
    tex: endsTex(d),
  }),
  answer: { kind: 'angle', unit: 'deg' },
  expected: s3Angle,
  mistakes: [
    mistake('rotation-angle', (d) => 2 * s3Angle(d), {
      en: 'That is 2θ, the rotation angle between the two orientations: θ on S³ is half of it.',
      es: 'Eso es 2θ, el ángulo de giro entre las dos orientaciones: θ en S³ es la mitad.',
    }),
    radiansAsDegreesMistake(s3Angle, ANGLE_TOLERANCE_DEG * DEG),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'q_s·q_f = a0b0 + a1b1 + a2b2 + a3b3; then θ = arccos of it.',
        es: 'q_s·q_f = a0b0 + a1b1 + a2b2 + a3b3; luego θ es su arco coseno.',
      },
      lang,
    ),
  solution: (d) => [
    `q_s\\cdot q_f = ${nTex(dot(d.qs, d.qf))}`,
    `\\theta = \\arccos(${nTex(dot(d.qs, d.qf))}) = ${degTex(s3Angle(d) / DEG)}`,
  ],
});

const shortEnd = (d: Ends): Quat => (dot(d.qs, d.qf) < 0 ? neg(d.qf) : d.qf);

const qt = defineExercise<Ends, 'quaternion'>({
  id: 'slerp-qt',
  scene: 'slerp',
  title: { en: 'q_t at a given t', es: 'q_t en un t dado' },
  generate: (rng) => drawEnds(rng, [45, 60, 90], [1 / 3, 2 / 3, 1 / 4, 3 / 4]),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Compute q_t on the short arc from q_s (t = 0) towards q_f (t = 1), flipping q_f to −q_f if q_s·q_f < 0.',
        es: 'Calcule q_t en el arco corto desde q_s (t = 0) hacia q_f (t = 1), cambiando q_f por −q_f si q_s·q_f < 0.',
      },
      lang,
    ),
    tex: `${endsTex(d)}, \\qquad t = ${nTex(d.t)}`,
  }),
  answer: { kind: 'quaternion', match: 'exact', tolerance: 0.01 },
  expected: (d) => slerp(d.qs, d.qf, d.t),
  mistakes: [
    when(
      (d: Ends) => dot(d.qs, d.qf) < 0,
      mistake<Ends, Quat>('long-arc', (d) => slerp(d.qs, d.qf, d.t, { shortestArc: false }), {
        en: 'That is on the long arc: q_s·q_f < 0, so the short way to the same orientation goes to −q_f.',
        es: 'Eso está en el arco largo: q_s·q_f < 0, así que el camino corto a la misma orientación va a −q_f.',
      }),
    ),
    mistake('swapped-weights', (d) => slerp(d.qs, d.qf, 1 - d.t), {
      en: 'The weights are swapped: α(t) = sin((1 − t)θ)/sin θ multiplies q_s, μ(t) = sin(tθ)/sin θ multiplies q_f.',
      es: 'Los pesos están cambiados: α(t) = sen((1 − t)θ)/sen θ multiplica a q_s, μ(t) = sen(tθ)/sen θ a q_f.',
    }),
    mistake(
      'lerp',
      (d) => {
        const f = shortEnd(d);
        return d.qs.map((x, i) => (1 - d.t) * x + d.t * f[i]) as unknown as Quat;
      },
      {
        en: 'That is (1 − t)q_s + t q_f, the straight chord: it leaves S³ (|q_t| < 1). Slerp’s weights are sin((1 − t)θ)/sin θ and sin(tθ)/sin θ.',
        es: 'Eso es (1 − t)q_s + t q_f, la cuerda recta: sale de S³ (|q_t| < 1). Los pesos de slerp son sen((1 − t)θ)/sen θ y sen(tθ)/sen θ.',
      },
    ),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'cos θ = q_s·q_f (after the flip); q_t = sin((1 − t)θ)/sin θ · q_s + sin(tθ)/sin θ · q_f.',
        es: 'cos θ = q_s·q_f (tras el cambio de signo); q_t = sen((1 − t)θ)/sen θ · q_s + sen(tθ)/sen θ · q_f.',
      },
      lang,
    ),
  solution: (d) => {
    const f = shortEnd(d);
    const th = Math.acos(Math.min(1, dot(d.qs, f)));
    return [
      `q_f' = ${qTex(f)}, \\quad \\cos\\theta = ${nTex(dot(d.qs, f))}, \\quad \\theta = ${degTex(th / DEG)}`,
      `\\alpha = ${nTex(Math.sin((1 - d.t) * th) / Math.sin(th))}, \\quad \\mu = ${nTex(Math.sin(d.t * th) / Math.sin(th))}`,
      `q_t = \\alpha\\,q_s + \\mu\\,q_f' = ${qTex(slerp(d.qs, d.qf, d.t))}`,
    ];
  },
});

const FLIP = [
  { id: 'flip', label: { en: 'Yes: use −q_f', es: 'Sí: usar −q_f' }, tex: '-q_f' },
  { id: 'keep', label: { en: 'No: keep q_f', es: 'No: mantener q_f' }, tex: 'q_f' },
] as const;

const flip = defineExercise<Ends, 'choice'>({
  id: 'slerp-flip',
  scene: 'slerp',
  title: { en: 'Does the short arc need −q_f?', es: '¿Necesita el arco corto −q_f?' },
  generate: (rng) => drawEnds(rng, [30, 45, 60, 120, 135, 150], [0.5]),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'To turn the body the short way from R_{q_s} to R_{q_f}, must slerp run towards −q_f instead of q_f?',
        es: 'Para girar el cuerpo por el camino corto de R_{q_s} a R_{q_f}, ¿debe slerp ir hacia −q_f en lugar de q_f?',
      },
      lang,
    ),
    tex: endsTex(d),
  }),
  answer: { kind: 'choice', options: FLIP },
  expected: (d) => (dot(d.qs, d.qf) < 0 ? 'flip' : 'keep'),
  mistakes: [
    mistake('flip-positive', (d) => (dot(d.qs, d.qf) > 0 ? 'flip' : null), {
      en: 'q_s·q_f > 0: the arc to q_f is already the short one (θ < 90° on S³, a turn of less than 180°).',
      es: 'q_s·q_f > 0: el arco hacia q_f ya es el corto (θ < 90° en S³, un giro de menos de 180°).',
    }),
    mistake('missed-flip', (d) => (dot(d.qs, d.qf) < 0 ? 'keep' : null), {
      en: 'q_s·q_f < 0: the arc to q_f turns the body more than 180°. −q_f is the same orientation and is nearer.',
      es: 'q_s·q_f < 0: el arco hacia q_f gira el cuerpo más de 180°. −q_f es la misma orientación y está más cerca.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Look at the sign of the ℝ⁴ dot product q_s·q_f.',
        es: 'Mire el signo del producto escalar de ℝ⁴ q_s·q_f.',
      },
      lang,
    ),
  solution: (d) => [`q_s\\cdot q_f = ${nTex(dot(d.qs, d.qf))} ${dot(d.qs, d.qf) < 0 ? '< 0' : '> 0'}`],
});

interface Weights {
  readonly thetaDeg: number;
  readonly t: number;
}
const alphaOf = (d: Weights): number => Math.sin((1 - d.t) * d.thetaDeg * DEG) / Math.sin(d.thetaDeg * DEG);
const weightsTex = (d: Weights): string => `\\theta = ${degTex(d.thetaDeg)}, \\qquad t = ${nTex(d.t)}`;

const weight = defineExercise<Weights, 'number'>({
  id: 'slerp-weight',
  scene: 'slerp',
  title: { en: 'q_t ∈ S³, step 1: the weight α(t)', es: 'q_t ∈ S³, paso 1: el peso α(t)' },
  generate: (rng) => ({ thetaDeg: rng.pick([45, 60, 90, 120]), t: rng.pick([1 / 3, 2 / 3, 1 / 4, 3 / 4]) }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Solve the lecture’s linear system cos(tθ) = α + μ cos θ, cos((1 − t)θ) = α cos θ + μ, and give α(t).',
        es: 'Resuelva el sistema lineal del texto cos(tθ) = α + μ cos θ, cos((1 − t)θ) = α cos θ + μ, y dé α(t).',
      },
      lang,
    ),
    tex: weightsTex(d),
  }),
  answer: { kind: 'number', tolerance: 0.005 },
  expected: alphaOf,
  mistakes: [
    mistake('swapped', (d) => Math.sin(d.t * d.thetaDeg * DEG) / Math.sin(d.thetaDeg * DEG), {
      en: 'That is μ(t) = sin(tθ)/sin θ, the weight of q_f. α(t) = sin((1 − t)θ)/sin θ goes with q_s.',
      es: 'Eso es μ(t) = sen(tθ)/sen θ, el peso de q_f. α(t) = sen((1 − t)θ)/sen θ acompaña a q_s.',
    }),
    mistake('linear', (d) => 1 - d.t, {
      en: 'That is 1 − t, the weight of a straight line: the system’s solution is α = sin((1 − t)θ)/sin θ.',
      es: 'Eso es 1 − t, el peso de una recta: la solución del sistema es α = sen((1 − t)θ)/sen θ.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Cramer’s rule: the determinant is 1 − cos²θ = sin²θ.',
        es: 'Regla de Cramer: el determinante es 1 − cos²θ = sen²θ.',
      },
      lang,
    ),
  solution: (d, lang) => {
    const sin = sinName(lang);
    return [
      `\\alpha = \\frac{\\cos t\\theta - \\cos\\theta\\cos(1-t)\\theta}{${sin}^2\\theta} = \\frac{${sin}((1-t)\\theta)}{${sin}\\theta}`,
      `\\alpha = \\frac{${sin}(${degTex((1 - d.t) * d.thetaDeg)})}{${sin}(${degTex(d.thetaDeg)})} = ${nTex(alphaOf(d))}`,
    ];
  },
});

const IDENTITY = [
  {
    id: 'sine-sum',
    label: { en: 'sin a cos b + cos a sin b = sin(a + b)', es: 'sen a cos b + cos a sen b = sen(a + b)' },
  },
  { id: 'pythagoras', label: { en: 'sin²a + cos²a = 1', es: 'sen²a + cos²a = 1' } },
  { id: 'double', label: { en: 'sin 2a = 2 sin a cos a', es: 'sen 2a = 2 sen a cos a' } },
] as const;

const identity = defineExercise<Weights, 'choice'>({
  id: 'slerp-unit',
  scene: 'slerp',
  title: { en: 'q_t ∈ S³, step 2: the identity', es: 'q_t ∈ S³, paso 2: la identidad' },
  generate: (rng) => ({ thetaDeg: rng.pick([45, 60, 90, 120]), t: rng.pick([1 / 3, 2 / 3, 1 / 4, 3 / 4]) }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'With q_s·q_t = cos(tθ) and q_f·q_t = cos((1 − t)θ), |q_t|² = α cos(tθ) + μ cos((1 − t)θ). Which identity makes it sin θ/sin θ = 1?',
        es: 'Con q_s·q_t = cos(tθ) y q_f·q_t = cos((1 − t)θ), |q_t|² = α cos(tθ) + μ cos((1 − t)θ). ¿Qué identidad lo convierte en sen θ/sen θ = 1?',
      },
      lang,
    ),
    tex: `|q_t|^2 = \\frac{\\sin((1-t)\\theta)\\cos(t\\theta) + \\sin(t\\theta)\\cos((1-t)\\theta)}{\\sin\\theta}, \\quad ${weightsTex(d)}`,
  }),
  answer: { kind: 'choice', options: IDENTITY },
  expected: () => 'sine-sum',
  mistakes: [
    mistake('pythagoras', () => 'pythagoras', {
      en: 'There are no squares in the numerator: it is sin a cos b + cos a sin b with a = (1 − t)θ, b = tθ, and a + b = θ.',
      es: 'En el numerador no hay cuadrados: es sen a cos b + cos a sen b con a = (1 − t)θ, b = tθ, y a + b = θ.',
    }),
    mistake('double', () => 'double', {
      en: 'The two angles differ, (1 − t)θ and tθ: the sine of a sum, not of a double angle.',
      es: 'Los dos ángulos son distintos, (1 − t)θ y tθ: el seno de una suma, no de un ángulo doble.',
    }),
  ],
  hint: (_d, lang) =>
    say({ en: 'Add the two angles (1 − t)θ and tθ.', es: 'Sume los dos ángulos (1 − t)θ y tθ.' }, lang),
  solution: (d, lang) => {
    const sin = sinName(lang);
    return [
      `${sin}((1-t)\\theta)\\cos(t\\theta) + \\cos((1-t)\\theta)\\,${sin}(t\\theta) = ${sin}\\theta`,
      `|q_t|^2 = \\frac{${sin}\\theta}{${sin}\\theta} = 1 \\quad (\\theta = ${degTex(d.thetaDeg)})`,
    ];
  },
});

const turned = defineExercise<Weights, 'angle'>({
  id: 'slerp-turned',
  scene: 'slerp',
  title: { en: 'How far the body has turned', es: 'Cuánto ha girado el cuerpo' },
  generate: (rng) => ({ thetaDeg: rng.pick([30, 45, 60, 75]), t: rng.pick([1 / 3, 2 / 3, 1 / 4, 3 / 4]) }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Slerp runs at constant speed along an arc of angle θ on S³. By what angle has the body turned from R_{q_s} to R_{q_t}?',
        es: 'Slerp recorre a velocidad constante un arco de ángulo θ en S³. ¿Qué ángulo ha girado el cuerpo de R_{q_s} a R_{q_t}?',
      },
      lang,
    ),
    tex: weightsTex(d),
  }),
  answer: { kind: 'angle', unit: 'deg' },
  expected: (d) => 2 * d.t * d.thetaDeg * DEG,
  mistakes: [
    mistake('s3-angle', (d) => d.t * d.thetaDeg * DEG, {
      en: 'tθ is the angle on S³; the body turns twice as much: q = (cos φ/2, …) turns by φ.',
      es: 'tθ es el ángulo en S³; el cuerpo gira el doble: q = (cos φ/2, …) gira φ.',
    }),
    mistake('from-end', (d) => 2 * (1 - d.t) * d.thetaDeg * DEG, {
      en: 'That is the turn still left, from R_{q_t} to R_{q_f}: at t the body has done the share t of 2θ.',
      es: 'Eso es el giro que falta, de R_{q_t} a R_{q_f}: en t el cuerpo ha hecho la fracción t de 2θ.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'q_s·q_t = cos(tθ): the S³ angle from q_s to q_t is tθ.',
        es: 'q_s·q_t = cos(tθ): el ángulo en S³ de q_s a q_t es tθ.',
      },
      lang,
    ),
  solution: (d) => [
    `q_s\\cdot q_t = \\cos(t\\theta), \\quad t\\theta = ${degTex(d.t * d.thetaDeg)}`,
    `2t\\theta = ${degTex(2 * d.t * d.thetaDeg)}`,
  ],
});

export const EXERCISES = [theta, qt, flip, weight, identity, turned];
