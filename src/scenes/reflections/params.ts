/**
 * The scene's parameter specs, its presenter steps and each step's preset (the planes its figure
 * needs, as it looks at the end of the step's motion). Plain data: index.ts puts it in the main chunk.
 *
 * Presets: a URL that sets none of the scene's parameters gets its step's planes; a URL that sets
 * any of them is shown exactly as written. A step reached by keys or messages with no planes of its
 * own moves to its preset and plays the motion (scene.ts).
 */
import type { NumberParam, ParamSpecs, ParamsOf, StepSpec, Text, Vec3Param } from '../../kit/types';

export const PLANE_COUNT = 4;

const S = Math.SQRT1_2;
const SUB = '₀₁₂₃₄';

const normalHelp: Text = {
  en: 'The plane’s normal vector n (normalised; the plane is x·n = d). Drag the sphere at the arrow’s tip to tilt it.',
  es: 'El vector normal n del plano (se normaliza; el plano es x·n = d). Arrastre la esfera de la punta de la flecha para inclinarlo.',
};
const offsetHelp: Text = {
  en: 'The plane’s offset d in x·n = d. Drag the puck at the disc’s centre to slide it along n.',
  es: 'El desplazamiento d del plano en x·n = d. Arrastre la pastilla del centro del disco para moverlo a lo largo de n.',
};

function normal(i: number, d: readonly [number, number, number]): Vec3Param {
  return {
    kind: 'vec3',
    label: { en: `Plane ${i}: normal n${SUB[i]}`, es: `Plano ${i}: normal n${SUB[i]}` },
    default: d,
    nonzero: true,
    maxAbs: 1e3,
    help: normalHelp,
  };
}
function offset(i: number, d: number): NumberParam {
  return {
    kind: 'number',
    label: { en: `Plane ${i}: offset d${SUB[i]}`, es: `Plano ${i}: desplazamiento d${SUB[i]}` },
    default: d,
    min: -5,
    max: 5,
    step: 0.05,
    help: offsetHelp,
  };
}

/** Defaults: step 1's single reflection in the yz-plane (the lecture's S_i), with planes 2–4 ready. */
export const PARAMS = {
  count: {
    kind: 'number',
    label: { en: 'Planes acting', es: 'Planos que actúan' },
    default: 1,
    min: 1,
    max: PLANE_COUNT,
    step: 1,
    integer: true,
    help: {
      en: 'How many reflections are composed: plane 1 acts first.',
      es: 'Cuántas reflexiones se componen: el plano 1 actúa primero.',
    },
  },
  n1: normal(1, [1, 0, 0]),
  d1: offset(1, 0),
  n2: normal(2, [S, S, 0]),
  d2: offset(2, 0),
  n3: normal(3, [0, 0, 1]),
  d3: offset(3, 0),
  n4: normal(4, [0, 0, 1]),
  d4: offset(4, 0.75),
  t: {
    kind: 'number',
    label: { en: 'Motion time t', es: 'Tiempo del movimiento t' },
    default: 1,
    min: 0,
    max: 1,
    step: 0.01,
    help: {
      en: 'How far the body has moved along the composite motion: 0 at the start, 1 at the image.',
      es: 'Cuánto ha avanzado el cuerpo en el movimiento compuesto: 0 al principio, 1 en la imagen.',
    },
  },
} as const satisfies ParamSpecs;

export type Params = ParamsOf<typeof PARAMS>;

const c30 = Math.cos(Math.PI / 6);

export const STEPS: readonly StepSpec<Params>[] = [
  {
    title: { en: 'One reflection', es: 'Una reflexión' },
    preset: { count: 1, n1: [1, 0, 0], d1: 0 },
  },
  {
    title: {
      en: 'Two planes through the origin make a rotation',
      es: 'Dos planos por el origen dan un giro',
    },
    // The planes meet in the line along u = (0, −0.6, 0.8) (tilted, so that it is not the k axis) at
    // φ = 30°: n2 = cos φ n1 + sin φ u×n1 with u×n1 = (0, 0.8, 0.6).
    preset: { count: 2, n1: [1, 0, 0], d1: 0, n2: [c30, 0.4, 0.3], d2: 0 },
  },
  {
    title: { en: 'The angle doubles', es: 'El ángulo se duplica' },
    // The same line, φ = 45°: a quarter turn.
    preset: { count: 2, n1: [1, 0, 0], d1: 0, n2: [S, 0.8 * S, 0.6 * S], d2: 0 },
  },
  {
    title: { en: 'Parallel planes make a translation', es: 'Planos paralelos dan una traslación' },
    preset: { count: 2, n1: [1, 0, 0], d1: 0, n2: [1, 0, 0], d2: 0.75 },
  },
  {
    title: { en: 'Four planes make a screw', es: 'Cuatro planos dan un movimiento helicoidal' },
    // Planes 1, 2 meet in the vertical line through (0.5, −0.5, 0) at 45°; planes 3, 4 are
    // horizontal, 0.75 apart and below the body: a 90° screw about an axis off the origin,
    // sliding 1.5 (docs/lecture-notes.md W5).
    preset: {
      count: 4,
      n1: [1, 0, 0],
      d1: 0.5,
      n2: [S, S, 0],
      d2: 0,
      n3: [0, 0, 1],
      d3: -1.5,
      n4: [0, 0, 1],
      d4: -0.75,
    },
  },
  {
    title: { en: 'The proof of Theorem 2.1', es: 'La demostración del teorema 2.1' },
    // n1·n2 = 0.6 and n1 × n2 = 0.8 (0, −0.6, 0.8): the corrected hypothesis with θ = 2 acos 0.6.
    preset: { count: 2, n1: [1, 0, 0], d1: 0, n2: [0.6, 0.64, 0.48], d2: 0 },
  },
];

/** The names of the plane parameters (everything a preset may set). */
export const PLANE_PARAM_NAMES = ['count', 'n1', 'd1', 'n2', 'd2', 'n3', 'd3', 'n4', 'd4'] as const;
