/**
 * Every sentence of the scene but its parameter labels (params.ts): derivation titles, notes and
 * errata, the readout, the panel and the view's labels, in English and Spanish. `{slot}`s are
 * filled with `fill` (plain text); TeX never comes from here.
 */
import { fill } from '../../app/format';
import type { Text } from '../../app/types';

/** A `Text` with the same slots filled in both languages. */
export function fillText(t: Text, slots: Readonly<Record<string, string | number>>): Text {
  return { en: fill(t.en, slots), es: fill(t.es, slots) };
}

/** The double-cover scene's step that states Theorem 2.1 (the proof at step 6 links to it). */
export const THEOREM_STATEMENT_STEP = 1;

export const TYPE_NAMES: Readonly<Record<string, Text>> = {
  identity: { en: 'the identity', es: 'la identidad' },
  reflection: { en: 'a reflection', es: 'una reflexión' },
  rotation: { en: 'a rotation', es: 'un giro' },
  translation: { en: 'a translation', es: 'una traslación' },
  screw: { en: 'a screw motion', es: 'un movimiento helicoidal' },
  'glide-reflection': { en: 'a glide reflection', es: 'una reflexión con deslizamiento' },
  rotoreflection: { en: 'a rotoreflection', es: 'una rotorreflexión' },
};

