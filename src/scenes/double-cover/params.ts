/**
 * The double-cover scene's parameters and presenter steps, each step with the parameters its figure
 * needs (in the main chunk: keep it small). θ is in degrees in the URL, the controls and the whole
 * scene; the model turns it into radians once.
 */
import type { ParamsOf, ParamSpecs, StepSpec } from '../../kit/types';

export const PARAMS = {
  axis: {
    kind: 'vec3',
    label: { en: 'Rotation axis u', es: 'Eje de giro u' },
    default: [0, 0, 1],
    nonzero: true,
    maxAbs: 1e3,
    help: {
      en: 'The direction of the rotation axis (normalised). The rotation turns counter-clockwise seen from the tip of u.',
      es: 'La dirección del eje de giro (se normaliza). El giro es antihorario visto desde la punta de u.',
    },
  },
  angle: {
    kind: 'number',
    label: { en: 'Rotation angle θ', es: 'Ángulo de giro θ' },
    unit: '°',
    default: 120,
    min: 0,
    max: 720,
    step: 1,
    help: {
      en: 'θ from 0 to 720° (two full turns): q = (cos θ/2, sin θ/2 u) reaches −1 at 360° and is back at 1 only at 720°.',
      es: 'θ de 0 a 720° (dos vueltas): q = (cos θ/2, sen θ/2 u) llega a −1 a los 360° y vuelve a 1 solo a los 720°.',
    },
  },
  untwist: {
    kind: 'number',
    label: { en: 'Belt untwisted', es: 'Cinturón destorcido' },
    default: 0,
    min: 0,
    max: 1,
    step: 0.01,
    control: false,
    help: {
      en: 'How far the belt trick has untwisted the belt (0 to 1); only at 720°, where it can be undone.',
      es: 'Cuánto ha destorcido el truco del cinturón (0 a 1); solo a 720°, donde se puede deshacer.',
    },
  },
} as const satisfies ParamSpecs;

export type Params = ParamsOf<typeof PARAMS>;

/** Steps 1, 2 and 6: a third of a turn, the belt twisted by it (the scene's defaults). */
const START = { angle: 120, untwist: 0 } as const;

/**
 * The steps, each with its figure as it looks at the end of the step's animation: step 3 at 360°
 * (q = −1), step 4 at 720° (q = 1 again), step 5 at 720° with the belt untwisted.
 */
export const STEPS: readonly StepSpec<Params>[] = [
  { title: { en: 'The projected S³', es: 'S³ proyectada' }, preset: START },
  { title: { en: 'q and −q: one rotation', es: 'q y −q: un solo giro' }, preset: START },
  {
    title: { en: 'The 360° loop ends at −1', es: 'El lazo de 360° acaba en −1' },
    preset: { angle: 360, untwist: 0 },
  },
  {
    title: { en: 'The 720° loop returns to 1', es: 'El lazo de 720° vuelve a 1' },
    preset: { angle: 720, untwist: 0 },
  },
  { title: { en: 'The belt trick', es: 'El truco del cinturón' }, preset: { angle: 720, untwist: 1 } },
  { title: { en: 'SO(3) ≅ S³/{±1} ≅ ℝP³', es: 'SO(3) ≅ S³/{±1} ≅ ℝP³' }, preset: START },
];
