/**
 * Scene `stereographic` (lecture 2.1's "stereographic projection(s)"): S¹ → ℝ, S² → ℂ, the
 * lecture's "with any centre" read as the sphere placed over the centre, and, beyond the lecture,
 * rotations of S² as Möbius maps and the Hopf fibration of S³. Small: it is in the main chunk; `load`
 * brings the rest as the scene's own chunk.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'stereographic',
  order: 6,
  title: { en: 'Stereographic projections', es: 'Proyecciones estereográficas' },
  summary: {
    en: 'S¹ → ℝ, S² → ℂ and “with any centre” (2.1); beyond the lecture, rotations as Möbius maps and the Hopf fibration',
    es: 'S¹ → ℝ, S² → ℂ y «con cualquier centro» (2.1); más allá del texto, giros como transformaciones de Möbius y la fibración de Hopf',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
