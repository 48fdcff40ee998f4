/**
 * The reflections scene's exercises (Lecture 2.1 d–g): S_n(x) = −n x n̄ (exercise 2.1 e), the
 * reflection in x·n = d (the printed formula corrected), the rotation of two planes as a quaternion,
 * and a rotation and a translation made with the scene's two planes (answered by the handles).
 */
import { perpendicularTowards } from '../../math/double-cover';
import { translationMatrix } from '../../math/mat';
import { conj, fromAxisAngle, mul, rotate } from '../../math/quat';
import { rotationMatrix4 } from '../../math/quat-matrix';
import { composeReflections, reflectPoint } from '../../math/reflection';
import type { Quat, Vec3 } from '../../math/types';
import { vec3Cross, vec3Dot, vec3Scale } from '../../math/vec3';
import {
  COORDINATE_AXES,
  drawAxis,
  drawNormals,
  drawRotation,
  drawVector,
  NICE_ANGLES_NO_HALF_TURN_DEG,
} from '../draw';
import { defineExercise } from '../exercise';
import { maxDiff } from '../kind';
import { lostMinusMistake, mistake } from '../mistakes';
import { paramNumber, paramVec3 } from '../scene-params';
import { say } from '../strings';
import { degTex, nTex, qTex, vTex } from '../tex';
import type { SceneParams, Text } from '../types';

interface NX {
  readonly n: Vec3;
  readonly x: Vec3;
}

const reflect = defineExercise<NX, 'vector'>({
  id: 'reflections-reflect',
  scene: 'reflections',
  title: { en: 'S_n(x) = −n x n̄ (exercise 2.1 e)', es: 'S_n(x) = −n x n̄ (ejercicio 2.1 e)' },
  generate: (rng) => ({ n: drawAxis(rng), x: drawVector(rng) }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'n = (0, n) is a pure unit quaternion and x = (0, x). Compute S_n(x) = −n x n̄, the reflection of x in the plane x·n = 0.',
        es: 'n = (0, n) es un cuaternión puro unitario y x = (0, x). Calcule S_n(x) = −n x n̄, la reflexión de x en el plano x·n = 0.',
      },
      lang,
    ),
    tex: `\\mathbf{n} = ${vTex(d.n)}, \\qquad \\mathbf{x} = ${vTex(d.x)}`,
  }),
  answer: { kind: 'vector' },
  expected: (d) => reflectPoint({ normal: d.n, offset: 0 }, d.x),
  mistakes: [
    lostMinusMistake((d) => [d.n, d.x]),
    mistake(
      'added-normal',
      (d) => {
        const k = 2 * vec3Dot(d.x, d.n);
        return [d.x[0] + k * d.n[0], d.x[1] + k * d.n[1], d.x[2] + k * d.n[2]];
      },
      {
        en: 'That is x + 2(x·n)n: the reflection takes the normal component away twice, S_n(x) = x − 2(x·n)n.',
        es: 'Eso es x + 2(x·n)n: la reflexión resta dos veces la componente normal, S_n(x) = x − 2(x·n)n.',
      },
    ),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'For a pure unit n, n̄ = −n, so −n x n̄ = n x n. Compute n x first. Check: the answer is x − 2(x·n)n.',
        es: 'Para n puro unitario, n̄ = −n, luego −n x n̄ = n x n. Calcule primero n x. Compruebe: la respuesta es x − 2(x·n)n.',
      },
      lang,
    ),
  solution: (d) => {
    const nq: Quat = [0, ...d.n];
    const xq: Quat = [0, ...d.x];
    return [
      `n\\,x = ${qTex(mul(nq, xq))}`,
      `S_n(x) = -n\\,x\\,\\overline{n} = n\\,x\\,n = ${qTex(mul(mul(nq, xq), nq))}`,
      `\\mathbf{x} - 2(\\mathbf{x}\\cdot\\mathbf{n})\\,\\mathbf{n} = ${vTex(reflectPoint({ normal: d.n, offset: 0 }, d.x))}`,
    ];
  },
});

