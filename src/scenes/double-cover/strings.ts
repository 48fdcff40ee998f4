/**
 * The scene's own interface strings, in both languages (plain text: they reach the page through
 * `textContent` or CSS2D labels, never as HTML).
 */
import { fill } from '../../app/format';
import type { Lang } from '../../app/types';

export interface ViewText {
  q: string;
  minusQ: string;
  qEdge: string;
  minusQEdge: string;
  qInfinity: string;
  minusQInfinity: string;
  infinity: string;
  wall: string;
  /** The body's label reads "{body}: R_q = R_−q", the subscripts set as subscripts. */
  body: string;
  line: string;
}

export const VIEW_TEXT: Record<Lang, ViewText> = {
  en: {
    q: 'q',
    minusQ: '−q',
    qEdge: 'q → ∞ (near −1)',
    minusQEdge: '−q → ∞ (near −1)',
    qInfinity: 'q = −1 (at infinity)',
    minusQInfinity: '−q = −1 (at infinity)',
    infinity: '−1 (at infinity)',
    wall: 'wall',
    body: 'body',
    line: '|p(q)|·|p(−q)| = 1',
  },
  es: {
    q: 'q',
    minusQ: '−q',
    qEdge: 'q → ∞ (cerca de −1)',
    minusQEdge: '−q → ∞ (cerca de −1)',
    qInfinity: 'q = −1 (en el infinito)',
    minusQInfinity: '−q = −1 (en el infinito)',
    infinity: '−1 (en el infinito)',
    wall: 'pared',
    body: 'cuerpo',
    line: '|p(q)|·|p(−q)| = 1',
  },
};

export const PANEL_TEXT = {
  animation: { en: 'The loop and the belt', es: 'El lazo y el cinturón' },
  play: { en: 'Play θ to 720°', es: 'Reproducir θ hasta 720°' },
  playFromZero: { en: 'Play θ from 0 to 720°', es: 'Reproducir θ de 0 a 720°' },
  pause: { en: 'Pause', es: 'Pausa' },
  untwist: { en: 'Untwist the belt (belt trick)', es: 'Destorcer el cinturón (truco)' },
  untwistTry: {
    en: 'Try to untwist at 360° (the body must turn)',
    es: 'Intentar destorcer a 360° (el cuerpo tiene que girar)',
  },
  retwist: { en: 'Twist the belt back', es: 'Volver a torcer el cinturón' },
  pickGroup: { en: 'Set the body from a point', es: 'Fijar el cuerpo desde un punto' },
  useQ: { en: 'Use q (sphere)', es: 'Usar q (esfera)' },
  useMinusQ: { en: 'Use −q (diamond)', es: 'Usar −q (rombo)' },
  pickHint: {
    en: 'Or click a point in the view. Both points give the same body; picking −q makes it the new q (θ ± 360°), and the belt’s twist changes by a full turn.',
    es: 'O haga clic en un punto de la vista. Los dos puntos dan el mismo cuerpo; elegir −q lo convierte en el nuevo q (θ ± 360°), y la torsión del cinturón cambia una vuelta entera.',
  },
  tableCaption: { en: 'The two points over this rotation', es: 'Los dos puntos sobre este giro' },
  rowQ: { en: 'q', es: 'q' },
  rowMinusQ: { en: '−q', es: '−q' },
  rowP: { en: 'p(q)', es: 'p(q)' },
  rowPMinus: { en: 'p(−q)', es: 'p(−q)' },
  rowProduct: { en: '|p(q)|·|p(−q)|', es: '|p(q)|·|p(−q)|' },
  rowBelt: { en: 'belt', es: 'cinturón' },
  atInfinity: { en: 'at infinity (−1)', es: 'en el infinito (−1)' },
  productUndefined: { en: 'one point is at infinity', es: 'un punto está en el infinito' },
  angleNow: { en: 'θ = {angle}°', es: 'θ = {angle}°' },
  beltTwisted: {
    en: 'twisted by {angle}°: cannot be undone with the body still',
    es: 'retorcido {angle}°: no se deshace con el cuerpo quieto',
  },
  beltFlat: { en: 'not twisted', es: 'sin torsión' },
  beltFree: {
    en: 'twisted by 720°: can be undone ({pct}% untwisted)',
    es: 'retorcido 720°: se puede deshacer ({pct} % destorcido)',
  },
  saidUseQ: {
    en: 'The body is R_q. Its antipode −q gives the same body.',
    es: 'El cuerpo es R_q. Su antípoda −q da el mismo cuerpo.',
  },
  saidUseMinusQ: {
    en: '−q is now q (θ = {angle}°). The body did not move: R_−q = R_q. The belt’s twist changed by a full turn.',
    es: '−q es ahora q (θ = {angle}°). El cuerpo no se ha movido: R_−q = R_q. La torsión del cinturón cambió una vuelta entera.',
  },
  saidNoUntwist: {
    en: 'At θ = {angle}° the belt cannot be untwisted with the body held still: q = {q} is not 1. Turn on to 720°, where q = 1 again.',
    es: 'Con θ = {angle}° el cinturón no se puede destorcer con el cuerpo quieto: q = {q} no es 1. Siga girando hasta 720°, donde q vuelve a ser 1.',
  },
  saidAttemptStart: {
    en: 'At 360° q = −1: the belt comes flat only if the body turns once more. Watch q travel from −1 back to 1.',
    es: 'A 360° q = −1: el cinturón solo queda plano si el cuerpo gira una vez más. Observe cómo q viaja de −1 de vuelta a 1.',
  },
  saidAttempt: {
    en: 'The belt is flat, but only because the body turned once more (about u × w): 360° + 360° = 720°, and q is back at 1.',
    es: 'El cinturón está plano, pero solo porque el cuerpo giró una vez más (en torno a u × w): 360° + 360° = 720°, y q vuelve a ser 1.',
  },
  saidUntwisted: {
    en: 'The belt is untwisted, and the body never moved: the 720° loop shrinks to a point.',
    es: 'El cinturón está destorcido y el cuerpo no se movió: el lazo de 720° se encoge a un punto.',
  },
  saidLoopEnd360: {
    en: 'θ = 360°: the body is back, but q = −1.',
    es: 'θ = 360°: el cuerpo ha vuelto, pero q = −1.',
  },
  saidLoopEnd720: {
    en: 'θ = 720°: q = 1 again.',
    es: 'θ = 720°: q vuelve a ser 1.',
  },
  axisFallback: {
    en: 'The axis could not be used (zero or not a number); the default axis (0, 0, 1) is shown.',
    es: 'No se pudo usar el eje (cero o no numérico); se muestra el eje por defecto (0, 0, 1).',
  },
  proofLink: {
    en: 'Theorem 2.1 is proved with reflections: see the reflections scene, step 6',
    es: 'El teorema 2.1 se demuestra con reflexiones: vea la escena de reflexiones, paso 6',
  },
  howHeading: { en: 'How this is computed', es: 'Cómo se calcula' },
  howExact: {
    en: 'The angle is given in degrees, and whole multiples of 180° are computed exactly: 360° gives exactly q = −1, 0° and 720° exactly q = 1, so the point at infinity is really at infinity.',
    es: 'El ángulo se da en grados, y los múltiplos enteros de 180° se calculan exactamente: 360° da exactamente q = −1, y 0° y 720° exactamente q = 1, de modo que el punto del infinito está de verdad en el infinito.',
  },
  howProjection: {
    en: 'p(q) is computed as x/(1 + a0) while a0 ≥ 0 and as x(1 − a0)/|x|² while a0 < 0, where the first form would lose digits. Now: {form}.',
    es: 'p(q) se calcula como x/(1 + a0) mientras a0 ≥ 0 y como x(1 − a0)/|x|² mientras a0 < 0, donde la primera forma perdería cifras. Ahora: {form}.',
  },
  howMatrices: {
    en: 'R_q and R_−q are each computed from their own quaternion; they agree {agree}.',
    es: 'R_q y R_−q se calculan cada una con su propio cuaternión; coinciden {agree}.',
  },
  agreeExactly: { en: 'to the last digit', es: 'hasta la última cifra' },
  agreeTo: { en: 'to {diff}', es: 'hasta {diff}' },
} as const satisfies Record<string, Record<Lang, string>>;

