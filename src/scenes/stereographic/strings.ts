/**
 * The scene's sentences and labels, in both languages (plain text: they reach the page through
 * `textContent` or CSS2D labels, never as HTML). Slots are filled with `fill` from src/app/format.
 */
import type { Lang, Text } from '../../app/types';

/** Labels in the 3D view. */
export const VIEW: Record<string, Text> = {
  pole: { en: 'N (→ ∞)', es: 'N (→ ∞)' },
  x: { en: 'x', es: 'x' },
  px: { en: 'p(x)', es: 'p(x)' },
  line: { en: 'ℝ', es: 'ℝ' },
  plane: { en: 'ℂ (x₃ = 0)', es: 'ℂ (x₃ = 0)' },
  planeP: { en: 'ℂ (the plane ⊥ P)', es: 'ℂ (el plano ⊥ P)' },
  circle: { en: 'C', es: 'C' },
  image: { en: 'p(C)', es: 'p(C)' },
  fixedU: { en: 'p(u)', es: 'p(u)' },
  fixedMinusU: { en: 'p(−u)', es: 'p(−u)' },
  axis: { en: 'u', es: 'u' },
  print: { en: 'As printed: pole N', es: 'Como en el texto: polo N' },
  corrected: { en: 'Corrected: pole P', es: 'Corregido: polo P' },
  poleP: { en: 'P', es: 'P' },
  base: { en: 'S² (base points b)', es: 'S² (puntos base b)' },
  infinity: { en: '−1 (at infinity)', es: '−1 (en el infinito)' },
};

/** The panel's words. */
export const PANEL = {
  ladder: { en: 'The ladder of projections', es: 'La escalera de proyecciones' },
  ladder1: { en: 'S¹ → ℝ', es: 'S¹ → ℝ' },
  ladder2: { en: 'S² → ℝ² = ℂ', es: 'S² → ℝ² = ℂ' },
  ladder3: { en: 'S³ → ℝ³', es: 'S³ → ℝ³' },
  ladder1Note: { en: 'from N = (0, 1)', es: 'desde N = (0, 1)' },
  ladder2Note: { en: 'from N = (0, 0, 1)', es: 'desde N = (0, 0, 1)' },
  ladder3Note: { en: 'from −1', es: 'desde −1' },
  play: { en: 'Play the step again', es: 'Repetir la animación' },
  pause: { en: 'Pause', es: 'Pausa' },
  claimHeading: { en: 'What the lecture says', es: 'Lo que dice el texto' },
  claim: {
    en: '“Because of the stereographic projection(s) we recover all rotations in 2D (with any centre!!)”',
    es: '«Por la(s) proyección(es) estereográfica(s) recuperamos todos los giros en 2D (¡¡con cualquier centro!!)»',
  },
  fixHeading: { en: 'What holds', es: 'Lo que es cierto' },
  fix: {
    en: 'With one projection from N, only rotations about the polar axis become plane rotations, and only about 0. A rotation about c ≠ 0 of the plane fixes c and ∞, which are not images of antipodal points: no sphere rotation gives it. Moving the pole onto the rotation’s axis makes the map a rotation of the plane: the pole follows the axis.',
    es: 'Con una sola proyección desde N, solo los giros en torno al eje polar dan giros del plano, y solo en torno a 0. Un giro del plano en torno a c ≠ 0 fija c y ∞, que no son imágenes de puntos antípodas: ningún giro de la esfera lo produce. Llevar el polo al eje del giro hace de la transformación un giro del plano: el polo sigue al eje.',
  },
  followAxis: { en: 'Pole on the axis', es: 'Polo en el eje' },
  poleNorth: { en: 'Pole back to N', es: 'Polo de nuevo en N' },
  euclideanYes: { en: 'a rotation of the plane', es: 'un giro del plano' },
  euclideanNo: { en: 'not a rotation of the plane', es: 'no es un giro del plano' },
  leftMap: { en: 'Left (pole N): M is {what}.', es: 'Izquierda (polo N): M es {what}.' },
  rightMap: { en: 'Right (pole P): M is {what}.', es: 'Derecha (polo P): M es {what}.' },
  baseHeading: { en: 'Base points on S²', es: 'Puntos base en S²' },
  baseHint: {
    en: 'Click the small sphere to add a base point (up to 16), or pick a preset.',
    es: 'Pulse la esfera pequeña para añadir un punto base (hasta 16), o elija un ejemplo.',
  },
  baseOne: { en: 'One point', es: 'Un punto' },
  baseCircle: { en: 'A circle of latitude', es: 'Un paralelo' },
  baseFew: { en: 'A few points', es: 'Unos puntos' },
  baseClear: { en: 'Clear', es: 'Borrar' },
  baseCount: {
    en: '{n} fibres, any two linked once.',
    es: '{n} fibras, dos cualesquiera enlazadas una vez.',
  },
  dragHint: {
    en: 'Drag on the sphere to move the circle; pick its kind in the controls.',
    es: 'Arrastre sobre la esfera para mover la circunferencia; elija su tipo en los controles.',
  },
  s1Hint: {
    en: 'Drag the point along the circle: near N its image runs off to infinity.',
    es: 'Arrastre el punto por la circunferencia: cerca de N su imagen se va al infinito.',
  },
} satisfies Record<string, Text>;

export type PanelKey = keyof typeof PANEL;

export function panelText(key: PanelKey, lang: Lang): string {
  return PANEL[key][lang];
}

/** The screen-reader sentences, by step. */
export const SAY = {
  s1: {
    en: 'Step 1: the point x = {x} of the circle goes to p(x) = {t} on the line; the pole N goes to infinity.',
    es: 'Paso 1: el punto x = {x} de la circunferencia va a p(x) = {t} en la recta; el polo N va al infinito.',
  },
  s2: {
    en: 'Step 2: the circle with plane n·x = d, n = {n}, d = {d}, projects to {image}.',
    es: 'Paso 2: la circunferencia de plano n·x = d, n = {n}, d = {d}, se proyecta en {image}.',
  },
  s3: {
    en: 'Step 3: q = {q} turns the sphere by {angle} about u = {u}; on the plane it is M(z) = (az + b)/(cz + d) with a = {a}, b = {b}; fixed points {fixed}.',
    es: 'Paso 3: q = {q} gira la esfera {angle} en torno a u = {u}; en el plano es M(z) = (az + b)/(cz + d) con a = {a}, b = {b}; puntos fijos {fixed}.',
  },
  s4: {
    en: 'Step 4: from N the map is {left}; from the pole P = {pole} it is {right}.',
    es: 'Paso 4: desde N la transformación es {left}; desde el polo P = {pole} es {right}.',
  },
  s5: {
    en: 'Step 5: {n} base points; their fibres are circles of S³, projected from −1 to circles of ℝ³, linked in pairs.',
    es: 'Paso 5: {n} puntos base; sus fibras son circunferencias de S³, proyectadas desde −1 en circunferencias de ℝ³, enlazadas dos a dos.',
  },
  circleImage: {
    en: 'the circle about {c} of radius {r}',
    es: 'la circunferencia de centro {c} y radio {r}',
  },
  lineImage: { en: 'a line (the circle passes through N)', es: 'una recta (la circunferencia pasa por N)' },
  infinity: { en: '∞', es: '∞' },
  identity: {
    en: 'none (the identity fixes every point)',
    es: 'ninguno (la identidad fija todos los puntos)',
  },
} satisfies Record<string, Text>;