interface Affine {
  readonly n: Vec3;
  readonly d: number;
  readonly x: Vec3;
}
const affineImage = (a: Affine, k: (dist: number, xn: number) => number): Vec3 => {
  const c = 2 * k(a.d, vec3Dot(a.x, a.n));
  return [a.x[0] + c * a.n[0], a.x[1] + c * a.n[1], a.x[2] + c * a.n[2]];
};

const affine = defineExercise<Affine, 'vector'>({
  id: 'reflections-affine',
  scene: 'reflections',
  title: { en: 'The reflection in x·n = d', es: 'La reflexión en x·n = d' },
  generate: (rng) => ({
    n: drawAxis(rng, COORDINATE_AXES),
    d: rng.pick([-2, -1, -0.5, 0.5, 1, 2]),
    x: drawVector(rng),
  }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Reflect the point x in the plane x·n = d (n a unit normal).',
        es: 'Refleje el punto x en el plano x·n = d (n es una normal unitaria).',
      },
      lang,
    ),
    tex: `\\mathbf{n} = ${vTex(d.n)}, \\quad d = ${nTex(d.d)}, \\quad \\mathbf{x} = ${vTex(d.x)}`,
  }),
  answer: { kind: 'vector' },
  expected: (a) => affineImage(a, (dist, xn) => dist - xn),
  mistakes: [
    mistake('printed-formula', (a) => affineImage(a, (dist, xn) => dist * xn), {
      en: 'That reads the printed S_n(x) = x + 2(d x·n)n, which drops a minus sign: the reflection is x + 2(d − x·n)n.',
      es: 'Eso lee la fórmula impresa S_n(x) = x + 2(d x·n)n, a la que le falta un signo menos: la reflexión es x + 2(d − x·n)n.',
    }),
    mistake('through-origin', (a) => affineImage(a, (_dist, xn) => -xn), {
      en: 'That is the reflection in the parallel plane through the origin: the offset d moves the plane, S(x) = x + 2(d − x·n)n.',
      es: 'Esa es la reflexión en el plano paralelo por el origen: el desplazamiento d mueve el plano, S(x) = x + 2(d − x·n)n.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'x·n − d is the signed distance from x to the plane: move x back twice that distance along n.',
        es: 'x·n − d es la distancia con signo de x al plano: mueva x hacia atrás dos veces esa distancia a lo largo de n.',
      },
      lang,
    ),
  solution: (a) => [
    'S(\\mathbf{x}) = \\mathbf{x} + 2(d - \\mathbf{x}\\cdot\\mathbf{n})\\,\\mathbf{n}',
    `\\mathbf{x}\\cdot\\mathbf{n} = ${nTex(vec3Dot(a.x, a.n))}, \\qquad d - \\mathbf{x}\\cdot\\mathbf{n} = ${nTex(a.d - vec3Dot(a.x, a.n))}`,
    `S(\\mathbf{x}) = ${vTex(reflectPoint({ normal: a.n, offset: a.d }, a.x))}`,
  ],
});

interface TwoNormals {
  readonly n1: Vec3;
  readonly n2: Vec3;
}
/** The rotation S2∘S1 of planes through 0: q = −n2 n1 = (n1·n2, n1×n2). */
const twoPlaneQuat = (d: TwoNormals): Quat => [vec3Dot(d.n1, d.n2), ...vec3Cross(d.n1, d.n2)];

