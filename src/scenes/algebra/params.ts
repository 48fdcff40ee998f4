/**
 * The algebra scene's parameters and presenter steps (in the main chunk: keep it small). p and q are
 * quaternions, scalar first; u1, u2 are the pair picked in the i, j, k table.
 */
import type { ParamsOf, ParamSpecs, StepSpec } from '../../kit/types';

/** The units of the multiplication table. */
export const UNITS = ['1', 'i', 'j', 'k'] as const;

export const PARAMS = {
  p: {
    kind: 'quat',
    default: [0.5, 1, 0, 0],
    maxAbs: 5,
    label: { en: 'p', es: 'p' },
    help: {
      en: 'The first quaternion p = (p₀, x), scalar first.',
      es: 'El primer cuaternión p = (p₀, x), con la parte escalar primero.',
    },
  },
  q: {
    kind: 'quat',
    default: [1, 0, 1, 1],
    maxAbs: 5,
    nonzero: true,
    label: { en: 'q', es: 'q' },
    help: {
      en: 'The second quaternion q = (q₀, y), scalar first; not zero (its inverse and polar form are shown).',
      es: 'El segundo cuaternión q = (q₀, y), con la parte escalar primero; no nulo (se muestran su inverso y su forma polar).',
    },
  },
  u1: {
    kind: 'enum',
    default: 'i',
    options: UNITS,
    control: false,
    label: { en: 'First unit', es: 'Primera unidad' },
  },
  u2: {
    kind: 'enum',
    default: 'j',
    options: UNITS,
    control: false,
    label: { en: 'Second unit', es: 'Segunda unidad' },
  },
} as const satisfies ParamSpecs;

export type Params = ParamsOf<typeof PARAMS>;

/** The example every step but the pure one and the table shows (the defaults). */
const EXAMPLE = { p: PARAMS.p.default, q: PARAMS.q.default } as const;

/**
 * Each step's preset is its figure: the example p, q; pure ones at (5)–(6); the pair i, j in the
 * table. A URL with only `step` opens the step so; keys and messages glide there.
 */
export const STEPS: readonly StepSpec<Params>[] = [
  {
    title: { en: 'Quaternions and the Hamilton product', es: 'Cuaterniones y el producto de Hamilton' },
    preset: EXAMPLE,
  },
  { title: { en: 'ℍ as ℝ⁴ and as ℂ²', es: 'ℍ como ℝ⁴ y como ℂ²' }, preset: EXAMPLE },
  { title: { en: 'Norm, conjugate, polar form', es: 'Norma, conjugado, forma polar' }, preset: EXAMPLE },
  { title: { en: 'pq ≠ qp', es: 'pq ≠ qp' }, preset: EXAMPLE },
  {
    title: { en: 'Norms, inverses, the group: (1)–(4)', es: 'Normas, inversos, el grupo: (1)–(4)' },
    preset: EXAMPLE,
  },
  {
    title: { en: 'Pure quaternions: (5)–(6)', es: 'Cuaterniones puros: (5)–(6)' },
    preset: { p: [0, 1, 0, 0], q: [0, 0.5, 1, 1] },
  },
  { title: { en: 'i, j, k: (7)', es: 'i, j, k: (7)' }, preset: { u1: 'i', u2: 'j' } },
  {
    title: { en: 'Left and right multiplication: (8)–(9)', es: 'Multiplicar a izquierda y derecha: (8)–(9)' },
    preset: EXAMPLE,
  },
  {
    title: { en: 'The rotation r ↦ qrq⁻¹: (10), (a)–(d)', es: 'El giro r ↦ qrq⁻¹: (10), (a)–(d)' },
    preset: EXAMPLE,
  },
];
