/**
 * Scene `double-cover` (lecture 2.2: SO(3) ≅ S³/{±1} ≅ ℝP³): q and −q on the stereographically
 * projected S³, and, beyond the lecture, the 720° loop and Dirac's belt trick. In the main chunk;
 * `load` brings the rest.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'double-cover',
  order: 4,
  title: { en: 'The double cover', es: 'El recubrimiento doble' },
  summary: {
    en: 'q and −q are one rotation, SO(3) ≅ S³/{±1} (2.2); beyond the lecture, the 720° loop and the belt trick',
    es: 'q y −q son un mismo giro, SO(3) ≅ S³/{±1} (2.2); más allá del texto, el lazo de 720° y el truco del cinturón',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