const twoPlanes = defineExercise<TwoNormals, 'quaternion'>({
  id: 'reflections-two-planes',
  scene: 'reflections',
  title: { en: 'The rotation of two planes', es: 'El giro de dos planos' },
  generate: (rng) => {
    const [n1, n2] = drawNormals(rng);
    return { n1, n2 };
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Two planes through the origin, x·n₁ = 0 (acting first) and x·n₂ = 0. Give a quaternion q with S₂∘S₁ = R_q.',
        es: 'Dos planos por el origen, x·n₁ = 0 (actúa primero) y x·n₂ = 0. Dé un cuaternión q con S₂∘S₁ = R_q.',
      },
      lang,
    ),
    tex: `\\mathbf{n}_1 = ${vTex(d.n1)}, \\qquad \\mathbf{n}_2 = ${vTex(d.n2)}`,
  }),
  answer: { kind: 'quaternion', match: 'scaled' },
  expected: twoPlaneQuat,
  mistakes: [
    mistake('order', (d) => conj(twoPlaneQuat(d)), {
      en: 'That is S₁∘S₂, the rotation the other way: plane 1 acts first, so q = −n₂n₁ = (n₁·n₂, n₁ × n₂) (the lecture’s proof of Theorem 2.1 slips here too).',
      es: 'Eso es S₁∘S₂, el giro en sentido contrario: el plano 1 actúa primero, luego q = −n₂n₁ = (n₁·n₂, n₁ × n₂) (la demostración del teorema 2.1 también se equivoca aquí).',
    }),
    mistake(
      'half-angle',
      (d) => {
        const q = twoPlaneQuat(d);
        const half = Math.atan2(Math.hypot(q[1], q[2], q[3]), q[0]) / 2;
        const s = Math.sin(half) / Math.hypot(q[1], q[2], q[3]);
        return [Math.cos(half), q[1] * s, q[2] * s, q[3] * s];
      },
      {
        en: 'That turns by the angle φ between the planes: two reflections turn by 2φ, so q = (cos φ, sin φ u).',
        es: 'Eso gira el ángulo φ entre los planos: dos reflexiones giran 2φ, luego q = (cos φ, sen φ u).',
      },
    ),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Property f): S_{n₂}S_{n₁}(x) = (n₂n₁) x (n₂n₁)⁻¹. Compute n₂n₁ = (−n₂·n₁, n₂ × n₁).',
        es: 'Propiedad f): S_{n₂}S_{n₁}(x) = (n₂n₁) x (n₂n₁)⁻¹. Calcule n₂n₁ = (−n₂·n₁, n₂ × n₁).',
      },
      lang,
    ),
  solution: (d) => [
    `n_2 n_1 = ${qTex(mul([0, ...d.n2], [0, ...d.n1]))}`,
    `q = -n_2 n_1 = (\\mathbf{n}_1\\cdot\\mathbf{n}_2,\\; \\mathbf{n}_1\\times\\mathbf{n}_2) = ${qTex(twoPlaneQuat(d))}`,
    'S_2\\circ S_1 = R_q = R_{-q}',
  ],
});

/** The two planes a scene hands over: count, n1, d1, n2, d2. */
const PLANE_PARAMS = ['count', 'n1', 'd1', 'n2', 'd2'] as const;
const MATRIX_TOL = 0.02;
const MATRIX_NOTE: Text = {
  en: 'It counts within {tol} in every entry of the composed 4 × 4 matrix.',
  es: 'Cuenta con un margen de {tol} en cada entrada de la matriz 4 × 4 compuesta.',
};

/** S2∘S1 of the scene's planes, or null when the scene's values are not two usable planes. */
function composed(p: SceneParams): number[] | null {
  const n1 = paramVec3(p, 'n1');
  const n2 = paramVec3(p, 'n2');
  const d1 = paramNumber(p, 'd1');
  const d2 = paramNumber(p, 'd2');
  if (!n1 || !n2 || d1 === null || d2 === null) return null;
  return composeReflections([
    { normal: n1, offset: d1 },
    { normal: n2, offset: d2 },
  ]);
}
const twoActing = (p: SceneParams): boolean => paramNumber(p, 'count') === 2;
const matches = (p: SceneParams, target: readonly number[]): boolean => {
  const m = composed(p);
  return twoActing(p) && m !== null && maxDiff(m, target) <= MATRIX_TOL;
};
const planes = (n1: Vec3, d1: number, n2: Vec3, d2: number, count = 2): SceneParams => ({
  count,
  n1: [...n1],
  d1,
  n2: [...n2],
  d2,
});
const TWO_PLANES: Text = {
  en: 'Set “Planes acting” to 2: the motion is the composition of exactly two reflections.',
  es: 'Ponga «Planos que actúan» en 2: el movimiento es la composición de exactamente dos reflexiones.',
};
const twoPlanesMistake = <D>(example: (d: D) => SceneParams) =>
  mistake<D, SceneParams>('two-planes', (d) => ({ ...example(d), count: 1 }), TWO_PLANES);

