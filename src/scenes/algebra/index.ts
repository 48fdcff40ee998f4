/**
 * Scene `algebra`: the quaternion algebra of lecture sections 1.1 and 1.2. Only this small
 * definition is in the main chunk; `./scene.ts` is the scene's own chunk.
 */
import { defineScene } from '../../kit/types';
import { PARAMS, STEPS } from './params';

export default defineScene({
  id: 'algebra',
  order: 1,
  title: { en: 'Quaternion algebra', es: 'Álgebra de cuaterniones' },
  summary: {
    en: 'Lecture 1.1–1.2: the product, norms, i, j, k, and the matrices of p ↦ qp, p ↦ pq and r ↦ q r q⁻¹.',
    es: 'Lección 1.1–1.2: el producto, las normas, i, j, k y las matrices de p ↦ qp, p ↦ pq y r ↦ q r q⁻¹.',
  },
  params: PARAMS,
  steps: STEPS,
  load: () => import('./scene'),
});
