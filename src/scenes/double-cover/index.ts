/**
 * Scene `double-cover` (lecture 2.2: SO(3) ≅ S³/{±1} ≅ ℝP³): q and −q on the stereographically
 * projected S³, the 720° loop, and Dirac's belt trick. In the main chunk; `load` brings the rest.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'double-cover',
  order: 4,
  title: { en: 'The double cover', es: 'El recubrimiento doble' },
  summary: {
    en: 'q and −q are one rotation: the 720° loop and the belt trick (2.2, SO(3) ≅ S³/{±1})',
    es: 'q y −q son un mismo giro: el lazo de 720° y el truco del cinturón (2.2, SO(3) ≅ S³/{±1})',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
