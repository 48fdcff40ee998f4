/**
 * The `slerp` scene's sentences, English and Spanish: the panel, the view's labels, the derivation's
 * titles and notes, and the spoken summary. `{slot}` templates are filled with `fill`
 * (src/app/format.ts). In the scene's own DOM, `q_s`, `q_f` and `q_t` are written with real
 * subscripts (`richParts`); text the shell shows as plain text (derivation notes, step titles,
 * control labels) names the ends in words instead.
 */
import type { Text } from '../../app/types';

export const TEXT = {
  method: {
    slerp: { en: 'SLERP', es: 'SLERP' },
    nlerp: { en: 'NLERP', es: 'NLERP' },
    euler: { en: 'Euler xyz', es: 'Euler xyz' },
  },
  play: { en: 'Play', es: 'Reproducir' },
  pause: { en: 'Pause', es: 'Pausa' },
  toStart: { en: 'Back to the start', es: 'Volver al inicio' },
  infinity: { en: '−1 (at infinity)', es: '−1 (en el infinito)' },
  speedTitle: { en: 'Angular speed |ω(t)|', es: 'Velocidad angular |ω(t)|' },
  speedAxis: { en: '|ω| (rad per pass)', es: '|ω| (rad por pasada)' },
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
  longWay: {
    en: 'long way: the body turns by more than 180°',
    es: 'camino largo: el cuerpo gira más de 180°',
  },
  precisionTitle: {
    en: 'Precision: error against float64, over many frames',
    es: 'Precisión: error frente a float64, en muchos fotogramas',
  },
  precisionDesc: {
    en: 'Rotation error in radians (log scale) against the frame number (log scale): q_t evaluated from the ends each frame, and accumulated as q ← q·dq. Reference: float64 evaluated from the ends.',
    es: 'Error de giro en radianes (escala logarítmica) frente al número de fotograma (escala logarítmica): q_t evaluado desde los extremos en cada fotograma, y acumulado como q ← q·dq. Referencia: float64 evaluado desde los extremos.',
  },
  errorAxis: { en: 'error (rad)', es: 'error (rad)' },
  frames: { en: 'frame', es: 'fotograma' },
  direct32: { en: 'float32, from the ends', es: 'float32, desde los extremos' },
  acc32: { en: 'float32, q ← q·dq', es: 'float32, q ← q·dq' },
  acc64: { en: 'float64, q ← q·dq', es: 'float64, q ← q·dq' },
  onePixel: { en: '1 px at 1000 px', es: '1 px a 1000 px' },
  bodyIn: { en: 'The body is drawn with {arith}.', es: 'El cuerpo se dibuja con {arith}.' },
  howTitle: { en: 'How this is computed', es: 'Cómo se calcula' },
  how: [
    {
      en: 'θ is computed as 2·atan2(|q_s − q_f|, |q_s + q_f|), accurate at every angle: arccos of the dot product returns exactly 0 once θ is below about 1e-8, and the weights would become 0/0.',
      es: 'θ se calcula como 2·atan2(|q_s − q_f|, |q_s + q_f|), preciso en todo ángulo: el arccos del producto escalar da exactamente 0 en cuanto θ baja de unos 1e-8, y los pesos serían 0/0.',
    },
    {
      en: 'SLERP itself is evaluated in half-angle form, without dividing by sin θ, so ends that almost coincide need no special case; the α and μ shown there come from their Taylor series.',
      es: 'El propio SLERP se evalúa en la forma del ángulo mitad, sin dividir por sen θ, así que unos extremos casi iguales no necesitan un caso aparte; los α y μ que se muestran ahí salen de su serie de Taylor.',
    },
    {
      en: 'float32 is emulated: the same algorithm, with every operation rounded to float32.',
      es: 'float32 se emula: el mismo algoritmo, con cada operación redondeada a float32.',
    },
    {
      en: 'The speeds are |ω| = 2|q̇|, from the derivative of each path; the totals integrate them over t (Simpson’s rule).',
      es: 'Las velocidades son |ω| = 2|q̇|, de la derivada de cada camino; los totales las integran en t (regla de Simpson).',
    },
  ],
  aaSummary: { en: 'Set q_s / q_f by axis and angle', es: 'Fijar q_s / q_f por eje y ángulo' },
  aaStart: { en: 'Start q_s', es: 'Inicio q_s' },
  aaFinal: { en: 'Final q_f', es: 'Final q_f' },
  aaAxis: { en: 'Axis', es: 'Eje' },
  aaAngle: { en: 'Angle (°)', es: 'Ángulo (°)' },
  aaApply: { en: 'Apply', es: 'Aplicar' },
  aaApplyStart: { en: 'Apply the start', es: 'Aplicar el inicio' },
  aaApplyFinal: { en: 'Apply the end', es: 'Aplicar el final' },
  aaZeroAxis: {
    en: 'The axis cannot be zero: give x, y or z a value.',
    es: 'El eje no puede ser cero: dé un valor a x, y o z.',
  },
  aaNotNumber: { en: 'Enter a number in every field.', es: 'Escriba un número en cada campo.' },
  aaAngleRange: {
    en: 'The angle must be between −360° and 360°.',
    es: 'El ángulo debe estar entre −360° y 360°.',
  },
} satisfies Record<string, Text | readonly Text[] | Record<string, Text>>;

