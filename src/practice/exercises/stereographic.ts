/**
 * The stereographic scene's exercises (Lecture 2.1's remark, docs/lecture-notes.md item 2.1 and
 * §3.11): S¹ → ℝ, the Möbius coefficient b of a rotation, the image of a point, a fixed point (the
 * image of the axis), and the projection S³ → ℝ³ from −1. The projection S² → ℂ is from N = (0, 0, 1):
 * p(x) = (x₁ + i x₂)/(1 − x₃); M_q(z) = (az + b)/(−b̄z + ā), a = a0 + a3 i, b = −a2 + a1 i.
 */
import type { Complex } from '../../math/complex';
import { mobiusApply, mobiusOfQuat } from '../../math/mobius';
import { conj } from '../../math/quat';
import { stereographic, stereographicS1, stereographicS2 } from '../../math/stereographic';
import type { Quat, Vec3 } from '../../math/types';
import { drawRotation, NICE_AXES } from '../draw';
import { defineExercise } from '../exercise';
import { maxDiff } from '../kind';
import { mistake } from '../mistakes';
import { say } from '../strings';
import { cTex, degTex, nTex, qTex, vTex } from '../tex';

const DEG = Math.PI / 180;
const TOL = 0.005;
const bOf = (q: Quat): Complex => [-q[2], q[1]];
const aOf = (q: Quat): Complex => [q[0], q[3]];
const mobiusTex = 'M_q(z) = \\frac{a z + b}{-\\overline{b} z + \\overline{a}}';

interface OneQ {
  readonly q: Quat;
}

const coefficient = defineExercise<OneQ, 'complex'>({
  id: 'stereographic-mobius',
  scene: 'stereographic',
  title: { en: 'The Möbius map of a rotation', es: 'La transformación de Möbius de un giro' },
  generate: (rng) => ({ q: drawRotation(rng).q }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Seen through the projection from N, R_q is the Möbius map below, with a = a0 + a3 i. Give the coefficient b.',
        es: 'Vista a través de la proyección desde N, R_q es la transformación de Möbius de abajo, con a = a0 + a3 i. Dé el coeficiente b.',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}, \\qquad ${mobiusTex}, \\quad a = ${cTex(aOf(d.q))}`,
  }),
  answer: { kind: 'complex' },
  expected: (d) => bOf(d.q),
  mistakes: [
    mistake('inverse', (d) => bOf(conj(d.q)), {
      en: 'That is the b of q̄, the inverse rotation (M_q̄ = M_q⁻¹): b = −a2 + a1 i.',
      es: 'Ese es el b de q̄, el giro inverso (M_q̄ = M_q⁻¹): b = −a2 + a1 i.',
    }),
    mistake(
      'conjugate',
      (d) => {
        const b = bOf(d.q);
        return [b[0], -b[1]];
      },
      {
        en: 'That is b̄, the conjugate: b = −a2 + a1 i (and the lower-left entry is −b̄).',
        es: 'Eso es b̄, el conjugado: b = −a2 + a1 i (y la entrada de abajo a la izquierda es −b̄).',
      },
    ),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Write q = z + w j with z = a0 + a3 k and w = a2 − a1 k; read k as i. The matrix is [[z, −w], [w̄, z̄]].',
        es: 'Escriba q = z + w j con z = a0 + a3 k y w = a2 − a1 k; lea k como i. La matriz es [[z, −w], [w̄, z̄]].',
      },
      lang,
    ),
  solution: (d) => [`a = a_0 + a_3 i = ${cTex(aOf(d.q))}`, `b = -a_2 + a_1 i = ${cTex(bOf(d.q))}`, mobiusTex],
});

interface Image {
  readonly q: Quat;
  readonly z: Complex;
}
const imageOf = (q: Quat, z: Complex): Complex | null => mobiusApply(mobiusOfQuat(q), z);

const image = defineExercise<Image, 'complex'>({
  id: 'stereographic-image',
  scene: 'stereographic',
  title: { en: 'The image of a point', es: 'La imagen de un punto' },
  generate: (rng) => ({
    q: drawRotation(rng).q,
    z: rng.pick<Complex>([
      [0, 0],
      [1, 0],
      [-1, 0],
      [0, 1],
      [0, -1],
      [1, 1],
      [2, 0],
    ]),
  }),
  degenerate: (d) => {
    const w = imageOf(d.q, d.z);
    return w === null || Math.hypot(w[0], w[1]) > 8 ? 'the image is at or near ∞' : null;
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Give the image M_q(z) of the point z of ℂ under the Möbius map of R_q.',
        es: 'Dé la imagen M_q(z) del punto z de ℂ por la transformación de Möbius de R_q.',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}, \\qquad z = ${cTex(d.z)}, \\qquad ${mobiusTex}`,
  }),
  answer: { kind: 'complex' },
  expected: (d) => imageOf(d.q, d.z) as Complex,
  mistakes: [
    mistake('inverse', (d) => imageOf(conj(d.q), d.z), {
      en: 'That is M_q̄(z), the image under the inverse rotation: check the signs of b and of −b̄.',
      es: 'Eso es M_q̄(z), la imagen por el giro inverso: revise los signos de b y de −b̄.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'a = a0 + a3 i, b = −a2 + a1 i; then compute (az + b)/(−b̄z + ā).',
        es: 'a = a0 + a3 i, b = −a2 + a1 i; luego calcule (az + b)/(−b̄z + ā).',
      },
      lang,
    ),
  solution: (d) => [
    `a = ${cTex(aOf(d.q))}, \\quad b = ${cTex(bOf(d.q))}`,
    `M_q(${cTex(d.z)}) = ${cTex(imageOf(d.q, d.z) as Complex)}`,
  ],
});

