/**
 * Scene `reflections` (lecture 2.1 a–g and the proof of Theorem 2.1): up to four planes, the chiral
 * body and its images, and what their reflections compose to.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'reflections',
  order: 2,
  title: { en: 'Reflections', es: 'Reflexiones' },
  summary: {
    en: 'Two mirrors make a rotation or a translation; four make any screw motion (2.1, Theorem 2.1)',
    es: 'Dos espejos dan un giro o una traslación; cuatro, cualquier movimiento helicoidal (2.1, teorema 2.1)',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