interface Target {
  readonly axis: Vec3;
  readonly angleDeg: number;
  readonly q: Quat;
}
/** Two planes making R_q: n1 ⟂ u, and n2 = n1 turned by θ/2 about u (then both turned by `spinRad`). */
function rotationPlanes(t: Target, halfRad: number, spinRad = 0): SceneParams {
  const n1 = rotate(fromAxisAngle(t.axis, spinRad), perpendicularTowards(t.axis, [1, 0.3, 0.2]));
  return planes(n1, 0, rotate(fromAxisAngle(t.axis, halfRad), n1), 0);
}
const halfOf = (t: Target): number => (t.angleDeg * Math.PI) / 360;

const makeRotation = defineExercise<Target, 'scene-state'>({
  id: 'reflections-make-rotation',
  scene: 'reflections',
  title: { en: 'Make a rotation with two planes', es: 'Construya un giro con dos planos' },
  generate: (rng) => {
    const r = drawRotation(rng, 'nice', NICE_ANGLES_NO_HALF_TURN_DEG);
    return { axis: r.axis, angleDeg: Math.round((r.angleRad * 180) / Math.PI), q: r.q };
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'With the scene’s two planes, make the rotation the ghost body shows: by θ about the axis through the origin along u. Drag the normals and the offsets, then check.',
        es: 'Con los dos planos de la escena, construya el giro que muestra el cuerpo fantasma: θ en torno al eje por el origen en la dirección de u. Arrastre las normales y los desplazamientos y compruebe.',
      },
      lang,
    ),
    tex: `\\mathbf{u} = ${vTex(d.axis)}, \\qquad \\theta = ${degTex(d.angleDeg)}`,
  }),
  answer: { kind: 'scene-state', params: PLANE_PARAMS, tolerance: MATRIX_TOL, note: MATRIX_NOTE },
  check: (d, p) => {
    if (!twoActing(p)) return { correct: false, score: 0, feedbackKey: 'two-planes' };
    const ok = matches(p, rotationMatrix4(d.q));
    return { correct: ok, score: ok ? 1 : 0 };
  },
  accepted: (d) => [rotationPlanes(d, halfOf(d)), rotationPlanes(d, halfOf(d), 1.1)],
  mistakes: [
    twoPlanesMistake((d: Target) => rotationPlanes(d, halfOf(d))),
    {
      key: 'order',
      wrong: (d) => {
        const p = rotationPlanes(d, halfOf(d));
        return { ...p, n1: p.n2, n2: p.n1 };
      },
      detect: (d, p) => matches(p, rotationMatrix4(conj(d.q))),
      feedback: {
        en: 'Your planes turn by θ the other way: plane 1 acts first, and the rotation goes from n₁ towards n₂. Swap the planes.',
        es: 'Sus planos giran θ en sentido contrario: el plano 1 actúa primero, y el giro va de n₁ hacia n₂. Intercambie los planos.',
      },
    },
    {
      key: 'full-angle',
      wrong: (d) => rotationPlanes(d, 2 * halfOf(d)),
      detect: (d, p) => matches(p, rotationMatrix4(mul(d.q, d.q))),
      feedback: {
        en: 'Your planes turn by 2θ: two reflections turn by twice the angle between the planes, so set them θ/2 apart.',
        es: 'Sus planos giran 2θ: dos reflexiones giran el doble del ángulo entre los planos, así que sepárelos θ/2.',
      },
    },
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Both planes contain the axis (offsets 0, normals perpendicular to u); the angle from n₁ to n₂ about u is θ/2.',
        es: 'Los dos planos contienen el eje (desplazamientos 0, normales perpendiculares a u); el ángulo de n₁ a n₂ en torno a u es θ/2.',
      },
      lang,
    ),
  solution: (d) => {
    const p = rotationPlanes(d, halfOf(d));
    return [
      `\\mathbf{n}_1 \\perp \\mathbf{u}: \\ \\mathbf{n}_1 = ${vTex(p.n1 as Vec3)}, \\quad d_1 = 0`,
      `\\mathbf{n}_2 = R_{\\theta/2,\\mathbf{u}}(\\mathbf{n}_1) = ${vTex(p.n2 as Vec3)}, \\quad d_2 = 0`,
      `S_2\\circ S_1 = R_q, \\quad q = (\\mathbf{n}_1\\cdot\\mathbf{n}_2,\\; \\mathbf{n}_1\\times\\mathbf{n}_2) = ${qTex(d.q)}`,
    ];
  },
});