/** The derivation's titles and notes (plain text, `{slot}` templates). */
export const DERIV = {
  endsTitle: { en: 'Two orientations', es: 'Dos orientaciones' },
  endsNote: {
    en: 'Unit quaternions: each is a rotation, and q and −q are the same one. The rotation from the start to the end is {deg}°.',
    es: 'Cuaterniones unitarios: cada uno es un giro, y q y −q son el mismo. El giro del inicio al final es de {deg}°.',
  },
  angleTitle: { en: 'The angle on S³', es: 'El ángulo en S³' },
  angleNote: {
    en: 'Here · is the dot product of ℝ⁴ (the lecture’s • also means the ℝ³ dot in the product formula). θ is the angle on S³, half the rotation angle: the body turns by 2θ = {turn}°.',
    es: 'Aquí · es el producto escalar de ℝ⁴ (el • de la lección también es el producto escalar de ℝ³ en la fórmula del producto). θ es el ángulo en S³, la mitad del ángulo de giro: el cuerpo gira 2θ = {turn}°.',
  },
  systemTitle: { en: 'The lecture’s linear system', es: 'El sistema lineal de la lección' },
  systemNote: {
    en: 'From the dot products of q with the start and the end, cos(tθ) and cos((1 − t)θ); its determinant is sin²θ, so it has one solution when sin θ ≠ 0.',
    es: 'De los productos escalares de q con el inicio y el final, cos(tθ) y cos((1 − t)θ); su determinante es sen²θ, así que tiene una única solución si sen θ ≠ 0.',
  },
  antipodalTitle: { en: 'Antipodal ends: sin θ = 0', es: 'Extremos antipodales: sen θ = 0' },
  antipodalNote: {
    en: 'Here the weights α and μ do not exist (0/0): every great circle through the start passes through its opposite, and each of its two halves between them has length π, so no path is singled out. This lab takes the circle of the formula above; the body makes a full turn and comes back to the same orientation.',
    es: 'Aquí los pesos α y μ no existen (0/0): todo círculo máximo que pasa por el inicio pasa también por su opuesto, y cada una de sus dos mitades entre ellos mide π, así que ningún camino queda elegido. Este laboratorio toma el círculo de la fórmula de arriba; el cuerpo da una vuelta completa y vuelve a la misma orientación.',
  },
  weightsTitle: { en: 'The weights at t = {t}', es: 'Los pesos en t = {t}' },
  nearEqualNote: {
    en: 'The ends almost coincide (θ ≈ 0): the quotient is 0/0 in floating point, so the weights shown come from their Taylor series s(1 + (1 − s²)θ²/6), which tend to 1 − t and t.',
    es: 'Los extremos casi coinciden (θ ≈ 0): el cociente es 0/0 en coma flotante, así que los pesos mostrados salen de su serie de Taylor s(1 + (1 − s²)θ²/6), que tienden a 1 − t y t.',
  },
  pointTitle: { en: 'The intermediate orientation', es: 'La orientación intermedia' },
  normTitle: { en: 'The path stays on S³ (checked live)', es: 'El camino sigue en S³ (comprobado en vivo)' },
  normNote: {
    en: 'Its norm minus 1 is {err} in float64. The lecture’s exercise: the trigonometric identities give exactly 1.',
    es: 'Su norma menos 1 es {err} en float64. El ejercicio de la lección: las identidades trigonométricas dan exactamente 1.',
  },
  speedTitle: {
    en: 'Angular speed at t = {t} (rad per pass)',
    es: 'Velocidad angular en t = {t} (rad por pasada)',
  },
  speedNote: {
    en: '(0, ω) = 2 q̇ q̄, so |ω| = 2|q̇| for a unit path. SLERP turns at one constant rate; NLERP runs the same arc, slow at the ends and fast in the middle; Euler-angle interpolation (each of the three angles linear in t) leaves the arc. Total angle turned: SLERP {slerp}°, NLERP {nlerp}°, Euler {euler}°.',
    es: '(0, ω) = 2 q̇ q̄, así que |ω| = 2|q̇| para un camino unitario. SLERP gira a un ritmo constante; NLERP recorre el mismo arco, lento en los extremos y rápido en el medio; la interpolación de ángulos de Euler (cada uno de los tres ángulos lineal en t) se sale del arco. Ángulo total girado: SLERP {slerp}°, NLERP {nlerp}°, Euler {euler}°.',
  },
  speedErratum: {
    en: 'The lecture calls the SLERP arc “the fastest way”. On S³ it is the shortest path and SLERP runs it at constant speed; as a path of rotations it is the shortest only when the dot product of the ends is not negative (see the short arc).',
    es: 'La lección llama al arco de SLERP «el camino más rápido». En S³ es el camino más corto y SLERP lo recorre a velocidad constante; como camino de giros solo es el más corto si el producto escalar de los extremos no es negativo (vea el arco corto).',
  },
  shortTitle: { en: 'The short arc: the end or its opposite', es: 'El arco corto: el final o su opuesto' },
  shortNote: {
    en: 'The end and its opposite are one orientation, two points of S³. The arc to one of them is at most π/2 long on S³ (a turn of at most 180°), the arc to the other at least π/2 (both are π/2 on the tie, where the dot product is 0). Now the body turns by {turn}°{long}.',
    es: 'El final y su opuesto son una orientación, dos puntos de S³. El arco a uno de ellos mide a lo sumo π/2 en S³ (un giro de a lo sumo 180°), el arco al otro al menos π/2 (los dos miden π/2 en el empate, donde el producto escalar es 0). Ahora el cuerpo gira {turn}°{long}.',
  },
  longWay: { en: ', more than 180°: the long way round', es: ', más de 180°: el camino largo' },
  shortErratum: {
    en: 'The lecture’s formula joins the two ends as given. When their dot product is negative that arc is the long way in SO(3): replace the end by its opposite (the same orientation) to take the short one.',
    es: 'La fórmula de la lección une los dos extremos tal cual. Si su producto escalar es negativo, ese arco es el camino largo en SO(3): se cambia el final por su opuesto (la misma orientación) para tomar el corto.',
  },
  tie: { en: 'a tie: not flipped', es: 'empate: no se cambia' },
  kept: { en: 'kept', es: 'se conserva' },
  raw: { en: 'the formula as printed: ', es: 'la fórmula tal cual: ' },
  familyTitle: { en: 'The “double” family', es: 'La familia «doble»' },
  familyNote: {
    en: 'Each frame turns every point of the body (the dots on it) by x ↦ q x q̄ with that frame’s q; q and −q give the same points.',
    es: 'Cada fotograma gira cada punto del cuerpo (los puntos sobre él) por x ↦ q x q̄ con la q de ese fotograma; q y −q dan los mismos puntos.',
  },
  precisionTitle: { en: 'Resolution: float32 and float64', es: 'Resolución: float32 y float64' },
  precisionNote: {
    en: 'The lecture’s warning about resolution, measured over {frames} frames: evaluating the path from its two ends every frame in float32 is off by about {direct} rad, invisible; multiplying by a small step frame after frame (q ← q·dq) drifts, to {acc} rad in float32. Rule: evaluate from the key orientations, never accumulate.{body}',
    es: 'La advertencia de la lección sobre la resolución, medida en {frames} fotogramas: evaluar el camino desde sus dos extremos en cada fotograma en float32 se desvía unos {direct} rad, invisible; multiplicar por un paso pequeño fotograma a fotograma (q ← q·dq) deriva, hasta {acc} rad en float32. Regla: evaluar desde las orientaciones clave, nunca acumular.{body}',
  },
  bodyF32: {
    en: ' The body is now drawn with float32 SLERP.',
    es: ' El cuerpo se dibuja ahora con SLERP en float32.',
  },
} satisfies Record<string, Text>;

