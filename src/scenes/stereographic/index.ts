/**
 * Scene `stereographic` (lecture 2.1's "stereographic projection(s)"): S¹ → ℝ, S² → ℂ, rotations of
 * S² as Möbius maps, the print's "with any centre" corrected, and the Hopf fibration of S³. Small: it
 * is in the main chunk; `load` brings the rest as the scene's own chunk.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'stereographic',
  order: 6,
  title: { en: 'Stereographic projections', es: 'Proyecciones estereográficas' },
  summary: {
    en: 'S¹ → ℝ, S² → ℂ, rotations as Möbius maps, the Hopf fibration (2.1)',
    es: 'S¹ → ℝ, S² → ℂ, giros como transformaciones de Möbius, la fibración de Hopf (2.1)',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
