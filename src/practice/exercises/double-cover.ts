/**
 * The double-cover scene's exercises (Lecture 2.2: rotations are the classes {q, −q}; SO(3) ≅
 * S³/{±1}): the other quaternion of a rotation, where q is after a turn, which loops shrink (the
 * belt trick), the angle of a quaternion, and a given quaternion set with the axis and angle
 * controls (answered by the handles: the sign of q counts).
 */
import { beltUntwistable, polarQuatDeg } from '../../math/double-cover';
import { conj } from '../../math/quat';
import type { Quat, Vec3 } from '../../math/types';
import { COORDINATE_AXES, drawAxis, drawRotation, NICE_AXES } from '../draw';
import { defineExercise } from '../exercise';
import { maxDiff } from '../kind';
import { ANGLE_TOLERANCE_DEG, ANGLE_TOLERANCE_RAD } from '../kind-angle';
import { degreesAsRadiansMistake, mistake, negatedMistake, radiansAsDegreesMistake, when } from '../mistakes';
import { paramNumber, paramVec3 } from '../scene-params';
import { say } from '../strings';
import { degTex, nTex, qTex, vTex } from '../tex';
import type { SceneParams } from '../types';

const DEG = Math.PI / 180;
const neg = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];

interface OneQ {
  readonly q: Quat;
}

