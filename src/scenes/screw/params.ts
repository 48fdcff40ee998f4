/**
 * The `screw` scene's parameter specs, its presenter steps and each step's preset (the parameters its
 * figure needs, as it looks at the end of the step's motion). Plain data, in the main chunk: keep it
 * small. Two poses A and B, each a rotation (a quaternion, scalar first, normalised on entry; zero is
 * refused) and a translation: the motion x ↦ R_q x + t. Angles that reach the URL are in degrees.
 */
import type { ParamSpecs, ParamsOf, StepSpec } from '../../kit/types';

/** Seconds for one pass from pose A to pose B at `speed` = 1. */
export const PASS_SECONDS = 4;

/** The largest translation component a pose may have (the view frames about ±5). */
export const MAX_TRANSLATION = 5;

export const PARAMS = {
  qa: {
    kind: 'quat',
    default: [0.9063, 0.1193, 0.0795, 0.3976],
    nonzero: true,
    normalize: true,
    label: { en: 'Pose A: rotation', es: 'Posición A: giro' },
    help: {
      en: 'The rotation of pose A (t = 0): a0,a1,a2,a3, scalar first',
      es: 'El giro de la posición A (t = 0): a0,a1,a2,a3, escalar primero',
    },
  },
  ta: {
    kind: 'vec3',
    default: [1.2, -0.8, -0.9],
    maxAbs: MAX_TRANSLATION,
    label: { en: 'Pose A: translation', es: 'Posición A: traslación' },
    help: {
      en: 'The translation of pose A: x,y,z (the body is turned first, then moved by it)',
      es: 'La traslación de la posición A: x,y,z (el cuerpo se gira primero y luego se traslada)',
    },
  },
  qb: {
    kind: 'quat',
    default: [-0.0583, 0.1013, -0.1172, 0.9862],
    nonzero: true,
    normalize: true,
    label: { en: 'Pose B: rotation', es: 'Posición B: giro' },
    help: {
      en: 'The rotation of pose B (t = 1): a0,a1,a2,a3, scalar first',
      es: 'El giro de la posición B (t = 1): a0,a1,a2,a3, escalar primero',
    },
  },
  tb: {
    kind: 'vec3',
    default: [0.24, 1.57, 1.7],
    maxAbs: MAX_TRANSLATION,
    label: { en: 'Pose B: translation', es: 'Posición B: traslación' },
    help: {
      en: 'The translation of pose B: x,y,z',
      es: 'La traslación de la posición B: x,y,z',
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
      en: 'Position along the motion, from pose A (0) to pose B (1)',
      es: 'Posición a lo largo del movimiento, de la posición A (0) a la B (1)',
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
  twist: {
    kind: 'number',
    default: 0,
    min: 0,
    max: 180,
    step: 5,
    unit: '°',
    label: { en: 'Blending: twist of bone 2', es: 'Mezcla: torsión del hueso 2' },
    help: {
      en: 'How far the second bone turns about the bar (step 6)',
      es: 'Cuánto gira el segundo hueso en torno a la barra (paso 6)',
    },
  },
} as const satisfies ParamSpecs;

export type Params = ParamsOf<typeof PARAMS>;

/** The steps whose figure is the body moving from A to B (the transport and the trails are shown). */
export const MOTION_STEPS: readonly number[] = [3, 4, 5];
/** The step of the speed chart (in the view's lower part) and the step of the two bars. */
export const SPEED_STEP = 4;
export const BLEND_STEP = 6;

export const STEPS: readonly StepSpec<Params>[] = [
  {
    title: { en: 'A pose as a dual quaternion', es: 'Una posición como cuaternión dual' },
    preset: { t: 0, play: false },
  },
  {
    title: {
      en: 'Composing motions is multiplying: σ₂σ₁ and σ₁σ₂',
      es: 'Componer movimientos es multiplicar: σ₂σ₁ y σ₁σ₂',
    },
    preset: { t: 0, play: false },
  },
  {
    title: {
      en: 'Every rigid motion is a screw (Chasles)',
      es: 'Todo movimiento rígido es helicoidal (Chasles)',
    },
    preset: { t: 1, play: false },
  },
  {
    title: {
      en: 'ScLERP: along the helix at constant speed',
      es: 'ScLERP: por la hélice a velocidad constante',
    },
    preset: { t: 0.5, play: false },
  },
  {
    title: { en: 'σ and −σ: one motion, and the short way', es: 'σ y −σ: un movimiento, y el camino corto' },
    preset: { t: 0.5, play: false },
  },
  {
    title: {
      en: 'Blending: matrices pinch, dual quaternions do not',
      es: 'Mezclar: las matrices estrechan, los cuaterniones duales no',
    },
    preset: { twist: 180, play: false },
  },
];