interface Axis {
  readonly axis: Vec3;
  readonly q: Quat;
}
const TILTED: readonly Vec3[] = NICE_AXES.filter(
  (u) => Math.abs(u[2]) > 1e-9 && Math.hypot(u[0], u[1]) > 1e-9,
);
const fromSouth = (u: Vec3): Complex => [u[0] / (1 + u[2]), u[1] / (1 + u[2])];
const minus = (u: Vec3): Vec3 => [-u[0], -u[1], -u[2]];
const near = (a: Complex, b: Complex): boolean => maxDiff(a, b) <= TOL;

const fixed = defineExercise<Axis, 'complex'>({
  id: 'stereographic-fixed',
  scene: 'stereographic',
  title: { en: 'A fixed point of the Möbius map', es: 'Un punto fijo de la transformación de Möbius' },
  generate: (rng) => {
    const r = drawRotation(rng, 'nice', [90, 120, 180, 240, 270], TILTED);
    return { axis: r.axis, q: r.q };
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'The Möbius map of R_q fixes two points of ℂ. Give one of them.',
        es: 'La transformación de Möbius de R_q deja fijos dos puntos de ℂ. Dé uno de ellos.',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}, \\qquad p(\\mathbf{x}) = \\frac{x_1 + i x_2}{1 - x_3}`,
  }),
  answer: { kind: 'complex' },
  check: (d, z) => {
    const ok = d && [d.axis, minus(d.axis)].some((u) => near(z, stereographicS2(u) as Complex));
    return { correct: ok, score: ok ? 1 : 0 };
  },
  accepted: (d) => [stereographicS2(d.axis) as Complex, stereographicS2(minus(d.axis)) as Complex],
  mistakes: [
    {
      key: 'south-pole',
      wrong: (d) => fromSouth(d.axis),
      detect: (d, z) => near(z, fromSouth(d.axis)) || near(z, fromSouth(minus(d.axis))),
      feedback: {
        en: 'That projects the axis from the south pole, (x₁ + i x₂)/(1 + x₃): this scene projects from N, p(x) = (x₁ + i x₂)/(1 − x₃).',
        es: 'Eso proyecta el eje desde el polo sur, (x₁ + i x₂)/(1 + x₃): esta escena proyecta desde N, p(x) = (x₁ + i x₂)/(1 − x₃).',
      },
    },
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'The rotation fixes the two points ±u of its axis on S²; the map fixes their images.',
        es: 'El giro deja fijos los dos puntos ±u de su eje en S²; la transformación deja fijas sus imágenes.',
      },
      lang,
    ),
  solution: (d) => [
    `\\mathbf{u} = ${vTex(d.axis)}`,
    `p(\\mathbf{u}) = ${cTex(stereographicS2(d.axis) as Complex)}, \\qquad p(-\\mathbf{u}) = ${cTex(stereographicS2(minus(d.axis)) as Complex)}`,
  ],
});

const projectQ = (q: Quat): Vec3 => stereographic(q) as Vec3;

const project = defineExercise<OneQ, 'vector'>({
  id: 'stereographic-project',
  scene: 'stereographic',
  title: { en: 'S³ → ℝ³ from −1', es: 'S³ → ℝ³ desde −1' },
  generate: (rng) => ({ q: drawRotation(rng, 'nice', [60, 90, 120, 240, 270, 300]).q }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Project the unit quaternion q = (a0, x) from the pole −1 onto the hyperplane a0 = 0: give p(q).',
        es: 'Proyecte el cuaternión unitario q = (a0, x) desde el polo −1 sobre el hiperplano a0 = 0: dé p(q).',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}`,
  }),
  answer: { kind: 'vector' },
  expected: (d) => projectQ(d.q),
  mistakes: [
    mistake(
      'wrong-pole',
      (d) => {
        const k = 1 / (1 - d.q[0]);
        return [d.q[1] * k, d.q[2] * k, d.q[3] * k];
      },
      {
        en: 'That projects from +1, x/(1 − a0): the pole here is −1, so p(q) = x/(1 + a0).',
        es: 'Eso proyecta desde +1, x/(1 − a0): aquí el polo es −1, luego p(q) = x/(1 + a0).',
      },
    ),
    mistake('antipode', (d) => projectQ([-d.q[0], -d.q[1], -d.q[2], -d.q[3]]), {
      en: 'That is p(−q), the other point over the same rotation: p(−q) = −p(q)/|p(q)|².',
      es: 'Eso es p(−q), el otro punto sobre el mismo giro: p(−q) = −p(q)/|p(q)|².',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'The line from −1 = (−1, 0) through (a0, x) meets a0 = 0 at x/(1 + a0).',
        es: 'La recta de −1 = (−1, 0) por (a0, x) corta a0 = 0 en x/(1 + a0).',
      },
      lang,
    ),
  solution: (d) => [
    'p(q) = \\frac{\\mathbf{x}}{1 + a_0} = \\tan\\tfrac{\\theta}{4}\\,\\mathbf{u}',
    `1 + a_0 = ${nTex(1 + d.q[0])}, \\qquad p(q) = ${vTex(projectQ(d.q))}`,
  ],
});

