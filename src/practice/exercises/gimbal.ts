/**
 * The gimbal scene's exercises (Lecture 2.1 h, corrected: docs/lecture-notes.md W4): the quaternion
 * of three Euler angles, whether given angles lock the gimbal, what survives at the lock, which
 * order produced a matrix, and an orientation matched with the rings (answered by the handles).
 * The lab's order: M = Rz(ψ) Ry(φ) Rx(θ), q = q_z(ψ) q_y(φ) q_x(θ), angles in degrees in the scene.
 */
import { eulerMatrix3, fromEuler, toEuler } from '../../math/euler';
import { angleBetween, conj } from '../../math/quat';
import type { EulerOrder, Quat } from '../../math/types';
import { drawEulerDeg } from '../draw';
import { defineExercise } from '../exercise';
import { maxDiff } from '../kind';
import { mistake } from '../mistakes';
import { paramNumber, paramString } from '../scene-params';
import { say } from '../strings';
import { degTex, mTex, qTex } from '../tex';
import type { SceneParams } from '../types';

const DEG = Math.PI / 180;
type Deg3 = readonly [number, number, number];
const rad = (a: Deg3): [number, number, number] => [a[0] * DEG, a[1] * DEG, a[2] * DEG];
const anglesTex = (a: Deg3): string =>
  `\\theta = ${degTex(a[0])}, \\quad \\varphi = ${degTex(a[1])}, \\quad \\psi = ${degTex(a[2])}`;
const wrapDeg = (x: number): number => ((((x + 180) % 360) + 360) % 360) - 180;

interface Angles {
  readonly deg: Deg3;
}

const quaternion = defineExercise<Angles, 'quaternion'>({
  id: 'gimbal-quaternion',
  scene: 'gimbal',
  title: { en: 'The quaternion of Euler angles', es: 'El cuaternión de unos ángulos de Euler' },
  generate: (rng) => ({ deg: drawEulerDeg(rng, { stepDeg: 30 }) }),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'The rotation M = Rz(ψ) Ry(φ) Rx(θ) (first θ about x, then φ about y, then ψ about z, fixed axes). Give a unit quaternion q with R_q = M.',
        es: 'El giro M = Rz(ψ) Ry(φ) Rx(θ) (primero θ en torno a x, luego φ en torno a y, luego ψ en torno a z, ejes fijos). Dé un cuaternión unitario q con R_q = M.',
      },
      lang,
    ),
    tex: anglesTex(d.deg),
  }),
  answer: { kind: 'quaternion', match: 'rotation', tolerance: 0.01 },
  expected: (d) => fromEuler(rad(d.deg), 'xyz'),
  mistakes: [
    mistake('reversed-order', (d) => fromEuler(rad(d.deg), 'XYZ'), {
      en: 'That is q_x(θ) q_y(φ) q_z(ψ), the product in reading order: the rotation applied first stands on the right, q = q_z(ψ) q_y(φ) q_x(θ).',
      es: 'Eso es q_x(θ) q_y(φ) q_z(ψ), el producto en el orden de lectura: el giro que se aplica primero va a la derecha, q = q_z(ψ) q_y(φ) q_x(θ).',
    }),
    mistake('inverse', (d) => conj(fromEuler(rad(d.deg), 'xyz')), {
      en: 'That is q̄, the inverse rotation: check the signs of the half-angle sines, q_x(θ) = (cos θ/2, sin θ/2, 0, 0).',
      es: 'Eso es q̄, el giro inverso: revise los signos de los senos de los ángulos mitad, q_x(θ) = (cos θ/2, sen θ/2, 0, 0).',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'q_x(θ) = (cos θ/2, sin θ/2 i), and likewise about y and z; multiply q_z(ψ) q_y(φ) q_x(θ).',
        es: 'q_x(θ) = (cos θ/2, sen θ/2 i), e igual en torno a y y z; multiplique q_z(ψ) q_y(φ) q_x(θ).',
      },
      lang,
    ),
  solution: (d) => {
    const [t, f, p] = rad(d.deg);
    return [
      `q_x(\\theta) = ${qTex([Math.cos(t / 2), Math.sin(t / 2), 0, 0])}, \\quad q_y(\\varphi) = ${qTex([Math.cos(f / 2), 0, Math.sin(f / 2), 0])}, \\quad q_z(\\psi) = ${qTex([Math.cos(p / 2), 0, 0, Math.sin(p / 2)])}`,
      `q = q_z(\\psi)\\,q_y(\\varphi)\\,q_x(\\theta) = ${qTex(fromEuler([t, f, p], 'xyz'))}`,
    ];
  },
});