const other = defineExercise<OneQ, 'quaternion'>({
  id: 'double-cover-other',
  scene: 'double-cover',
  title: { en: 'The other quaternion of a rotation', es: 'El otro cuaternión de un giro' },
  generate: (rng) => ({ q: drawRotation(rng).q }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Exactly two unit quaternions give the rotation R_q. One is q; give the other one.',
        es: 'Exactamente dos cuaterniones unitarios dan el giro R_q. Uno es q; dé el otro.',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}`,
  }),
  answer: { kind: 'quaternion', match: 'exact' },
  expected: (d) => neg(d.q),
  mistakes: [
    mistake('same', (d) => d.q, {
      en: 'That is q itself. The other one is its antipode on S³: R_{−q}(x) = (−q) x (−q)⁻¹ = q x q⁻¹.',
      es: 'Ese es el propio q. El otro es su antípoda en S³: R_{−q}(x) = (−q) x (−q)⁻¹ = q x q⁻¹.',
    }),
    mistake('inverse', (d) => conj(d.q), {
      en: 'That is q̄, the inverse rotation (it turns back). The same rotation comes from −q: the angle 2π − θ about −u.',
      es: 'Eso es q̄, el giro inverso (gira hacia atrás). El mismo giro lo da −q: el ángulo 2π − θ en torno a −u.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Observation (b): R_{λq} = R_q for every real λ ≠ 0. Which λ keeps |λq| = 1?',
        es: 'Observación (b): R_{λq} = R_q para todo λ real no nulo. ¿Qué λ mantiene |λq| = 1?',
      },
      lang,
    ),
  solution: (d) => [
    'R_{\\lambda q} = R_q, \\quad |\\lambda q| = 1 \\iff \\lambda = \\pm 1',
    `-q = ${qTex(neg(d.q))}`,
  ],
});

interface Turn {
  readonly axis: Vec3;
  readonly angleDeg: number;
}

const after = defineExercise<Turn, 'quaternion'>({
  id: 'double-cover-after-turn',
  scene: 'double-cover',
  title: { en: 'Where q is after a turn', es: 'Dónde está q tras un giro' },
  generate: (rng) => ({
    axis: drawAxis(rng, COORDINATE_AXES),
    angleDeg: rng.pick([180, 270, 360, 450, 540, 630]),
  }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'The body turns steadily about u, from 0 to the angle α, and its quaternion moves continuously from q = 1. Where is q at the end?',
        es: 'El cuerpo gira de forma continua en torno a u, de 0 al ángulo α, y su cuaternión se mueve continuamente desde q = 1. ¿Dónde está q al final?',
      },
      lang,
    ),
    tex: `\\mathbf{u} = ${vTex(d.axis)}, \\qquad \\alpha = ${degTex(d.angleDeg)}`,
  }),
  answer: { kind: 'quaternion', match: 'exact' },
  expected: (d) => polarQuatDeg(d.axis, d.angleDeg),
  mistakes: [
    negatedMistake((d: Turn) => polarQuatDeg(d.axis, d.angleDeg), {
      en: 'That is −q: the same rotation, but the path on S³ has gone the other way round. q(α) = (cos α/2, sin α/2 u): at 360° it is −1.',
      es: 'Eso es −q: el mismo giro, pero el camino en S³ ha ido al otro lado. q(α) = (cos α/2, sen α/2 u): en 360° vale −1.',
    }),
    mistake('full-angle', (d) => polarQuatDeg(d.axis, 2 * d.angleDeg), {
      en: 'That uses the whole angle: q(α) = (cos α/2, sin α/2 u) has the half angle, so q goes once round S³ in 720°.',
      es: 'Eso usa el ángulo entero: q(α) = (cos α/2, sen α/2 u) lleva el ángulo mitad, así que q da una vuelta a S³ en 720°.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Put α/2 into the polar form q = (cos α/2, sin α/2 u).',
        es: 'Ponga α/2 en la forma polar q = (cos α/2, sen α/2 u).',
      },
      lang,
    ),
  solution: (d) => [
    `q(\\alpha) = (\\cos\\tfrac{\\alpha}{2},\\; \\sin\\tfrac{\\alpha}{2}\\,\\mathbf{u}), \\quad \\tfrac{\\alpha}{2} = ${degTex(d.angleDeg / 2)}`,
    `q = ${qTex(polarQuatDeg(d.axis, d.angleDeg))}`,
  ],
});

const SHRINK = [
  { id: 'yes', label: { en: 'Yes, it can be shrunk', es: 'Sí, se puede contraer' } },
  { id: 'no', label: { en: 'No, it cannot', es: 'No, no se puede' } },
] as const;

const shrink = defineExercise<Turn, 'choice'>({
  id: 'double-cover-shrink',
  scene: 'double-cover',
  title: { en: 'Which loop can be shrunk?', es: '¿Qué lazo se puede contraer?' },
  generate: (rng) => ({ axis: drawAxis(rng, COORDINATE_AXES), angleDeg: rng.pick([360, 720, 1080, 1440]) }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'A body turns about u by the angle α and is back where it started: a closed loop of rotations. Can the loop be shrunk to the constant one without breaking it (can the belt be untwisted)?',
        es: 'Un cuerpo gira en torno a u el ángulo α y vuelve a su posición: un lazo cerrado de giros. ¿Se puede contraer el lazo al constante sin romperlo (se puede destorcer el cinturón)?',
      },
      lang,
    ),
    tex: `\\alpha = ${degTex(d.angleDeg)}`,
  }),
  answer: { kind: 'choice', options: SHRINK },
  expected: (d) => (beltUntwistable(d.angleDeg) ? 'yes' : 'no'),
  mistakes: [
    mistake('back-is-enough', (d) => (beltUntwistable(d.angleDeg) ? null : 'yes'), {
      en: 'The body is back, but its quaternion went from 1 to −1: the lift to S³ does not close, and such a loop cannot shrink. Only whole multiples of 720° can.',
      es: 'El cuerpo ha vuelto, pero su cuaternión fue de 1 a −1: el levantamiento a S³ no se cierra y ese lazo no se contrae. Solo los múltiplos enteros de 720° se contraen.',
    }),
    mistake('missed-shrink', (d) => (beltUntwistable(d.angleDeg) ? 'no' : null), {
      en: 'Here q goes from 1 back to 1: a closed loop on S³, which is simply connected, so it shrinks (the belt untwists).',
      es: 'Aquí q va de 1 a 1: un lazo cerrado en S³, que es simplemente conexa, así que se contrae (el cinturón se destuerce).',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Follow q = (cos α/2, sin α/2 u) along the turn: does it end at 1 or at −1?',
        es: 'Siga q = (cos α/2, sen α/2 u) a lo largo del giro: ¿acaba en 1 o en −1?',
      },
      lang,
    ),
  solution: (d) => [
    `q(\\alpha) = (\\cos ${degTex(d.angleDeg / 2)},\\; \\dots) = ${nTex(Math.round(Math.cos((d.angleDeg * DEG) / 2)))}`,
    '\\pi_1(SO(3)) = \\mathbb{Z}/2',
  ],
});

interface Angled {
  readonly axis: Vec3;
  readonly angleDeg: number;
  readonly unit: 'deg' | 'rad';
}
const angleRadOf = (d: Angled): number => d.angleDeg * DEG;

const angleEx = defineExercise<Angled, 'angle'>({
  id: 'double-cover-angle',
  scene: 'double-cover',
  title: { en: 'The angle of a quaternion', es: 'El ángulo de un cuaternión' },
  generate: (rng) => ({
    axis: drawAxis(rng, NICE_AXES),
    angleDeg: rng.pick([60, 90, 120, 240, 270, 300]),
    unit: rng.pick(['deg', 'rad'] as const),
  }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'q = (cos θ/2, sin θ/2 u) with the unit axis u below. Give the rotation angle θ of R_q about u.',
        es: 'q = (cos θ/2, sen θ/2 u) con el eje unitario u de abajo. Dé el ángulo θ del giro R_q en torno a u.',
      },
      lang,
    ),
    tex: `q = ${qTex(polarQuatDeg(d.axis, d.angleDeg))}, \\qquad \\mathbf{u} = ${vTex(d.axis)}`,
  }),
  answer: { kind: 'angle', unit: 'deg', modulo: true },
  answerFor: (d) => ({ kind: 'angle', unit: d.unit, modulo: true }),
  expected: angleRadOf,
  mistakes: [
    mistake('half-angle', (d) => angleRadOf(d) / 2, {
      en: 'That is θ/2: a0 = cos θ/2, so θ = 2 arccos a0.',
      es: 'Eso es θ/2: a0 = cos θ/2, luego θ = 2 arccos a0.',
    }),
    when((d) => d.unit === 'deg', radiansAsDegreesMistake(angleRadOf, ANGLE_TOLERANCE_DEG * DEG)),
    when((d) => d.unit === 'rad', degreesAsRadiansMistake(angleRadOf, ANGLE_TOLERANCE_RAD)),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Compare a0 with cos θ/2 and the vector part with sin θ/2 u (the sign of sin θ/2 matters).',
        es: 'Compare a0 con cos θ/2 y la parte vectorial con sen θ/2 u (el signo de sen θ/2 importa).',
      },
      lang,
    ),
  solution: (d) => [
    `\\cos\\tfrac{\\theta}{2} = ${nTex(Math.cos(angleRadOf(d) / 2))}, \\quad \\sin\\tfrac{\\theta}{2} = ${nTex(Math.sin(angleRadOf(d) / 2))}`,
    `\\theta = ${degTex(d.angleDeg)}`,
  ],
});

const makeTol = 0.01;
const controlsQuat = (p: SceneParams): Quat | null => {
  const axis = paramVec3(p, 'axis');
  const angle = paramNumber(p, 'angle');
  return axis && angle !== null ? polarQuatDeg(axis, angle) : null;
};
const nearQ = (p: SceneParams, q: Quat): boolean => {
  const r = controlsQuat(p);
  return r !== null && maxDiff(r, q) <= makeTol;
};
const controls = (axis: Vec3, angle: number): SceneParams => ({ axis: [...axis], angle });

const make = defineExercise<Turn, 'scene-state'>({
  id: 'double-cover-make',
  scene: 'double-cover',
  title: { en: 'Set this very quaternion', es: 'Ponga este mismo cuaternión' },
  generate: (rng) => {
    const r = drawRotation(rng);
    const deg = Math.round(r.angleRad / DEG);
    return { axis: r.axis, angleDeg: rng.next() < 0.5 ? deg : deg + 360 };
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Set the axis and the angle (0° to 720°) so that the scene’s quaternion is exactly q, sign included.',
        es: 'Ajuste el eje y el ángulo (de 0° a 720°) para que el cuaternión de la escena sea exactamente q, signo incluido.',
      },
      lang,
    ),
    tex: `q = ${qTex(polarQuatDeg(d.axis, d.angleDeg))}`,
  }),
  answer: {
    kind: 'scene-state',
    params: ['axis', 'angle'],
    tolerance: makeTol,
    note: {
      en: 'It counts within {tol} in each component of q.',
      es: 'Cuenta con un margen de {tol} en cada componente de q.',
    },
  },
  check: (d, p) => {
    const ok = nearQ(p, polarQuatDeg(d.axis, d.angleDeg));
    return { correct: ok, score: ok ? 1 : 0 };
  },
  accepted: (d) => [
    controls(d.axis, d.angleDeg),
    controls([-d.axis[0], -d.axis[1], -d.axis[2]], 720 - d.angleDeg),
  ],
  mistakes: [
    {
      key: 'other-sheet',
      wrong: (d) => controls(d.axis, (d.angleDeg + 360) % 720),
      detect: (d, p) => nearQ(p, neg(polarQuatDeg(d.axis, d.angleDeg))),
      feedback: {
        en: 'The body is right, but the quaternion is −q: add or take away 360°, which moves q to its antipode.',
        es: 'El cuerpo está bien, pero el cuaternión es −q: sume o reste 360°, que lleva q a su antípoda.',
      },
    },
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'From a0 = cos θ/2 read θ/2 in [0°, 360°]: then θ lies in [0°, 720°].',
        es: 'De a0 = cos θ/2 lea θ/2 en [0°, 360°]: así θ queda en [0°, 720°].',
      },
      lang,
    ),
  solution: (d) => [
    `\\mathbf{u} = ${vTex(d.axis)}, \\quad \\theta = ${degTex(d.angleDeg)}`,
    `(\\cos\\tfrac{\\theta}{2},\\; \\sin\\tfrac{\\theta}{2}\\,\\mathbf{u}) = ${qTex(polarQuatDeg(d.axis, d.angleDeg))}`,
  ],
});

export const EXERCISES = [other, after, shrink, angleEx, make];
