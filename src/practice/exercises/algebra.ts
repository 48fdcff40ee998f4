/**
 * The algebra scene's exercises (Lecture 1.1–1.2): a Hamilton product, an inverse by (2), a pure
 * quaternion by (5), a rotation R_q(0, x) by (10), and L_q or D_q by (8)–(9).
 */
import { conj, inverse, mul, norm, normSq, rotate } from '../../math/quat';
import { leftMatrix, rightMatrix } from '../../math/quat-matrix';
import type { Quat, Vec3 } from '../../math/types';
import { vec3Cross, vec3Length } from '../../math/vec3';
import { drawQuat, drawRotation, drawVector } from '../draw';
import { defineExercise } from '../exercise';
import { mistake, passiveMistake, swappedProductMistake } from '../mistakes';
import { say } from '../strings';
import { mTex, nTex, qTex, vTex } from '../tex';

const vec = (q: Quat): Vec3 => [q[1], q[2], q[3]];
const UNIT_SET = [-1, 0, 1];

interface PQ {
  readonly p: Quat;
  readonly q: Quat;
}

const product = defineExercise<PQ, 'quaternion'>({
  id: 'algebra-product',
  scene: 'algebra',
  title: { en: 'A Hamilton product', es: 'Un producto de Hamilton' },
  generate: (rng) => ({ p: drawQuat(rng), q: drawQuat(rng) }),
  degenerate: (d) =>
    vec3Length(vec3Cross(vec(d.p), vec(d.q))) === 0 ? 'the vector parts are parallel' : null,
  statement: (d, lang) => ({
    text: say({ en: 'Compute the product pq.', es: 'Calcule el producto pq.' }, lang),
    tex: `p = ${qTex(d.p)}, \\qquad q = ${qTex(d.q)}`,
  }),
  answer: { kind: 'quaternion', match: 'exact' },
  expected: (d) => mul(d.p, d.q),
  mistakes: [
    swappedProductMistake((d) => [d.p, d.q]),
    mistake(
      'no-cross',
      (d) => {
        const pq = mul(d.p, d.q);
        const c = vec3Cross(vec(d.p), vec(d.q));
        return [pq[0], pq[1] - c[0], pq[2] - c[1], pq[3] - c[2]];
      },
      {
        en: 'The cross product x × y is missing from the vector part: pq = (a0b0 − x·y, a0y + b0x + x × y).',
        es: 'Falta el producto vectorial x × y en la parte vectorial: pq = (a0b0 − x·y, a0y + b0x + x × y).',
      },
    ),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Write p = (a0, x), q = (b0, y) and use pq = (a0b0 − x·y, a0y + b0x + x × y), or expand with ij = k, jk = i, ki = j.',
        es: 'Escriba p = (a0, x), q = (b0, y) y use pq = (a0b0 − x·y, a0y + b0x + x × y), o desarrolle con ij = k, jk = i, ki = j.',
      },
      lang,
    ),
  solution: (d) => {
    const x = vec(d.p);
    const y = vec(d.q);
    const dot = x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    return [
      'pq = (a_0 b_0 - \\mathbf{x}\\cdot\\mathbf{y},\\; a_0\\mathbf{y} + b_0\\mathbf{x} + \\mathbf{x}\\times\\mathbf{y})',
      `\\mathbf{x}\\cdot\\mathbf{y} = ${nTex(dot)}, \\qquad \\mathbf{x}\\times\\mathbf{y} = ${vTex(vec3Cross(x, y))}`,
      `pq = ${qTex(mul(d.p, d.q))}`,
    ];
  },
});

interface OneQ {
  readonly q: Quat;
}