const YES_NO = [
  { id: 'lock', label: { en: 'Yes, the gimbal is locked', es: 'Sí, el cardán está bloqueado' } },
  { id: 'free', label: { en: 'No, it is not locked', es: 'No, no está bloqueado' } },
] as const;
const locked = (a: Deg3): boolean => Math.abs(a[1]) === 90;

const isLock = defineExercise<Angles, 'choice'>({
  id: 'gimbal-is-lock',
  scene: 'gimbal',
  title: { en: 'Is this the gimbal lock?', es: '¿Es esto el bloqueo del cardán?' },
  generate: (rng) => {
    const kind = rng.int(0, 2);
    const a = drawEulerDeg(rng, { lock: kind === 0 });
    if (kind === 1)
      return { deg: rng.next() < 0.5 ? [rng.sign() * 90, a[1], a[2]] : [a[0], a[1], rng.sign() * 90] };
    return { deg: a };
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'With M = Rz(ψ) Ry(φ) Rx(θ) (this lab’s order), do these angles put the gimbal in its lock, where a degree of freedom is lost?',
        es: 'Con M = Rz(ψ) Ry(φ) Rx(θ) (el orden de este laboratorio), ¿ponen estos ángulos el cardán en su bloqueo, donde se pierde un grado de libertad?',
      },
      lang,
    ),
    tex: anglesTex(d.deg),
  }),
  answer: { kind: 'choice', options: YES_NO },
  expected: (d) => (locked(d.deg) ? 'lock' : 'free'),
  mistakes: [
    mistake(
      'any-angle',
      (d) => (!locked(d.deg) && (Math.abs(d.deg[0]) === 90 || Math.abs(d.deg[2]) === 90) ? 'lock' : null),
      {
        en: 'The lecture says “when any of the angles is ±π/2”, but only the middle angle matters: the Jacobian of Rz Ry Rx has determinant cos φ, and here φ ≠ ±90°.',
        es: 'El texto dice «cuando cualquiera de los ángulos es ±π/2», pero solo importa el ángulo central: el jacobiano de Rz Ry Rx tiene determinante cos φ, y aquí φ ≠ ±90°.',
      },
    ),
    mistake('missed-lock', (d) => (locked(d.deg) ? 'free' : null), {
      en: 'φ = ±90°: then M = Rz(ψ ∓ θ) Ry(±90°), only ψ ∓ θ matters, and one degree of freedom is lost.',
      es: 'φ = ±90°: entonces M = Rz(ψ ∓ θ) Ry(±90°), solo importa ψ ∓ θ, y se pierde un grado de libertad.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Which angle is the middle one of the sequence? Look at the determinant of the map from angle rates to angular velocity.',
        es: '¿Cuál es el ángulo central de la secuencia? Mire el determinante de la aplicación de las velocidades de los ángulos a la velocidad angular.',
      },
      lang,
    ),
  solution: (d) => [
    '\\det \\frac{\\partial\\omega}{\\partial(\\dot\\theta,\\dot\\varphi,\\dot\\psi)} = \\cos\\varphi',
    `\\cos(${degTex(d.deg[1])}) ${locked(d.deg) ? '= 0' : '\\ne 0'}`,
  ],
});

const survivorOf = (a: Deg3): number => (a[1] > 0 ? a[2] - a[0] : a[2] + a[0]) * DEG;