export type PanelKey = keyof typeof PANEL_TEXT;

/** A panel string in `lang`, its `{slots}` filled. */
export function ptext(key: PanelKey, lang: Lang, slots?: Readonly<Record<string, string>>): string {
  return fill(PANEL_TEXT[key][lang], slots);
}

/** The screen-reader sentences (describe.ts). */
export const SAY = {
  rotation: { en: 'Rotation by {angle}° about u = {u}.', es: 'Giro de {angle}° en torno a u = {u}.' },
  both: {
    en: 'q = {q} and −q = {mq} give the same body.',
    es: 'q = {q} y −q = {mq} dan el mismo cuerpo.',
  },
  points: {
    en: 'p(q) = {p} and p(−q) = {pm} lie on one line through 1, on opposite sides; |p(q)|·|p(−q)| = {prod}.',
    es: 'p(q) = {p} y p(−q) = {pm} están en una recta por 1, a lados opuestos; |p(q)|·|p(−q)| = {prod}.',
  },
  qInf: {
    en: 'q = −1: the body is back where it started, but q is at the antipode of 1; p(q) is at infinity and p(−q) = p(1) is the origin.',
    es: 'q = −1: el cuerpo ha vuelto a su sitio, pero q está en el antípoda de 1; p(q) está en el infinito y p(−q) = p(1) es el origen.',
  },
  mqInf: {
    en: 'q = 1: p(q) is the origin and p(−q) is at infinity.',
    es: 'q = 1: p(q) es el origen y p(−q) está en el infinito.',
  },
  beltStuck: {
    en: 'The belt is twisted by {angle}°; it cannot be untwisted with the body held still.',
    es: 'El cinturón está retorcido {angle}°; no se puede destorcer con el cuerpo quieto.',
  },
  beltFree: {
    en: 'The belt is twisted by 720°, and it can be untwisted without turning the body ({pct}% done).',
    es: 'El cinturón está retorcido 720° y se puede destorcer sin girar el cuerpo ({pct} % hecho).',
  },
} as const satisfies Record<string, Record<Lang, string>>;
