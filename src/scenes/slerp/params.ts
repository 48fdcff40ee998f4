/**
 * The `slerp` scene's parameter specs, its presenter steps and each step's preset (the parameters its
 * figure needs, as it looks at the end of the step's motion). Plain data, in the main chunk: keep it
 * small. Quaternions are scalar first, `a0,a1,a2,a3`, normalised on entry; zero is refused.
 */
import type { ParamSpecs, ParamsOf, StepSpec } from '../../kit/types';

/** Seconds for one pass from the start to the end at `speed` = 1. */
export const PASS_SECONDS = 4;

export const PARAMS = {
  qs: {
    kind: 'quat',
    default: [0.8, 0.6, 0, 0],
    nonzero: true,
    normalize: true,
    label: { en: 'Start orientation', es: 'Orientación inicial' },
    help: {
      en: 'The start of the path (t = 0): four numbers a₀, a₁, a₂, a₃, scalar first',
      es: 'El inicio del camino (t = 0): cuatro números a₀, a₁, a₂, a₃, el escalar primero',
    },
  },
  qf: {
    kind: 'quat',
    default: [-0.6, 0, -0.8, 0],
    nonzero: true,
    normalize: true,
    label: { en: 'Final orientation', es: 'Orientación final' },
    help: {
      en: 'The end of the path (t = 1): four numbers a₀, a₁, a₂, a₃, scalar first',
      es: 'El final del camino (t = 1): cuatro números a₀, a₁, a₂, a₃, el escalar primero',
    },
  },
  t: {
    kind: 'number',
    default: 0.4,
    min: 0,
    max: 1,
    step: 0.01,
    label: { en: 'Time t', es: 'Tiempo t' },
    help: {
      en: 'Position along the path, from the start (0) to the end (1)',
      es: 'Posición en el camino, del inicio (0) al final (1)',
    },
  },
  play: { kind: 'bool', default: false, control: false, label: { en: 'Play', es: 'Reproducir' } },
  speed: {
    kind: 'number',
    default: 1,
    min: 0.1,
    max: 4,
    step: 0.1,
    unit: '×',
    label: { en: 'Speed (× one pass per 4 s)', es: 'Velocidad (× una pasada cada 4 s)' },
  },
  compare: {
    kind: 'enum',
    default: 'all',
    options: ['all', 'nlerp', 'euler', 'none'],
    label: { en: 'Compare with', es: 'Comparar con' },
    optionLabels: {
      all: { en: 'NLERP and Euler', es: 'NLERP y Euler' },
      nlerp: { en: 'NLERP only', es: 'Solo NLERP' },
      euler: { en: 'Euler angles only', es: 'Solo ángulos de Euler' },
      none: { en: 'SLERP alone', es: 'Solo SLERP' },
    },
  },
  shortest: {
    kind: 'bool',
    default: true,
    label: {
      en: 'Shortest arc (flip the end when the dot product is negative)',
      es: 'Arco corto (cambiar el signo del final si el producto escalar es negativo)',
    },
  },
  precision: {
    kind: 'enum',
    default: '64',
    options: ['64', '32'],
    label: { en: 'Arithmetic', es: 'Aritmética' },
    optionLabels: { '64': { en: 'float64', es: 'float64' }, '32': { en: 'float32', es: 'float32' } },
  },
} as const satisfies ParamSpecs;

export type Params = ParamsOf<typeof PARAMS>;
export type Compare = Params['compare'];
export type Precision = Params['precision'];

/** Steps 2 and 4 are about the arc on S³: the view shows the projected S³ in a panel of its own. */
export const S3_STEPS: readonly number[] = [2, 4];

export const STEPS: readonly StepSpec<Params>[] = [
  {
    title: { en: 'Two orientations: the start and the end', es: 'Dos orientaciones: el inicio y el final' },
    preset: { t: 0, play: false, compare: 'none', shortest: true, precision: '64' },
  },
  {
    title: { en: 'The arc on S³: α(t) and μ(t)', es: 'El arco en S³: α(t) y μ(t)' },
    preset: { t: 0.4, play: false, compare: 'none', shortest: true, precision: '64' },
  },
  {
    title: {
      en: 'Constant speed, against NLERP and Euler angles',
      es: 'Velocidad constante, frente a NLERP y ángulos de Euler',
    },
    preset: { t: 0.5, play: false, compare: 'all', shortest: true, precision: '64' },
  },
  {
    title: { en: 'The short arc: the end or its opposite', es: 'El arco corto: el final o su opuesto' },
    preset: { t: 0.6, play: false, compare: 'none', shortest: true, precision: '64' },
  },
  {
    title: { en: 'Precision: float32 against float64', es: 'Precisión: float32 frente a float64' },
    preset: { t: 0.4, play: false, compare: 'none', precision: '32' },
  },
];