const survivor = defineExercise<Angles, 'angle'>({
  id: 'gimbal-survivor',
  scene: 'gimbal',
  title: { en: 'What survives at the lock', es: 'Lo que sobrevive en el bloqueo' },
  generate: (rng) => ({ deg: drawEulerDeg(rng, { lock: true, stepDeg: 15 }) }),
  degenerate: (d) => (d.deg[0] === 0 ? 'θ is already 0' : null),
  statement: (d, lang) => ({
    text: say(
      {
        en: 'These angles lock the gimbal (M = Rz(ψ) Ry(φ) Rx(θ)). Give the angle ψ′ for which (0, φ, ψ′) is the same orientation.',
        es: 'Estos ángulos bloquean el cardán (M = Rz(ψ) Ry(φ) Rx(θ)). Dé el ángulo ψ′ con el que (0, φ, ψ′) es la misma orientación.',
      },
      lang,
    ),
    tex: anglesTex(d.deg),
  }),
  answer: { kind: 'angle', unit: 'deg', modulo: true },
  expected: (d) => survivorOf(d.deg),
  mistakes: [
    mistake('sign', (d) => (d.deg[1] > 0 ? d.deg[2] + d.deg[0] : d.deg[2] - d.deg[0]) * DEG, {
      en: 'The sign: at φ = +90° only ψ − θ survives, at φ = −90° only ψ + θ.',
      es: 'El signo: en φ = +90° solo sobrevive ψ − θ, en φ = −90° solo ψ + θ.',
    }),
    mistake('kept-psi', (d) => d.deg[2] * DEG, {
      en: 'Setting θ to 0 changes the orientation unless ψ takes θ over: at the lock θ and ψ turn about the same axis.',
      es: 'Poner θ a 0 cambia la orientación salvo que ψ absorba θ: en el bloqueo θ y ψ giran en torno al mismo eje.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'At φ = ±90°, Ry(φ) carries the x axis onto ∓z: Rz(ψ) Ry(±90°) Rx(θ) = Rz(ψ ∓ θ) Ry(±90°).',
        es: 'En φ = ±90°, Ry(φ) lleva el eje x a ∓z: Rz(ψ) Ry(±90°) Rx(θ) = Rz(ψ ∓ θ) Ry(±90°).',
      },
      lang,
    ),
  solution: (d) => [
    `R_z(\\psi)\\,R_y(${degTex(d.deg[1])})\\,R_x(\\theta) = R_z(\\psi ${d.deg[1] > 0 ? '-' : '+'} \\theta)\\,R_y(${degTex(d.deg[1])})`,
    `\\psi' = ${degTex(wrapDeg(survivorOf(d.deg) / DEG))}`,
  ],
});

const EXTRINSIC: readonly EulerOrder[] = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];
const ORDER_OPTIONS = EXTRINSIC.map((o) => ({
  id: o,
  label: { en: `${o[0]}, then ${o[1]}, then ${o[2]}`, es: `${o[0]}, luego ${o[1]}, luego ${o[2]}` },
  tex: `R_${o[2]} R_${o[1]} R_${o[0]}`,
}));
const ANGLE_OF: Readonly<Record<string, number>> = { x: 0, y: 1, z: 2 };
const matrixOf = (a: Deg3, order: EulerOrder): number[] =>
  eulerMatrix3(rad([a[ANGLE_OF[order[0]]], a[ANGLE_OF[order[1]]], a[ANGLE_OF[order[2]]]]), order);
const reversed = (o: string): string => [...o].reverse().join('');

interface Ordered extends Angles {
  readonly order: EulerOrder;
}

const whichOrder = defineExercise<Ordered, 'choice'>({
  id: 'gimbal-order',
  scene: 'gimbal',
  title: { en: 'Which order made this matrix?', es: '¿Qué orden dio esta matriz?' },
  generate: (rng) => ({
    deg: [rng.pick([90, -90, 180, 60, 30]), rng.pick([90, -90, 60, -60]), rng.pick([90, -90, 180, 30])],
    order: rng.pick(EXTRINSIC),
  }),
  degenerate: (d) => {
    const m = matrixOf(d.deg, d.order);
    return EXTRINSIC.some((o) => o !== d.order && maxDiff(matrixOf(d.deg, o), m) < 1e-3)
      ? 'two orders give M'
      : null;
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'M turns by θ about x, φ about y and ψ about z (fixed axes), one after another in some order. Which order gives this M?',
        es: 'M gira θ en torno a x, φ en torno a y y ψ en torno a z (ejes fijos), uno tras otro en algún orden. ¿Qué orden da esta M?',
      },
      lang,
    ),
    tex: `${anglesTex(d.deg)}, \\qquad M = ${mTex(matrixOf(d.deg, d.order), 3, 3)}`,
  }),
  answer: { kind: 'choice', options: ORDER_OPTIONS },
  expected: (d) => d.order,
  mistakes: [
    mistake('reversed', (d) => reversed(d.order), {
      en: 'That is the order read from left to right in the product: in M = R_c R_b R_a the rotation R_a, on the right, acts first.',
      es: 'Ese es el orden leído de izquierda a derecha en el producto: en M = R_c R_b R_a el giro R_a, a la derecha, actúa primero.',
    }),
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Follow e₁ = (1, 0, 0): its image is M’s first column. Which sequence of the three turns carries e₁ there?',
        es: 'Siga e₁ = (1, 0, 0): su imagen es la primera columna de M. ¿Qué sucesión de los tres giros lleva e₁ allí?',
      },
      lang,
    ),
  solution: (d) => [
    `M = R_${d.order[2]} R_${d.order[1]} R_${d.order[0]} = ${mTex(matrixOf(d.deg, d.order), 3, 3)}`,
    `R_${d.order[0]} R_${d.order[1]} R_${d.order[2]} = ${mTex(matrixOf(d.deg, reversed(d.order) as EulerOrder), 3, 3)}`,
  ],
});