interface Circle {
  readonly angleDeg: number;
}
const circleImage = (d: Circle): number =>
  stereographicS1(Math.cos(d.angleDeg * DEG), Math.sin(d.angleDeg * DEG)) as number;

const circle = defineExercise<Circle, 'number'>({
  id: 'stereographic-circle',
  scene: 'stereographic',
  title: { en: 'S¹ → ℝ', es: 'S¹ → ℝ' },
  generate: (rng) => ({ angleDeg: rng.pick([-150, -120, -90, -60, -30, 0, 30, 60, 120, 150, 180]) }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Project the point (cos α, sin α) of S¹ from N = (0, 1) onto the line x₂ = 0: give p.',
        es: 'Proyecte el punto (cos α, sen α) de S¹ desde N = (0, 1) sobre la recta x₂ = 0: dé p.',
      },
      lang,
    ),
    tex: `\\alpha = ${degTex(d.angleDeg)}`,
  }),
  answer: { kind: 'number' },
  expected: circleImage,
  mistakes: [
    mistake('wrong-pole', (d) => Math.cos(d.angleDeg * DEG) / (1 + Math.sin(d.angleDeg * DEG)), {
      en: 'That projects from the south pole (0, −1): from N it is p = x₁/(1 − x₂).',
      es: 'Eso proyecta desde el polo sur (0, −1): desde N es p = x₁/(1 − x₂).',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'The line from N through (x₁, x₂) meets x₂ = 0 at x₁/(1 − x₂).',
        es: 'La recta de N por (x₁, x₂) corta x₂ = 0 en x₁/(1 − x₂).',
      },
      lang,
    ),
  solution: (d) => [
    'p(x_1, x_2) = \\frac{x_1}{1 - x_2}',
    `p = \\frac{${nTex(Math.cos(d.angleDeg * DEG))}}{1 - (${nTex(Math.sin(d.angleDeg * DEG))})} = ${nTex(circleImage(d))}`,
  ],
});

export const EXERCISES = [circle, coefficient, image, fixed, project];