/** The spoken summary (`describe`). */
export const SAY = {
  main: {
    en: 'SLERP at t = {t}: the orientation is {q}. The body turns {turn}° in all, at a constant {speed} rad per pass.',
    es: 'SLERP en t = {t}: la orientación es {q}. El cuerpo gira {turn}° en total a velocidad constante {speed} rad por pasada.',
  },
  flipped: {
    en: 'The dot product of the ends is negative: the opposite of the end is used, the short arc.',
    es: 'El producto escalar de los extremos es negativo: se usa el opuesto del final, el arco corto.',
  },
  long: {
    en: 'Long arc: the body turns by more than 180°.',
    es: 'Arco largo: el cuerpo gira más de 180°.',
  },
  playing: { en: 'Playing.', es: 'Reproduciendo.' },
} satisfies Record<string, Text>;

/** A piece of text: plain, or a letter set as a subscript. */
export type RichPart = string | { readonly sub: string };

/** Splits `q_s`, `q_f`, `q_t` (and any x_y of one letter) into text and subscripts, for the scene's DOM. */
export function richParts(text: string): RichPart[] {
  const out: RichPart[] = [];
  const re = /([A-Za-zα-ω])_([A-Za-z0-9])/g;
  let last = 0;
  for (let m = re.exec(text); m; m = re.exec(text)) {
    out.push(text.slice(last, m.index) + m[1]);
    out.push({ sub: m[2] });
    last = m.index + m[0].length;
  }
  out.push(text.slice(last));
  return out.filter((p) => p !== '');
}
