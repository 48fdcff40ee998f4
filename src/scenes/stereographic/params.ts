/**
 * The stereographic scene's parameters and presenter steps. Small on purpose: index.ts brings it
 * into the main chunk.
 */
import type { ParamsOf, ParamSpecs, StepSpec } from '../../kit/types';

export const PARAMS = {
  angle: {
    kind: 'number',
    label: { en: 'Point on S¹ (step 1)', es: 'Punto de S¹ (paso 1)' },
    unit: '°',
    default: 60,
    min: -180,
    max: 180,
    step: 1,
  },
  circle: {
    kind: 'enum',
    label: { en: 'Circle on S² (step 2)', es: 'Circunferencia de S² (paso 2)' },
    default: 'latitude',
    options: ['latitude', 'great', 'north'],
    optionLabels: {
      latitude: { en: 'a circle of latitude', es: 'un paralelo' },
      great: { en: 'a great circle', es: 'un círculo máximo' },
      north: { en: 'a circle through N', es: 'una circunferencia por N' },
    },
  },
  place: {
    kind: 'number',
    label: { en: 'Where the circle is (step 2)', es: 'Posición de la circunferencia (paso 2)' },
    unit: '°',
    default: 30,
    min: -80,
    max: 80,
    step: 1,
  },
  q: {
    kind: 'quat',
    label: { en: 'Rotation q (steps 3–4)', es: 'Giro q (pasos 3–4)' },
    default: [0.5, 0.5, 0.5, 0.5],
    nonzero: true,
    normalize: true,
  },
  base: {
    kind: 'vec3list',
    label: { en: 'Base points (step 5)', es: 'Puntos base (paso 5)' },
    default: [0, 0, 1, 0, 1, 0, 0, 0, -1, -1, 0, 0, 0, -1, 0],
    maxCount: 16,
    normalize: true,
    control: false,
  },
} as const satisfies ParamSpecs;

export type Params = ParamsOf<typeof PARAMS>;

/**
 * Step 4's rotation: 60° about u = (0.8, 0, −0.6), whose lower end projects to the centre c = 0.5
 * (and the other to −1/c̄ = −2, inside the drawn disc too). Not a quarter turn, which would take
 * the square grid onto itself and hide the turn about c.
 */
const TILTED_Q = [Math.sqrt(3) / 2, 0.4, 0, -0.3] as const;

export const STEPS: readonly StepSpec<Params>[] = [
  {
    title: { en: 'S¹ → ℝ, and the ladder up to S³', es: 'S¹ → ℝ, y la escalera hasta S³' },
    preset: { angle: 60 },
  },
  {
    title: { en: 'S² → ℂ: circles go to circles', es: 'S² → ℂ: circunferencias en circunferencias' },
    preset: { circle: 'latitude', place: 30 },
  },
  {
    title: { en: 'A rotation of S² is a Möbius map', es: 'Un giro de S² es una transformación de Möbius' },
    preset: { q: [0.5, 0.5, 0.5, 0.5] },
  },
  {
    title: { en: '“With any centre”: the sphere over c', es: '«Con cualquier centro»: la esfera sobre c' },
    preset: { q: TILTED_Q },
  },
  {
    title: { en: 'S³ → ℝ³ and the Hopf fibration', es: 'S³ → ℝ³ y la fibración de Hopf' },
    preset: { base: [0, 0, 1, 0, 1, 0, 0, 0, -1, -1, 0, 0, 0, -1, 0] },
  },
];