const inverseEx = defineExercise<OneQ, 'quaternion'>({
  id: 'algebra-inverse',
  scene: 'algebra',
  title: { en: 'The inverse by (2)', es: 'El inverso por (2)' },
  generate: (rng) => ({ q: drawQuat(rng, undefined, { nonZero: 2 }) }),
  degenerate: (d) => (normSq(d.q) === 1 ? 'q is a unit quaternion' : null),
  statement: (d, lang) => ({
    text: say({ en: 'Compute the inverse q⁻¹.', es: 'Calcule el inverso q⁻¹.' }, lang),
    tex: `q = ${qTex(d.q)}`,
  }),
  answer: { kind: 'quaternion', match: 'exact' },
  expected: (d) => inverse(d.q),
  mistakes: [
    mistake('conjugate-only', (d) => conj(d.q), {
      en: 'That is q̄: for |q| ≠ 1 the inverse is q̄ divided by |q|² (property (2)).',
      es: 'Eso es q̄: si |q| ≠ 1, el inverso es q̄ dividido entre |q|² (propiedad (2)).',
    }),
    mistake(
      'norm-not-squared',
      (d) => {
        const c = conj(d.q);
        const n = norm(d.q);
        return [c[0] / n, c[1] / n, c[2] / n, c[3] / n];
      },
      {
        en: 'That is q̄/|q|: the inverse divides by the square |q|², since q q̄ = |q|² (property (1)).',
        es: 'Eso es q̄/|q|: el inverso divide entre el cuadrado |q|², pues q q̄ = |q|² (propiedad (1)).',
      },
    ),
    mistake(
      'inverse',
      (d) => {
        const n2 = normSq(d.q);
        return [d.q[0] / n2, d.q[1] / n2, d.q[2] / n2, d.q[3] / n2];
      },
      {
        en: 'That is q/|q|²: the conjugate changes the sign of the vector part, q̄ = (a0, −x).',
        es: 'Eso es q/|q|²: el conjugado cambia el signo de la parte vectorial, q̄ = (a0, −x).',
      },
    ),
  ],
  hint: (_d, lang) => say({ en: 'Property (2): q⁻¹ = q̄/|q|².', es: 'Propiedad (2): q⁻¹ = q̄/|q|².' }, lang),
  solution: (d) => [
    `\\overline{q} = ${qTex(conj(d.q))}, \\qquad |q|^2 = ${nTex(normSq(d.q))}`,
    `q^{-1} = \\frac{\\overline{q}}{|q|^2} = ${qTex(inverse(d.q))}`,
    `q\\,q^{-1} = ${qTex(mul(d.q, inverse(d.q)))}`,
  ],
});

const PURE_OPTIONS = [
  { id: 'pure', label: { en: 'q is pure', es: 'q es puro' } },
  { id: 'not-pure', label: { en: 'q is not pure', es: 'q no es puro' } },
] as const;
const isPure = (q: Quat): boolean => q[0] === 0;

const pure = defineExercise<OneQ, 'choice'>({
  id: 'algebra-pure',
  scene: 'algebra',
  title: { en: 'Pure or not, by (5)', es: '¿Puro o no?, por (5)' },
  generate: (rng) => {
    const kind = rng.int(0, 2);
    const q = drawQuat(rng, [-3, -2, -1, 0, 1, 2, 3], { nonZero: 1, notReal: kind !== 1 });
    if (kind === 0) return { q: [0, q[1], q[2], q[3]] };
    if (kind === 1) return { q: [q[0] || 2, 0, 0, 0] };
    return { q: [q[0] || -1, q[1], q[2], q[3]] };
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Compute q² and decide with property (5) whether q is a pure quaternion.',
        es: 'Calcule q² y decida con la propiedad (5) si q es un cuaternión puro.',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}`,
  }),
  answer: { kind: 'choice', options: PURE_OPTIONS },
  expected: (d) => (isPure(d.q) ? 'pure' : 'not-pure'),
  mistakes: [
    mistake('real-square', (d) => (d.q[1] === 0 && d.q[2] === 0 && d.q[3] === 0 ? 'pure' : null), {
      en: 'q² is real, but positive: (5) asks for q² = −a² ≤ 0. A real q ≠ 0 has q² = a0² > 0, so it is not pure.',
      es: 'q² es real, pero positivo: (5) pide q² = −a² ≤ 0. Un q real no nulo tiene q² = a0² > 0, luego no es puro.',
    }),
    mistake('missed-pure', (d) => (isPure(d.q) ? 'not-pure' : null), {
      en: 'q² = −|x|² is real and negative: by (5) q is pure.',
      es: 'q² = −|x|² es real y negativo: por (5), q es puro.',
    }),
    mistake(
      'not-real',
      (d) => (!isPure(d.q) && (d.q[1] !== 0 || d.q[2] !== 0 || d.q[3] !== 0) ? 'pure' : null),
      {
        en: 'q² = (a0² − |x|², 2a0x) has a vector part 2a0x ≠ 0: it is not real, so q is not pure.',
        es: 'q² = (a0² − |x|², 2a0x) tiene parte vectorial 2a0x ≠ 0: no es real, luego q no es puro.',
      },
    ),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'q² = (a0² − |x|², 2a0x). Property (5): q is pure exactly when q² = −a² for a real a.',
        es: 'q² = (a0² − |x|², 2a0x). Propiedad (5): q es puro exactamente cuando q² = −a² con a real.',
      },
      lang,
    ),
  solution: (d) => [
    'q^2 = (a_0^2 - |\\mathbf{x}|^2,\\; 2a_0\\mathbf{x})',
    `q^2 = ${qTex(mul(d.q, d.q))}`,
    isPure(d.q) ? `q^2 = -${nTex(-mul(d.q, d.q)[0])} \\le 0 \\Rightarrow a_0 = 0` : 'a_0 \\ne 0',
  ],
});

interface Rot {
  readonly q: Quat;
  readonly x: Vec3;
}

const rotateEx = defineExercise<Rot, 'vector'>({
  id: 'algebra-rotate',
  scene: 'algebra',
  title: { en: 'R_q of a vector, by (10)', es: 'R_q de un vector, por (10)' },
  generate: (rng) => ({
    q: rng.next() < 0.5 ? drawRotation(rng).q : drawQuat(rng, UNIT_SET, { nonZero: 2 }),
    x: drawVector(rng, [-2, -1, 0, 1, 2]),
  }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Compute R_q(x) = q x q⁻¹ for the pure quaternion x = (0, x).',
        es: 'Calcule R_q(x) = q x q⁻¹ para el cuaternión puro x = (0, x).',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}, \\qquad \\mathbf{x} = ${vTex(d.x)}`,
  }),
  answer: { kind: 'vector' },
  expected: (d) => rotate(d.q, d.x),
  mistakes: [
    passiveMistake((d) => [d.q, d.x]),
    mistake(
      'unnormalised',
      (d) => {
        const n2 = normSq(d.q);
        if (Math.abs(n2 - 1) < 1e-12) return null;
        const r = rotate(d.q, d.x);
        return [r[0] * n2, r[1] * n2, r[2] * n2];
      },
      {
        en: 'That is q x q̄ = |q|² R_q(x): |q| ≠ 1 here, so divide by |q|² (use q⁻¹ = q̄/|q|²).',
        es: 'Eso es q x q̄ = |q|² R_q(x): aquí |q| ≠ 1, así que divida entre |q|² (use q⁻¹ = q̄/|q|²).',
      },
    ),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Multiply q x first, then by q⁻¹ = q̄/|q|² on the right; or use the matrix (10).',
        es: 'Multiplique primero q x y luego por q⁻¹ = q̄/|q|² a la derecha; o use la matriz (10).',
      },
      lang,
    ),
  solution: (d) => {
    const xq: Quat = [0, d.x[0], d.x[1], d.x[2]];
    return [
      `q\\,x = ${qTex(mul(d.q, xq))}`,
      `q^{-1} = ${qTex(inverse(d.q))}`,
      `R_q(x) = q\\,x\\,q^{-1} = ${vTex(rotate(d.q, d.x))}`,
    ];
  },
});