interface Target extends Angles {
  readonly q: Quat;
}
const MATCH_TOL_RAD = 1 * DEG;
const ringsQuat = (p: SceneParams): Quat | null => {
  const t = paramNumber(p, 'yaw');
  const f = paramNumber(p, 'pitch');
  const s = paramNumber(p, 'roll');
  if (t === null || f === null || s === null) return null;
  const order = (paramString(p, 'order') ?? 'xyz') as EulerOrder;
  try {
    return fromEuler([t * DEG, f * DEG, s * DEG], order);
  } catch {
    return null;
  }
};
const rings = (a: Deg3): SceneParams => ({
  yaw: wrapDeg(a[0]),
  pitch: a[1],
  roll: wrapDeg(a[2]),
  order: 'xyz',
});
const near = (p: SceneParams, q: Quat): boolean => {
  const r = ringsQuat(p);
  return r !== null && angleBetween(r, q) <= MATCH_TOL_RAD;
};

const match = defineExercise<Target, 'scene-state'>({
  id: 'gimbal-match',
  scene: 'gimbal',
  title: { en: 'Match the orientation with the rings', es: 'Iguale la orientación con los anillos' },
  generate: (rng) => {
    const deg = drawEulerDeg(rng, { lock: rng.next() < 0.25, stepDeg: 15 });
    return { deg, q: fromEuler(rad(deg), 'xyz') };
  },
  statement: (d, lang) => ({
    text: say(
      {
        en: 'Turn the rings until the aircraft matches the ghost, the orientation R_q. At the lock, every member of its family counts.',
        es: 'Gire los anillos hasta que el avión coincida con el fantasma, la orientación R_q. En el bloqueo, cuenta cualquier miembro de su familia.',
      },
      lang,
    ),
    tex: `q = ${qTex(d.q)}`,
  }),
  answer: {
    kind: 'scene-state',
    params: ['yaw', 'pitch', 'roll', 'order'],
    tolerance: 1,
    note: {
      en: 'It counts within {tol}° of the target orientation.',
      es: 'Cuenta con un margen de {tol}° respecto de la orientación buscada.',
    },
  },
  check: (d, p) => {
    const ok = near(p, d.q);
    return { correct: ok, score: ok ? 1 : 0 };
  },
  accepted: (d) => {
    const [t, f, s] = d.deg;
    if (locked(d.deg)) return [rings(d.deg), rings([t + 30, f, f > 0 ? s + 30 : s - 30])];
    return [rings(d.deg), rings([t + 180, 180 - f > 180 ? -180 - f : 180 - f, s + 180])];
  },
  mistakes: [
    {
      key: 'inverse',
      wrong: (d) => rings(toEuler(conj(d.q), 'xyz').angles.map((a) => a / DEG) as unknown as Deg3),
      detect: (d, p) => near(p, conj(d.q)),
      feedback: {
        en: 'The aircraft shows the inverse rotation R_q⁻¹ = R_q̄: it is turned back from where it should go.',
        es: 'El avión muestra el giro inverso R_q⁻¹ = R_q̄: está girado en sentido contrario.',
      },
    },
  ],
  hint: (_d, lang) =>
    say(
      {
        en: 'Match the nose first with ψ and φ, then roll it into place with θ; or read the angles off q with the derivation.',
        es: 'Ajuste primero el morro con ψ y φ, y luego gírelo a su sitio con θ; o lea los ángulos de q con la derivación.',
      },
      lang,
    ),
  solution: (d) => [
    `q = q_z(\\psi)\\,q_y(\\varphi)\\,q_x(\\theta) = ${qTex(d.q)}`,
    anglesTex(d.deg),
    locked(d.deg)
      ? `\\psi ${d.deg[1] > 0 ? '-' : '+'} \\theta = ${degTex(wrapDeg(survivorOf(d.deg) / DEG))}`
      : '\\cos\\varphi \\ne 0',
  ],
});

export const EXERCISES = [quaternion, isLock, survivor, whichOrder, match];
