/**
 * Scene `slerp` (lecture 2.2): a body turned by SLERP beside NLERP and Euler-angle LERP, the arc on
 * S³, the short arc, and float32 against float64. The registry lists this small declaration; the
 * scene itself loads as its own chunk.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'slerp',
  order: 5,
  title: { en: 'SLERP: interpolating rotations', es: 'SLERP: interpolar giros' },
  summary: {
    en: 'A body turned along the great arc of S³, at constant speed, beside NLERP and Euler angles',
    es: 'Un cuerpo girado por el arco máximo de S³, a velocidad constante, junto a NLERP y ángulos de Euler',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
