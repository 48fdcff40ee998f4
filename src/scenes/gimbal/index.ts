/**
 * Scene `gimbal` (lecture 2.1 h, corrected as docs/lecture-notes.md W4 and W6 say): a three-ring
 * gimbal that locks up when its middle angle reaches the singular value, beside a quaternion that
 * does not. Only the `defineScene` call: `load` brings the rest as its own chunk.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'gimbal',
  order: 3,
  title: { en: 'Euler angles and gimbal lock', es: 'Ángulos de Euler y bloqueo del cardán' },
  summary: {
    en: 'Three nested rings lose a degree of freedom when the middle angle reaches ±90°; the quaternion does not (2.1 h)',
    es: 'Tres anillos anidados pierden un grado de libertad cuando el ángulo del medio llega a ±90°; el cuaternión no (2.1 h)',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
