/**
 * The scene's defaults and presenter steps (small: index.ts imports it into the main chunk).
 */
import type { Text } from '../../app/types';

export const DEFAULTS = {
  axis: [0, 0, 1] as [number, number, number],
  angleDeg: 120,
} as const;

/** The parameters' URL names. */
export const P = { axis: 'axis', angle: 'angle', untwist: 'untwist' } as const;

export interface DoubleCoverStep {
  readonly title: Text;
  /** Which derivation lines are highlighted (by key). */
  readonly highlight: readonly string[];
}

export const STEPS: readonly DoubleCoverStep[] = [
  {
    title: { en: 'The projected S³', es: 'S³ proyectada' },
    highlight: ['projection'],
  },
  {
    title: { en: 'q and −q: one rotation', es: 'q y −q: un solo giro' },
    highlight: ['antipode', 'sameMatrix'],
  },
  {
    title: { en: 'The 360° loop ends at −1', es: 'El lazo de 360° acaba en −1' },
    highlight: ['loop'],
  },
  {
    title: { en: 'The 720° loop returns to 1', es: 'El lazo de 720° vuelve a 1' },
    highlight: ['loop'],
  },
  {
    title: { en: 'The belt trick', es: 'El truco del cinturón' },
    highlight: ['belt'],
  },
  {
    title: { en: 'SO(3) ≅ S³/{±1} ≅ ℝP³', es: 'SO(3) ≅ S³/{±1} ≅ ℝP³' },
    highlight: ['quotient'],
  },
];
