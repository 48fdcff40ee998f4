/** The `slerp` scene's interface strings, English and Spanish. */
import type { Text } from '../../app/types';

export const TEXT = {
  method: {
    slerp: { en: 'SLERP', es: 'SLERP' },
    nlerp: { en: 'NLERP', es: 'NLERP' },
    euler: { en: 'Euler xyz', es: 'Euler xyz' },
  },
  play: { en: 'Play', es: 'Reproducir' },
  infinity: { en: '−1 (at infinity)', es: '−1 (en el infinito)' },
  pause: { en: 'Pause', es: 'Pausa' },
  toStart: { en: 'Back to q_s', es: 'Volver a q_s' },
  speedTitle: { en: 'Angular speed |ω(t)|', es: 'Velocidad angular |ω(t)|' },
  speedAxis: { en: 'rad per pass', es: 'rad por pasada' },
  speedDesc: {
    en: 'Plot of the angular speed of each interpolation against t: flat for SLERP.',
    es: 'Gráfica de la velocidad angular de cada interpolación frente a t: plana para SLERP.',
  },
  totals: { en: 'Total angle turned', es: 'Ángulo total girado' },
  circleTitle: {
    en: 'The path on S³: the great circle through q_s and q_f',
    es: 'El camino en S³: el círculo máximo por q_s y q_f',
  },
  circleDesc: {
    en: 'The plane of ℝ⁴ spanned by q_s and q_f cuts S³ in this circle. SLERP and NLERP move on it; Euler-angle interpolation leaves it (its projection falls inside).',
    es: 'El plano de ℝ⁴ generado por q_s y q_f corta S³ en este círculo. SLERP y NLERP se mueven sobre él; la interpolación de ángulos de Euler se sale (su proyección cae dentro).',
  },
  otherArc: { en: 'other arc', es: 'otro arco' },
  precisionTitle: {
    en: 'Precision: error against float64, over many frames',
    es: 'Precisión: error frente a float64, en muchos fotogramas',
  },
  precisionDesc: {
    en: 'Rotation error in radians (log scale) against the frame number: direct evaluation of q_t each frame, and accumulation q ← q·dq.',
    es: 'Error de rotación en radianes (escala logarítmica) frente al número de fotograma: evaluación directa de q_t en cada fotograma, y acumulación q ← q·dq.',
  },
  frames: { en: 'frame', es: 'fotograma' },
  direct32: { en: 'float32 direct', es: 'float32 directo' },
  acc32: { en: 'float32 q ← q·dq', es: 'float32 q ← q·dq' },
  acc64: { en: 'float64 q ← q·dq', es: 'float64 q ← q·dq' },
  onePixel: { en: '1 px at 1000 px', es: '1 px a 1000 px' },
  reference: { en: 'reference: float64 direct', es: 'referencia: float64 directo' },
  bodyIn: { en: 'The body is drawn with', es: 'El cuerpo se dibuja con' },
  longWay: {
    en: 'long way: the body turns by more than 180°',
    es: 'camino largo: el cuerpo gira más de 180°',
  },
  aaSummary: { en: 'Set q_s / q_f by axis and angle', es: 'Fijar q_s / q_f por eje y ángulo' },
  aaStart: { en: 'Start q_s', es: 'Inicio q_s' },
  aaFinal: { en: 'Final q_f', es: 'Final q_f' },
  aaAxis: { en: 'Axis', es: 'Eje' },
  aaAngle: { en: 'Angle (°)', es: 'Ángulo (°)' },
  aaApply: { en: 'Apply', es: 'Aplicar' },
  aaZeroAxis: {
    en: 'The axis cannot be zero: give x, y or z a value.',
    es: 'El eje no puede ser cero: da un valor a x, y o z.',
  },
  aaNotNumber: { en: 'Enter a number in every field.', es: 'Escribe un número en cada campo.' },
  aaAngleRange: {
    en: 'The angle must be between −360° and 360°.',
    es: 'El ángulo debe estar entre −360° y 360°.',
  },
} satisfies Record<string, Text | Record<string, Text>>;