interface Shift {
  readonly n: Vec3;
  readonly length: number;
}
const shiftOf = (s: Shift, k = 1): Vec3 => vec3Scale(s.n, k * s.length);
const shiftPlanes = (s: Shift, gap: number, start = 0): SceneParams => planes(s.n, start, s.n, start + gap);

const makeTranslation = defineExercise<Shift, 'scene-state'>({
  id: 'reflections-make-translation',
  scene: 'reflections',
  title: { en: 'A translation with two parallel planes', es: 'Una traslación con dos planos paralelos' },
  generate: (rng) => ({ n: drawAxis(rng), length: rng.pick([1, 1.5, 2, 3]) }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'With the scene’s two planes, make the translation by v (the ghost body shows it). Then check.',
        es: 'Con los dos planos de la escena, construya la traslación de vector v (la muestra el cuerpo fantasma). Luego compruebe.',
      },
      lang,
    ),
    tex: `\\mathbf{v} = ${vTex(shiftOf(d))}`,
  }),
  answer: { kind: 'scene-state', params: PLANE_PARAMS, tolerance: MATRIX_TOL, note: MATRIX_NOTE },
  check: (d, p) => {
    if (!twoActing(p)) return { correct: false, score: 0, feedbackKey: 'two-planes' };
    const ok = matches(p, translationMatrix(shiftOf(d)));
    return { correct: ok, score: ok ? 1 : 0 };
  },
  accepted: (d) => [
    shiftPlanes(d, d.length / 2),
    shiftPlanes(d, d.length / 2, -0.75),
    planes(d.n, 0.5, vec3Scale(d.n, -1), -0.5 - d.length / 2),
  ],
  mistakes: [
    twoPlanesMistake((d: Shift) => shiftPlanes(d, d.length / 2)),
    {
      key: 'double',
      wrong: (d) => shiftPlanes(d, d.length),
      detect: (d, p) => matches(p, translationMatrix(shiftOf(d, 2))),
      feedback: {
        en: 'Your planes translate by 2v: parallel planes translate by twice their distance, so set them |v|/2 apart.',
        es: 'Sus planos trasladan 2v: dos planos paralelos trasladan el doble de su distancia, así que sepárelos |v|/2.',
      },
    },
    {
      key: 'order',
      wrong: (d) => shiftPlanes(d, -d.length / 2),
      detect: (d, p) => matches(p, translationMatrix(shiftOf(d, -1))),
      feedback: {
        en: 'Your planes translate by −v: the translation goes from plane 1 towards plane 2. Swap them.',
        es: 'Sus planos trasladan −v: la traslación va del plano 1 hacia el plano 2. Intercámbielos.',
      },
    },
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Take both normals along v; S(x·n = d₂) ∘ S(x·n = d₁) is x ↦ x + 2(d₂ − d₁)n.',
        es: 'Tome las dos normales en la dirección de v; S(x·n = d₂) ∘ S(x·n = d₁) es x ↦ x + 2(d₂ − d₁)n.',
      },
      lang,
    ),
  solution: (d) => [
    `\\mathbf{n}_1 = \\mathbf{n}_2 = \\mathbf{v}/|\\mathbf{v}| = ${vTex(d.n)}`,
    `2(d_2 - d_1) = |\\mathbf{v}| = ${nTex(d.length)}: \\quad d_1 = 0,\\ d_2 = ${nTex(d.length / 2)}`,
    `S_2\\circ S_1 = T_{\\mathbf{v}}, \\quad \\mathbf{v} = ${vTex(shiftOf(d))}`,
  ],
});

export const EXERCISES = [reflect, affine, twoPlanes, makeRotation, makeTranslation];