interface Shown {
  readonly q: Quat;
  readonly side: 'L' | 'D';
}
const MATRIX_OPTIONS = [
  { id: 'L', label: { en: 'L_q (p ↦ qp)', es: 'L_q (p ↦ qp)' }, tex: 'L_q' },
  { id: 'D', label: { en: 'D_q (p ↦ pq)', es: 'D_q (p ↦ pq)' }, tex: 'D_q' },
] as const;

const matrix = defineExercise<Shown, 'choice'>({
  id: 'algebra-matrix',
  scene: 'algebra',
  title: { en: 'L_q or D_q?', es: '¿L_q o D_q?' },
  generate: (rng) => ({
    q: drawQuat(rng, [-2, -1, 1, 2], { nonZero: 4 }),
    side: rng.pick(['L', 'D'] as const),
  }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'This matrix is the multiplication by q on one side (properties (8) and (9)). Which one?',
        es: 'Esta matriz es la multiplicación por q por un lado (propiedades (8) y (9)). ¿Cuál?',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}, \\qquad M = ${mTex(d.side === 'L' ? leftMatrix(d.q) : rightMatrix(d.q), 4, 4)}`,
  }),
  answer: { kind: 'choice', options: MATRIX_OPTIONS },
  expected: (d) => d.side,
  mistakes: [
    mistake('other-side', (d) => (d.side === 'L' ? 'D' : 'L'), {
      en: 'Look at the 3 × 3 block under the first row: a0 I + [x]× for L_q (row 2 is a1, a0, −a3, a2), a0 I − [x]× for D_q (row 2 is a1, a0, a3, −a2).',
      es: 'Mire el bloque 3 × 3 bajo la primera fila: a0 I + [x]× en L_q (la fila 2 es a1, a0, −a3, a2), a0 I − [x]× en D_q (la fila 2 es a1, a0, a3, −a2).',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Apply M to p = j = (0, 0, 1, 0): L_q gives qj, D_q gives jq. Compare the last entry with ij = k.',
        es: 'Aplique M a p = j = (0, 0, 1, 0): L_q da qj, D_q da jq. Compare la última entrada con ij = k.',
      },
      lang,
    ),
  solution: (d) => [
    `L_q = ${mTex(leftMatrix(d.q), 4, 4)}`,
    `D_q = ${mTex(rightMatrix(d.q), 4, 4)}`,
    `M = ${d.side === 'L' ? 'L_q' : 'D_q'}`,
  ],
});

export const EXERCISES = [product, inverseEx, pure, rotateEx, matrix];
