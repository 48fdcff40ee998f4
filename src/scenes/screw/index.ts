/**
 * Scene `screw`: rigid motions as dual quaternions, and ScLERP along the screw of Chasles' theorem
 * (the step after lecture 2.1 g and 2.2). The registry lists this small declaration; the scene itself
 * loads as its own chunk.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'screw',
  order: 7,
  title: { en: 'Dual quaternions and ScLERP', es: 'Cuaterniones duales y ScLERP' },
  summary: {
    en: 'Rigid motions as dual quaternions: a pose in eight numbers, composing by multiplying, the screw of every motion, ScLERP along it at constant speed, blending without the candy wrapper',
    es: 'Movimientos rígidos como cuaterniones duales: una posición en ocho números, componer multiplicando, el movimiento helicoidal de cada movimiento, ScLERP por él a velocidad constante, mezclar sin el envoltorio de caramelo',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
