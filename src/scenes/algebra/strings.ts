/**
 * Every sentence of the algebra scene, in English and Spanish: the derivation's titles, notes and
 * errata, the panel, the view's labels and the screen-reader sentences. `{name}` slots are filled
 * with plain-text numbers by `fill` (src/app/format.ts). Naming, the same in every step: p = (p₀, x),
 * q = (q₀, y); where the lecture writes q in components, q = (a₀, (a₁, a₂, a₃)).
 */
import type { Text } from '../../app/types';

/** Titles, notes and errata of the derivation, by step. */
export const D = {
  // Step 1
  defTitle: { en: 'Hamilton’s quaternions (1.1)', es: 'Los cuaterniones de Hamilton (1.1)' },
  defNote: {
    en: 'a₀ is the scalar (real) part and (a₁, a₂, a₃) the vector part; a quaternion is pure when its scalar part is 0. On every page of this scene p = (p₀, x) and q = (q₀, y). Of the basis 1, i, j, k of ℝ⁴ the view draws i, j, k as the axes; 1, the scalar direction, is not drawn.',
    es: 'a₀ es la parte escalar (real) y (a₁, a₂, a₃) la parte vectorial; un cuaternión es puro si su parte escalar es 0. En todas las páginas de esta escena p = (p₀, x) y q = (q₀, y). De la base 1, i, j, k de ℝ⁴ la vista dibuja i, j, k como ejes; 1, la dirección escalar, no se dibuja.',
  },
  productTitle: { en: 'The Hamilton product (1.1)', es: 'El producto de Hamilton (1.1)' },
  productNote: {
    en: '· is the dot product of ℝ³ and × the right-handed cross product. The product is associative, but not commutative.',
    es: '· es el producto escalar de ℝ³ y × el producto vectorial (regla de la mano derecha). El producto es asociativo, pero no conmutativo.',
  },
  numbersTitle: { en: 'With the current numbers', es: 'Con los números actuales' },
  numbersNote: {
    en: 'The view draws the vector parts of p, q and pq as arrows from the origin; each label gives the scalar part.',
    es: 'La vista dibuja las partes vectoriales de p, q y pq como flechas desde el origen; cada etiqueta indica la parte escalar.',
  },
  // Step 2
  sumTitle: { en: 'The sum and the scalar action (1.1)', es: 'La suma y el producto por escalares (1.1)' },
  sumNote: {
    en: 'As a real vector space ℍ is ℝ⁴: quaternions add and are scaled component by component, and 1, i, j, k is a basis. The view draws x, y and the vector part x + y of p + q, the diagonal of their parallelogram.',
    es: 'Como espacio vectorial real ℍ es ℝ⁴: los cuaterniones se suman y se multiplican por escalares componente a componente, y 1, i, j, k es una base. La vista dibuja x, y y la parte vectorial x + y de p + q, la diagonal de su paralelogramo.',
  },
  c2Title: { en: 'ℍ as ℂ² (introduction)', es: 'ℍ como ℂ² (introducción)' },
  c2Note: {
    en: 'Each quaternion is a pair of complex numbers z, w (with i² = −1), because w j = a₂ j + a₃ k. The product follows from j z = z̄ j (z̄ the complex conjugate): moving j past a complex number conjugates it, and that is where the product stops commuting.',
    es: 'Cada cuaternión es un par de números complejos z, w (con i² = −1), porque w j = a₂ j + a₃ k. El producto se deduce de j z = z̄ j (z̄ el conjugado complejo): al pasar j por delante de un número complejo este se conjuga, y ahí deja de ser conmutativo el producto.',
  },
  c2NumbersTitle: {
    en: 'p, q and pq as pairs of complex numbers',
    es: 'p, q y pq como pares de números complejos',
  },
  // Step 3
  normTitle: { en: 'Norm and conjugate (1.1)', es: 'Norma y conjugado (1.1)' },
  normNote: { en: 'Only the zero quaternion has norm 0.', es: 'Solo el cuaternión nulo tiene norma 0.' },
  polarTitle: { en: 'Polar form of q/|q| (1.1)', es: 'Forma polar de q/|q| (1.1)' },
  polarNote: {
    en: 'θ is in [0°, 360°] and n is a unit vector. −q has the angle 360° − θ about −n and is the same rotation. At q/|q| = ±1 the axis is arbitrary. The view turns the body by this rotation: counter-clockwise by θ seen from the tip of n.',
    es: 'θ está en [0°, 360°] y n es un vector unitario. −q tiene ángulo 360° − θ en torno a −n y es el mismo giro. Para q/|q| = ±1 el eje es arbitrario. La vista gira el cuerpo con este giro: θ en sentido antihorario visto desde la punta de n.',
  },
  polarCanonical: {
    en: 'Here q₀ < 0: with a non-negative scalar part the same rotation reads θ = {deg}° about −n.',
    es: 'Aquí q₀ < 0: con parte escalar no negativa el mismo giro se lee θ = {deg}° en torno a −n.',
  },
  // Step 4
  twoProductsTitle: { en: 'The two products', es: 'Los dos productos' },
  twoProductsNote: {
    en: 'Boxed: the components where pq and qp differ.',
    es: 'En recuadro: las componentes en que pq y qp difieren.',
  },
  diffTitle: { en: 'The difference', es: 'La diferencia' },
  diffNote: {
    en: 'The scalar parts agree; only the cross product changes sign. pq = qp exactly when x and y are parallel.',
    es: 'Las partes escalares coinciden; solo cambia de signo el producto vectorial. pq = qp exactamente cuando x e y son paralelos.',
  },
  // Step 5
  conjTitle: { en: '(1) q q̄ = |q|²', es: '(1) q q̄ = |q|²' },
  inverseTitle: { en: '(2)–(3) The inverse', es: '(2)–(3) El inverso' },
  inverseNote: {
    en: 'A two-sided inverse, for q ≠ 0 only. If |q| = 1 then q⁻¹ = q̄ (3).',
    es: 'Un inverso bilateral, solo para q ≠ 0. Si |q| = 1 entonces q⁻¹ = q̄ (3).',
  },
  multTitle: { en: 'The norm is multiplicative', es: 'La norma es multiplicativa' },
  multNote: {
    en: 'Taking norms of both sides of (1) for pq gives |pq|² = |p|²|q|².',
    es: 'Tomando normas en (1) para pq se obtiene |pq|² = |p|²|q|².',
  },
  groupTitle: {
    en: '(4) The group structure (introduction, 1.2)',
    es: '(4) La estructura de grupo (introducción, 1.2)',
  },
  groupNote: {
    en: 'The non-zero quaternions form a group under the product: it is associative, 1 is the identity and every q ≠ 0 has the inverse (2); the group is not commutative. Since |pq| = |p||q| and |q⁻¹| = 1/|q|, the unit quaternions S³ are a subgroup, and the product and the inverse are smooth: S³ is a Lie group. Writing q = z + w j as the matrix above turns the product of quaternions into the product of matrices, and S³ into SU(2).',
    es: 'Los cuaterniones no nulos forman un grupo con el producto: es asociativo, 1 es el neutro y todo q ≠ 0 tiene el inverso (2); el grupo no es conmutativo. Como |pq| = |p||q| y |q⁻¹| = 1/|q|, los cuaterniones unitarios S³ son un subgrupo, y el producto y el inverso son diferenciables: S³ es un grupo de Lie. Escribir q = z + w j como la matriz de arriba convierte el producto de cuaterniones en el producto de matrices, y S³ en SU(2).',
  },
  // Step 6
  squaresTitle: { en: '(5) Squares', es: '(5) Cuadrados' },
  squaresNote: {
    en: 'q² is real and ≤ 0 exactly when q₀ = 0, and then c = |y|.',
    es: 'q² es real y ≤ 0 exactamente cuando q₀ = 0, y entonces c = |y|.',
  },
  squaresErratum: {
    en: 'the print writes q = (a₀, x) and q² = −a², a ∈ ℝ; that letter a is not the scalar part a₀ (here it is called c).',
    es: 'el texto escribe q = (a₀, x) y q² = −a², a ∈ ℝ; esa letra a no es la parte escalar a₀ (aquí se llama c).',
  },
  pureTitle: { en: '(6) Two pure quaternions', es: '(6) Dos cuaterniones puros' },
  pureNote: {
    en: 'Drawn: x (the vector part of p), y (the vector part of q) and x × y; the scalar part is −x·y = {dot}.',
    es: 'Dibujados: x (la parte vectorial de p), y (la parte vectorial de q) y x × y; la parte escalar es −x·y = {dot}.',
  },
  // Step 7
  ruleTitle: { en: '(7) Hamilton’s rule', es: '(7) La regla de Hamilton' },
  pairTitle: { en: 'The pair picked in the table', es: 'El par elegido en la tabla' },
  pairNote: {
    en: 'For two different units among i, j, k: curl the fingers of the right hand from the first to the second; the thumb points along the product. In the other order the product changes sign.',
    es: 'Para dos unidades distintas entre i, j, k: curve los dedos de la mano derecha de la primera a la segunda; el pulgar apunta en la dirección del producto. En el otro orden el producto cambia de signo.',
  },
  // Step 8
  leftTitle: { en: '(8) Left multiplication by q', es: '(8) Multiplicación por q a la izquierda' },
  leftNote: {
    en: 'The lecture writes q = (a₀, (a₁, a₂, a₃)): here a₀ = q₀ and y = (a₁, a₂, a₃). First the matrix in those letters, as printed, then with the current numbers. Its columns are q, qi, qj, qk.',
    es: 'El texto escribe q = (a₀, (a₁, a₂, a₃)): aquí a₀ = q₀ e y = (a₁, a₂, a₃). Primero la matriz en esas letras, como en el texto; después, con los números actuales. Sus columnas son q, qi, qj, qk.',
  },
  rightTitle: { en: '(9) Right multiplication by q', es: '(9) Multiplicación por q a la derecha' },
  rightNote: {
    en: 'The two matrices differ only in the off-diagonal entries of their lower-right 3×3 blocks, which change sign: the cross product changes sign with the order.',
    es: 'Las dos matrices difieren solo en las entradas fuera de la diagonal de su bloque 3×3 inferior derecho, que cambian de signo: el producto vectorial cambia de signo con el orden.',
  },
  // Step 9
  rotTitle: { en: '(10) The matrix of r ↦ q r q⁻¹', es: '(10) La matriz de r ↦ q r q⁻¹' },
  rotNote: {
    en: 'In the lecture’s letters, with its 1/|q|² factors: it holds for every q ≠ 0, unit or not. Scaling q by a real λ ≠ 0 does not change it (b), so one may restrict to S³ (c).',
    es: 'En las letras del texto, con sus factores 1/|q|²: vale para todo q ≠ 0, unitario o no. Multiplicar q por un real λ ≠ 0 no lo cambia (b), así que basta con S³ (c).',
  },
  rotErratum: {
    en: 'the print calls the map R̂_q and its matrix R_q; they are the same map. Without the 1/|q|² factors one would get q r q̄ = |q|² R_q(r).',
    es: 'el texto llama R̂_q a la aplicación y R_q a su matriz; son la misma aplicación. Sin los factores 1/|q|² se obtendría q r q̄ = |q|² R_q(r).',
  },
  pureStayTitle: {
    en: '(a) Pure quaternions stay pure',
    es: '(a) Los cuaterniones puros siguen siendo puros',
  },
  pureStayNote: {
    en: 'The first row of the matrix is (1, 0, 0, 0): the image has the scalar part of r. The “fourth dimension” it fixes is coordinate 0. Drawn: x, the vector part of p, and its image.',
    es: 'La primera fila de la matriz es (1, 0, 0, 0): la imagen tiene la parte escalar de r. La «cuarta dimensión» que fija es la coordenada 0. Dibujados: x, la parte vectorial de p, y su imagen.',
  },
  pureStayErratum: {
    en: 'the print argues that R_q fixes the scalar axis and is invertible, hence keeps the pure quaternions. That step does not follow (the shear [[1, 1], [0, 1]] fixes the first axis, is invertible, and moves its complement); the first row of R_q is the reason.',
    es: 'el texto argumenta que R_q fija el eje escalar y es invertible, luego conserva los puros. Ese paso no se sigue (la cizalla [[1, 1], [0, 1]] fija el primer eje, es invertible y mueve su complemento); la razón es la primera fila de R_q.',
  },
  blockTitle: { en: '(d) The 3×3 block Â is a rotation', es: '(d) El bloque 3×3 Â es un giro' },
  blockNote: {
    en: 'A rotation by θ = {deg}° about n (right-hand rule), drawn with the body.',
    es: 'Un giro de θ = {deg}° en torno a n (regla de la mano derecha), dibujado con el cuerpo.',
  },
  blockErratum: {
    en: 'the print never defines Â: it is the lower-right 3×3 block of R_q (the same letter is later used for other blocks).',
    es: 'el texto no define Â: es el bloque 3×3 inferior derecho de R_q (la misma letra se usa después para otros bloques).',
  },
  kindsTitle: { en: 'Two kinds of 4×4 matrix', es: 'Dos clases de matrices 4×4' },
  kindsNote: {
    en: 'Same shape, different objects. R_q is a linear map of ℍ = ℝ⁴ acting on a quaternion r = (r₀, r) with its scalar coordinate first, which it keeps. The isometry matrices of part 2 act on the homogeneous coordinates (1, P) of a point P of ℝ³, with the “1” first; their first column carries a translation v. R_q is the case v = 0: it cannot translate.',
    es: 'La misma forma, objetos distintos. R_q es una aplicación lineal de ℍ = ℝ⁴ que actúa sobre un cuaternión r = (r₀, r) con su coordenada escalar primero, que conserva. Las matrices de las isometrías de la parte 2 actúan sobre las coordenadas homogéneas (1, P) de un punto P de ℝ³, con el «1» primero; su primera columna lleva una traslación v. R_q es el caso v = 0: no puede trasladar.',
  },
} as const satisfies Record<string, Text>;

/** Words inside TeX (\text{...}), per language. */
export const TEX_WORDS = {
  pure: { en: 'pure', es: 'puro' },
} as const satisfies Record<string, Text>;

/** The panel. */
export const PANEL = {
  caption: {
    en: 'Multiplication table: pick a row (first factor) and a column (second factor).',
    es: 'Tabla de multiplicar: elija una fila (primer factor) y una columna (segundo factor).',
  },
} as const satisfies Record<string, Text>;

/** The screen-reader sentences and the panel's readout. */
export const SAY = {
  turns: {
    en: 'q/|q| turns by {deg}° about n = {axis}.',
    es: 'q/|q| gira {deg}° en torno a n = {axis}.',
  },
  unitPair: { en: '{u1} times {u2} is {product}.', es: '{u1} por {u2} es {product}.' },
} as const satisfies Record<string, Text>;

/** The view's labels (plain text, real subscripts). */
export const LABELS = {
  p: { en: 'p (p₀ = {s})', es: 'p (p₀ = {s})' },
  q: { en: 'q (q₀ = {s})', es: 'q (q₀ = {s})' },
  pq: { en: 'pq (scalar part {s})', es: 'pq (parte escalar {s})' },
} as const satisfies Record<string, Text>;