export const STR = {
  // ---- Derivation: one plane (2.1 d, e) ----
  oneTitle: { en: 'One reflection (2.1 d)', es: 'Una reflexión (2.1 d)' },
  oneNote: {
    en: 'Plane 1 is x·n = d. The body goes to its mirror image: the other hand, which no motion reaches.',
    es: 'El plano 1 es x·n = d. El cuerpo va a su imagen especular: la otra mano, que ningún movimiento alcanza.',
  },
  oneErratum: {
    en: 'The printed formula reads S(x) = x + 2(d x·n)n: it drops the minus sign. Without it the map is not even an involution.',
    es: 'La fórmula impresa dice S(x) = x + 2(d x·n)n: le falta el signo menos. Sin él la aplicación ni siquiera es una involución.',
  },
  matrixDerivTitle: { en: 'Its 4x4 matrix, derived (2.1 d)', es: 'Su matriz 4x4, deducida (2.1 d)' },
  matrixDerivNote: {
    en: 'Expand: 2(d − x·n)n = 2dn − 2n(nᵀx), so S(x) = 2dn + (I − 2nnᵀ)x. In homogeneous coordinates, the “1” first, (1, x) goes to (1, S(x)): that is the matrix [[1, 0], [2dn, I − 2nnᵀ]].',
    es: 'Desarrolle: 2(d − x·n)n = 2dn − 2n(nᵀx), así que S(x) = 2dn + (I − 2nnᵀ)x. En coordenadas homogéneas, con el «1» delante, (1, x) va a (1, S(x)): esa es la matriz [[1, 0], [2dn, I − 2nnᵀ]].',
  },
  matrixTitle: { en: 'Its 4x4 matrix, here', es: 'Su matriz 4x4, aquí' },
  detTitle: { en: 'Its determinant is −1', es: 'Su determinante es −1' },
  detNote: {
    en: 'Â = I − 2nnᵀ sends n to −n and fixes every w ⊥ n: its eigenvalues are −1, 1, 1, so det Â = −1, and the 4x4 matrix (first row 1, 0, 0, 0) has the same determinant. Â is also symmetric and orthogonal (ÂÂᵀ = I): an isometry that reverses orientation. (The print’s “de(Â)” is det.)',
    es: 'Â = I − 2nnᵀ lleva n a −n y fija cada w ⊥ n: sus autovalores son −1, 1, 1, así que det Â = −1, y la matriz 4x4 (primera fila 1, 0, 0, 0) tiene el mismo determinante. Â es además simétrica y ortogonal (ÂÂᵀ = I): una isometría que invierte la orientación. (El «de(Â)» impreso es det.)',
  },
  quatTitle: { en: 'In quaternions, derived (2.1 e)', es: 'Con cuaterniones, deducida (2.1 e)' },
  quatNote: {
    en: 'For pure quaternions, n x = (−n·x, n×x). Then (n×x)·n = 0, and (n×x)×n = x − (x·n)n because |n| = 1: so n x n = (0, x − 2(x·n)n), the reflection in the plane x·n = 0 through the origin. Since n̄ = −n, −n x n̄ = n x n.',
    es: 'Para cuaterniones puros, n x = (−n·x, n×x). Además (n×x)·n = 0 y (n×x)×n = x − (x·n)n porque |n| = 1: así n x n = (0, x − 2(x·n)n), la reflexión en el plano x·n = 0 que pasa por el origen. Como n̄ = −n, −n x n̄ = n x n.',
  },
  quatHereTitle: { en: 'In quaternions, here', es: 'Con cuaterniones, aquí' },
  quatHereNote: {
    en: 'The current normal n applied to i, j and k.',
    es: 'La normal actual n aplicada a i, j y k.',
  },
  quatOffTitle: {
    en: 'In quaternions (2.1 e), off the origin',
    es: 'Con cuaterniones (2.1 e), fuera del origen',
  },
  quatOffNote: {
    en: 'n x n alone is the reflection in the parallel plane through the origin (d = 0); the translation 2dn moves it to x·n = d.',
    es: 'n x n sola es la reflexión en el plano paralelo por el origen (d = 0); la traslación 2dn la lleva a x·n = d.',
  },
  examplesTitle: { en: 'The lecture’s worked examples', es: 'Los ejemplos de la lección' },
  examplesNote: {
    en: 'The reflection in the yz-plane (n = i), computed: it fixes j and k and sends i to −i.',
    es: 'La reflexión en el plano yz (n = i), calculada: fija j y k y lleva i a −i.',
  },

  // ---- Derivation: the composite ----
  compositeTitle: { en: 'The composite, plane 1 first', es: 'La composición, primero el plano 1' },
  compositeNote: {
    en: 'Matrices in the lecture’s layout [[1, 0], [v, Â]]; the product runs right to left, so plane 1 acts first.',
    es: 'Matrices con la disposición de la lección [[1, 0], [v, Â]]; el producto va de derecha a izquierda: actúa primero el plano 1.',
  },
  condTitle: { en: 'Ill-conditioned axis', es: 'Eje mal condicionado' },
  condNote: {
    en: 'The planes are nearly parallel: the motion is almost a translation, and its axis lies far away. An error ε in a normal turns the axis by about ε/θ and moves it by about |p|·ε/θ: a relative shift of ε/θ, here {shift} for ε = 10⁻⁷. The view draws the body from the composed matrix, which is well-conditioned.',
    es: 'Los planos son casi paralelos: el movimiento es casi una traslación, y su eje está lejos. Un error ε en una normal gira el eje del orden de ε/θ y lo desplaza del orden de |p|·ε/θ: un desplazamiento relativo de ε/θ, aquí {shift} para ε = 10⁻⁷. La vista dibuja el cuerpo con la matriz compuesta, que está bien condicionada.',
  },
  coincidentTitle: {
    en: 'Coincident planes: the identity (2.1 g)',
    es: 'Planos coincidentes: la identidad (2.1 g)',
  },
  coincidentNote: {
    en: 'A reflection undoes itself. (n, d) and (−n, −d) are the same plane.',
    es: 'Una reflexión se deshace a sí misma. (n, d) y (−n, −d) son el mismo plano.',
  },
  parallelTitle: {
    en: 'Parallel planes: a translation by twice their distance (2.1 g)',
    es: 'Planos paralelos: una traslación del doble de su distancia (2.1 g)',
  },
  parallelNote: {
    en: 'From plane 1 towards plane 2, length {len} = 2 × {dist}.',
    es: 'Del plano 1 hacia el plano 2, longitud {len} = 2 × {dist}.',
  },
  parallelFlipped: {
    en: ' Here n₂ = −n₁, so d₂ is read as −d₂.',
    es: ' Aquí n₂ = −n₁, así que d₂ se lee como −d₂.',
  },
  intersectTitle: {
    en: 'Intersecting planes: a rotation by 2φ about their line (2.1 g)',
    es: 'Planos que se cortan: un giro de 2φ alrededor de su recta (2.1 g)',
  },
  intersectNote: {
    en: 'The axis is the planes’ line of intersection, through p; the sense is from n₁ towards n₂, counter-clockwise seen from the tip of u looking back at the origin.',
    es: 'El eje es la recta de intersección de los planos, por p; el sentido va de n₁ hacia n₂, antihorario visto desde la punta de u mirando hacia el origen.',
  },
  obtuseNote: {
    en: ' Here φ > 90°, so 2φ = {twoPhi} is more than a half-turn: the same rotation is 360° − 2φ = {rest} about −u. The view plays that shorter turn, and the readout gives it.',
    es: ' Aquí φ > 90°, así que 2φ = {twoPhi} pasa de media vuelta: el mismo giro es 360° − 2φ = {rest} alrededor de −u. La vista reproduce ese giro más corto, y la lectura lo da.',
  },
  quatRotTitle: { en: 'The quaternion of the rotation (2.1 f)', es: 'El cuaternión del giro (2.1 f)' },
  quatRotNote: {
    en: 'S₂∘S₁(x) = (n₂n₁) x (n₂n₁)⁻¹, and −n₂n₁ gives the same rotation: the polar form with θ = 2φ.',
    es: 'S₂∘S₁(x) = (n₂n₁) x (n₂n₁)⁻¹, y −n₂n₁ da el mismo giro: la forma polar con θ = 2φ.',
  },
  linearTitle: { en: 'Its linear part', es: 'Su parte lineal' },
  linearNote: {
    en: 'The planes miss the origin, so the axis does too: the rotation R_q about the parallel axis through the origin, conjugated by the shift to p.',
    es: 'Los planos no pasan por el origen, ni el eje: el giro R_q alrededor del eje paralelo por el origen, conjugado por el desplazamiento a p.',
  },

  // ---- Derivation: the proof of Theorem 2.1 (step 6) ----
  proofTitle: { en: 'The proof of Theorem 2.1', es: 'La demostración del teorema 2.1' },
  proofNeeds: {
    en: 'The proof needs two planes through the origin (d₁ = d₂ = 0) that meet: set them, or go back to this step.',
    es: 'La demostración necesita dos planos por el origen (d₁ = d₂ = 0) que se corten: fíjelos, o vuelva a este paso.',
  },
  statementTitle: {
    en: 'Theorem 2.1, the statement',
    es: 'Teorema 2.1, el enunciado',
  },
  statementNote: {
    en: 'For q = (cos θ/2, sin θ/2 u) with u a unit vector, R_q(x) = q x q⁻¹ is the rotation by θ about u. The double-cover scene states it and shows it at work (its step {step}); here it is proved with two reflections.',
    es: 'Para q = (cos θ/2, sen θ/2 u) con u unitario, R_q(x) = q x q⁻¹ es el giro de ángulo θ alrededor de u. La escena del recubrimiento doble lo enuncia y lo muestra en acción (su paso {step}); aquí se demuestra con dos reflexiones.',
  },
  hypTitle: {
    en: 'Theorem 2.1, proof: the hypothesis (corrected)',
    es: 'Teorema 2.1, demostración: la hipótesis (corregida)',
  },
  hypNote: {
    en: 'n₂ is n₁ turned by θ/2 about u: the planes meet at the angle θ/2, and q = (cos θ/2, sin θ/2 u).',
    es: 'n₂ es n₁ girado θ/2 alrededor de u: los planos forman el ángulo θ/2, y q = (cos θ/2, sen θ/2 u).',
  },
  hypErratum: {
    en: 'The printed proof assumes n₂·n₁ = cos(θ/2) and n₂×n₁ = sin(θ/2)u. With that hypothesis n₂n₁ = (−cos θ/2, sin θ/2 u) = −q̄, not −q, and S₂∘S₁ = R_q̄, the rotation by −θ. Taking n₁×n₂ = sin(θ/2)u, as here, makes the rest of the proof right.',
    es: 'La demostración impresa supone n₂·n₁ = cos(θ/2) y n₂×n₁ = sen(θ/2)u. Con esa hipótesis n₂n₁ = (−cos θ/2, sen θ/2 u) = −q̄, no −q, y S₂∘S₁ = R_q̄, el giro de −θ. Tomando n₁×n₂ = sen(θ/2)u, como aquí, el resto de la demostración es correcto.',
  },
  productTitle: { en: 'The product of the normals', es: 'El producto de las normales' },
  productNote: {
    en: 'For pure quaternions xy = (−x·y, x×y) (property 6), and n₂×n₁ = −n₁×n₂.',
    es: 'Para cuaterniones puros xy = (−x·y, x×y) (propiedad 6), y n₂×n₁ = −n₁×n₂.',
  },
  twoReflTitle: { en: 'Two reflections are a rotation', es: 'Dos reflexiones son un giro' },
  twoReflNote: {
    en: 'n₁n₂ is the conjugate of n₂n₁, a unit quaternion, hence its inverse. The minus signs of S_n(x) = −n x n̄ cancel in pairs: the lecture’s (−1)².',
    es: 'n₁n₂ es el conjugado de n₂n₁, un cuaternión unitario, luego su inverso. Los signos menos de S_n(x) = −n x n̄ se cancelan por pares: el (−1)² de la lección.',
  },
  senseTitle: { en: 'So R_q turns by θ about u', es: 'Así R_q gira θ alrededor de u' },
  senseNote: {
    en: 'R_q is the rotation by θ about u, counter-clockwise as seen from the tip of u looking back at the origin (the right-hand rule); the view plays it.',
    es: 'R_q es el giro de ángulo θ alrededor de u, en sentido antihorario visto desde la punta de u mirando hacia el origen (regla de la mano derecha); la vista lo reproduce.',
  },
  senseErratum: {
    en: 'Theorem 2.1 as printed says “clockwise”. Seen from the tip of u looking back at the origin, R_q turns counter-clockwise; the turn looks clockwise only to a viewer looking along +u, that is, standing behind the origin and facing the way u points.',
    es: 'El teorema 2.1 impreso dice «en sentido horario». Visto desde la punta de u mirando hacia el origen, R_q gira en sentido antihorario; el giro solo parece horario a quien mira a lo largo de +u, es decir, a quien está detrás del origen y mira hacia donde apunta u.',
  },

  // ---- Derivation: three and four planes, classification ----
  threeTitle: {
    en: 'Three reflections reverse orientation',
    es: 'Tres reflexiones invierten la orientación',
  },
  threeNote: {
    en: 'An odd number of reflections gives the other hand: a reflection, a glide reflection or a rotoreflection. No continuous motion reaches it, so the view shows the image only.',
    es: 'Un número impar de reflexiones da la otra mano: una reflexión, una reflexión con deslizamiento o una rotorreflexión. Ningún movimiento continuo la alcanza; la vista muestra solo la imagen.',
  },
  screwTitle: {
    en: 'Four planes: a screw motion (Chasles)',
    es: 'Cuatro planos: un movimiento helicoidal (Chasles)',
  },
  screwNote: {
    en: 'R turns by θ about the axis through p along u; h = v·u is the slide along it; p ⊥ u solves (I − R)p = v − hu. A point of the body traces a helix. Exactly four planes are needed only when θ ≠ 0 and h ≠ 0.',
    es: 'R gira θ alrededor del eje por p en la dirección u; h = v·u es el avance a lo largo de él; p ⊥ u resuelve (I − R)p = v − hu. Un punto del cuerpo traza una hélice. Hacen falta exactamente cuatro planos solo si θ ≠ 0 y h ≠ 0.',
  },
  screwErratum: {
    en: 'The lecture writes T(x) = R(x) + v with v along the axis of R: that holds only for screw axes through the origin. In general T(x) = R(x − p) + p + hu.',
    es: 'La lección escribe T(x) = R(x) + v con v en la dirección del eje de R: solo vale para ejes que pasan por el origen. En general T(x) = R(x − p) + p + hu.',
  },
  classTitle: { en: 'Classification', es: 'Clasificación' },
  classNote: { en: 'The composite is {type}.', es: 'La composición es {type}.' },

  // ---- Readout (describe.ts) ----
  headOne: { en: 'One plane gives {type}.', es: 'Un plano da {type}.' },
  headMany: { en: '{count} planes compose to {type}.', es: '{count} planos componen {type}.' },
  identity: { en: 'Every point stays where it is.', es: 'Cada punto queda fijo.' },
  reflection: {
    en: 'In the plane x·n = d with n = {n}, d = {d}.',
    es: 'En el plano x·n = d con n = {n}, d = {d}.',
  },
  translation: { en: 'By v = {v}, length {len}.', es: 'Por v = {v}, longitud {len}.' },
  rotation: {
    en: '{angle} about the axis through {p} along {u}.',
    es: '{angle} alrededor del eje por {p} con dirección {u}.',
  },
  screw: {
    en: '{angle} about the axis through {p} along {u}, sliding {h}.',
    es: '{angle} alrededor del eje por {p} con dirección {u}, avanzando {h}.',
  },
  glide: {
    en: 'Reflection in the plane n = {n}, d = {d}, then the glide {v}.',
    es: 'Reflexión en el plano n = {n}, d = {d}, y deslizamiento {v}.',
  },
  rotoreflection: {
    en: 'Rotation by {angle} about the axis through {p} along {u}, and reflection in the perpendicular plane through that point.',
    es: 'Giro de {angle} alrededor del eje por {p} con dirección {u}, y reflexión en el plano perpendicular por ese punto.',
  },
  noteReversing: {
    en: 'Orientation-reversing (det Â = −1): the image is the other hand.',
    es: 'Invierte la orientación (det Â = −1): la imagen es la otra mano.',
  },
  noteIll: {
    en: 'Ill-conditioned axis: the angle is only {angle}, so an error ε in a normal moves the axis by about |p|·ε/θ (|p| = {dist}), a relative shift of about ε/θ. The body is drawn from the composed matrix.',
    es: 'Eje mal condicionado: el ángulo es solo {angle}, así que un error ε en una normal desplaza el eje del orden de |p|·ε/θ (|p| = {dist}), un desplazamiento relativo del orden de ε/θ. El cuerpo se dibuja con la matriz compuesta.',
  },
  noteFar: {
    en: 'The axis lies {dist} from the origin, outside the view: it is not drawn.',
    es: 'El eje está a distancia {dist} del origen, fuera de la vista: no se dibuja.',
  },
  compositeIs: { en: 'The composite is {type}.', es: 'La composición es {type}.' },

  // ---- Panel ----
  heading: { en: 'What the planes compose to', es: 'Qué componen los planos' },
  motion: { en: 'The motion', es: 'El movimiento' },
  play: { en: 'Play the motion', es: 'Reproducir el movimiento' },
  playing: { en: 'Playing…', es: 'Reproduciendo…' },
  repeat: { en: 'Repeat', es: 'Repetir' },
  noMotion: {
    en: 'An odd number of reflections reverses orientation: no motion reaches the image.',
    es: 'Un número impar de reflexiones invierte la orientación: ningún movimiento alcanza la imagen.',
  },
  statementLink: {
    en: 'The statement of Theorem 2.1 (double-cover scene, step {step})',
    es: 'El enunciado del teorema 2.1 (escena del recubrimiento doble, paso {step})',
  },
  decomposeHeading: { en: 'A rigid motion into four planes', es: 'Un movimiento rígido en cuatro planos' },
  decomposeHelp: {
    en: 'Set a screw T(x) = R(x − p) + p + h u: its axis direction u, a point p of the axis, the angle and the slide h. The scene finds four planes whose reflections compose to it.',
    es: 'Fije un movimiento helicoidal T(x) = R(x − p) + p + h u: la dirección u del eje, un punto p del eje, el ángulo y el avance h. La escena halla cuatro planos cuyas reflexiones lo componen.',
  },
  axis: { en: 'Axis direction u', es: 'Dirección del eje u' },
  point: { en: 'Point p on the axis', es: 'Punto p del eje' },
  angle: { en: 'Angle θ (°)', es: 'Ángulo θ (°)' },
  slide: { en: 'Slide h', es: 'Avance h' },
  decompose: { en: 'Decompose into four planes', es: 'Descomponer en cuatro planos' },
  errNumber: { en: 'Every field needs a number.', es: 'Cada campo necesita un número.' },
  errZeroAxis: {
    en: 'The axis direction u cannot be the zero vector.',
    es: 'La dirección del eje u no puede ser el vector cero.',
  },
  errRange: {
    en: 'Keep |p| ≤ {p} and |h| ≤ {h}, so that every plane stays within d ∈ [−5, 5].',
    es: 'Mantenga |p| ≤ {p} y |h| ≤ {h}, para que cada plano quede en d ∈ [−5, 5].',
  },

  // ---- The view's labels ----
  labelMirror: { en: 'mirror image (det −1)', es: 'imagen especular (det −1)' },
  labelAxis: { en: 'axis u', es: 'eje u' },
  labelStart: { en: 'F', es: 'F' },
} satisfies Record<string, Text>;

export type StringKey = keyof typeof STR;
