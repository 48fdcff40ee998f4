/**
 * The derivation panel's lines: TeX templates filled with the model's numbers (src/math), never
 * user text; prose in both languages. Spanish TeX writes "sen" and has no English inside \text{}.
 */
import { num, quatTex, vecTex } from '../../app/tex';
import type { DerivationLine, Lang } from '../../app/types';
import type { Complex, Mobius, PlaneCurve, SpaceCurve } from '../../math';
import type { StereoModel, StereoSnapshot } from './model';

/** Which lines (by key) each presenter step highlights. */
const STEP_HIGHLIGHT: readonly (readonly string[])[] = [
  ['ladder', 's1'],
  ['s2', 'circle'],
  ['c2', 'mobius', 'fixed'],
  ['anyCentre', 'pole'],
  ['hopf', 'fibre'],
];

type Keyed = DerivationLine & { readonly key: string };

function gathered(...rows: string[]): string {
  return `\\begin{gathered}${rows.join(' \\\\ ')}\\end{gathered}`;
}

/** A complex number x + y i. */
export function cTex(z: Complex | null, digits = 3, unit = 'i'): string {
  if (z === null) return '\\infty';
  const re = num(z[0], digits);
  const im = num(Math.abs(z[1]), digits);
  if (im === '0') return re;
  const sign = z[1] < 0 ? '-' : '+';
  return re === '0' ? `${z[1] < 0 ? '-' : ''}${im}\\,${unit}` : `${re} ${sign} ${im}\\,${unit}`;
}

function coef(m: Mobius, i: number): Complex {
  return [m[2 * i], m[2 * i + 1]];
}

function curveTex(k: PlaneCurve, lang: Lang): string {
  if (k.kind === 'circle') return `|z - (${cTex(k.centre)})| = ${num(k.radius)}`;
  const n: Complex = [-k.direction[1], k.direction[0]];
  const d = k.point[0] * n[0] + k.point[1] * n[1];
  return `${num(n[0])}\\,\\operatorname{Re} z + ${num(n[1])}\\,\\operatorname{Im} z = ${num(d)}\\quad\\text{(${lang === 'es' ? 'una recta' : 'a line'})}`;
}

function spaceCurveTex(k: SpaceCurve, lang: Lang): string {
  if (k.kind === 'circle')
    return `\\text{${lang === 'es' ? 'centro' : 'centre'}}\\ ${vecTex(k.centre)},\\ \\text{${lang === 'es' ? 'radio' : 'radius'}}\\ ${num(k.radius)},\\ \\mathbf n = ${vecTex(k.normal)}`;
  return `\\text{${lang === 'es' ? 'la recta por' : 'the line through'}}\\ ${vecTex(k.point)}\\ \\text{${lang === 'es' ? 'en la dirección' : 'along'}}\\ ${vecTex(k.direction)}`;
}

function lines(m: StereoModel, lang: Lang): Keyed[] {
  const sin = lang === 'es' ? '\\operatorname{sen}' : '\\sin';
  const es = lang === 'es';
  const mq = m.mobius;
  const [a, b, c, d] = [coef(mq, 0), coef(mq, 1), coef(mq, 2), coef(mq, 3)];
  const q = m.q;
  const out: Keyed[] = [];

  out.push({
    key: 'ladder',
    title: {
      en: 'The ladder: one projection in each dimension',
      es: 'La escalera: una proyección en cada dimensión',
    },
    tex: gathered(
      `S^1 \\to \\mathbb R:\\quad (x_1, x_2) \\mapsto \\dfrac{x_1}{1 - x_2}`,
      `S^2 \\to \\mathbb C:\\quad (x_1, x_2, x_3) \\mapsto \\dfrac{x_1 + i\\,x_2}{1 - x_3}`,
      `S^3 \\to \\mathbb R^3:\\quad (a_0, \\mathbf x) \\mapsto \\dfrac{\\mathbf x}{1 + a_0}`,
    ),
    note: {
      en: 'Each sphere minus one point is flat space: the line through the pole and a point of the sphere meets the plane once. The pole itself has no image: it goes to infinity. S¹ and S² are projected from their north pole; S³ from −1, as in the double-cover scene.',
      es: 'Cada esfera sin un punto es un espacio plano: la recta por el polo y un punto de la esfera corta el plano una sola vez. El polo no tiene imagen: va al infinito. S¹ y S² se proyectan desde su polo norte; S³ desde −1, como en la escena del recubrimiento doble.',
    },
  });

  const t = m.s1.image;
  out.push({
    key: 's1',
    title: { en: 'S¹ → ℝ from N = (0, 1)', es: 'S¹ → ℝ desde N = (0, 1)' },
    tex: gathered(
      `x = (\\cos\\varphi,\\ ${sin}\\varphi) = (${num(m.s1.x[0])},\\ ${num(m.s1.x[1])})`,
      `p(x) = \\dfrac{x_1}{1 - x_2} = ${t === null ? '\\infty' : num(t)}`,
    ),
    note: {
      en: 'As x approaches N the line through N and x turns towards the horizontal and meets ℝ farther and farther away: N itself goes to infinity. The inverse is t ↦ (2t, t² − 1)/(t² + 1).',
      es: 'Cuando x se acerca a N, la recta por N y x se acerca a la horizontal y corta ℝ cada vez más lejos: N va al infinito. La inversa es t ↦ (2t, t² − 1)/(t² + 1).',
    },
  });

  out.push({
    key: 's2',
    title: { en: 'S² → ℂ from N = (0, 0, 1) onto x₃ = 0', es: 'S² → ℂ desde N = (0, 0, 1) sobre x₃ = 0' },
    tex: gathered(
      `z = p(x) = \\dfrac{x_1 + i\\,x_2}{1 - x_3}`,
      `x = p^{-1}(z) = \\dfrac{(2\\operatorname{Re} z,\\ 2\\operatorname{Im} z,\\ |z|^2 - 1)}{|z|^2 + 1}`,
    ),
    note: {
      en: 'The equator goes to the unit circle, the south pole to 0, the northern half outside the unit circle, N to ∞.',
      es: 'El ecuador va a la circunferencia unidad, el polo sur a 0, el hemisferio norte fuera de la circunferencia unidad y N al ∞.',
    },
  });

  const n = m.circle.normal;
  out.push({
    key: 'circle',
    title: { en: 'Circles go to circles or lines', es: 'Las circunferencias van a circunferencias o rectas' },
    tex: gathered(
      `C = \\{x \\in S^2 : \\mathbf n\\cdot x = d\\},\\quad \\mathbf n = ${vecTex(n)},\\ d = ${num(m.circle.offset)}`,
      `(n_3 - d)\\,|z|^2 + 2(n_1 \\operatorname{Re} z + n_2 \\operatorname{Im} z) - (n_3 + d) = 0`,
      `p(C):\\quad ${curveTex(m.circle.image, lang)}`,
    ),
    note: {
      en: 'Put x = p⁻¹(z) into the plane’s equation: it is a circle in z, or a line when n₃ = d, that is when C passes through N (the line is the circle through ∞).',
      es: 'Al sustituir x = p⁻¹(z) en la ecuación del plano sale una circunferencia en z, o una recta si n₃ = d, es decir, si C pasa por N (la recta es la circunferencia que pasa por ∞).',
    },
  });

  out.push({
    key: 'c2',
    title: { en: 'q as a pair of complex numbers: ℍ = ℂ²', es: 'q como par de números complejos: ℍ = ℂ²' },
    tex: gathered(
      `q = ${quatTex(q)} = z + w\\,j`,
      `z = a_0 + a_3\\,k = ${cTex(a, 3, 'k')}`,
      `w = a_2 - a_1\\,k = ${cTex([q[2], -q[1]], 3, 'k')}`,
    ),
    note: {
      en: 'The lecture’s introduction gives ℍ the complex structure of ℂ². Here the complex unit is k, the axis through N: a quarter turn about k is multiplication by i in the plane. Then q = z + w j with z = a₀ + a₃k and w = a₂ − a₁k.',
      es: 'La introducción del texto da a ℍ la estructura compleja de ℂ². Aquí la unidad compleja es k, el eje que pasa por N: un cuarto de vuelta en torno a k es multiplicar por i en el plano. Entonces q = z + w j con z = a₀ + a₃k y w = a₂ − a₁k.',
    },
  });

  out.push({
    key: 'mobius',
    title: { en: 'The rotation of q as a Möbius map', es: 'El giro de q como transformación de Möbius' },
    tex: gathered(
      `M_q(\\zeta) = \\dfrac{a\\zeta + b}{c\\zeta + d} = \\dfrac{z\\,\\zeta - w}{\\bar w\\,\\zeta + \\bar z}`,
      `M_q(p(x)) = p(R_q\\,x)`,
      `a = ${cTex(a)},\\quad b = ${cTex(b)}`,
      `c = -\\bar b = ${cTex(c)},\\quad d = \\bar a = ${cTex(d)}`,
      `ad - bc = |a|^2 + |b|^2 = ${num(a[0] ** 2 + a[1] ** 2 + b[0] ** 2 + b[1] ** 2, 6)}`,
    ),
    note: {
      en: 'Every rotation of the sphere, seen through the projection, moves the plane by a Möbius map with matrix [[z, −w], [w̄, z̄]] of determinant |q|² = 1. −q gives the same map (all four numbers change sign), and the map of a product pq is the map of p after the map of q.',
      es: 'Todo giro de la esfera, visto a través de la proyección, mueve el plano por una transformación de Möbius de matriz [[z, −w], [w̄, z̄]] y determinante |q|² = 1. −q da la misma transformación (los cuatro números cambian de signo), y la de un producto pq es la de p tras la de q.',
    },
  });

  const fp = m.fixedPoints;
  out.push({
    key: 'fixed',
    title: {
      en: 'Its two fixed points: the ends of the axis',
      es: 'Sus dos puntos fijos: los extremos del eje',
    },
    tex: fp
      ? `\\mathbf u = ${vecTex(m.axis)},\\quad p(\\mathbf u) = ${cTex(m.axisImages[0])},\\quad p(-\\mathbf u) = ${cTex(m.axisImages[1])}`
      : `q = \\pm 1:\\ M_q = \\mathrm{id}`,
    note: {
      en: 'The axis’ two ends stay where they are, so their images are the map’s fixed points; they are always images of two antipodal points of the sphere (p(−u) = −1/p̄(u)).',
      es: 'Los dos extremos del eje no se mueven, así que sus imágenes son los puntos fijos de la transformación; siempre son imágenes de dos puntos antípodas de la esfera (p(−u) = −1/p̄(u)).',
    },
  });

  out.push({
    key: 'anyCentre',
    title: { en: '“With any centre”: what holds', es: '«Con cualquier centro»: lo que es cierto' },
    tex: gathered(
      `b = 0 \\iff \\mathbf u = \\pm N \\iff M_q(\\zeta) = a^2\\,\\zeta`,
      `b = ${cTex(b)}:\\ ${m.euclidean ? (es ? '\\text{giro en torno a } 0' : '\\text{a rotation about } 0') : es ? '\\text{no es un giro euclídeo}' : '\\text{not a Euclidean rotation}'}`,
      `\\zeta \\mapsto e^{i\\alpha}(\\zeta - c) + c\\ \\text{${es ? 'fija' : 'fixes'}}\\ c\\ \\text{${es ? 'y' : 'and'}}\\ \\infty = p(N)`,
      `c \\ne 0 \\implies p^{-1}(c) \\ne -N`,
    ),
    note: {
      en: 'With one projection from N, a rotation of the sphere is a rotation of the plane only when its axis is the polar axis, and then about 0. A plane rotation about c ≠ 0 fixes c and ∞, which are not the images of two antipodal points, so no rotation of the sphere gives it. To get a rotation about any centre, the pole must move onto the rotation’s axis (or the sphere over c, with its pole on the vertical through c).',
      es: 'Con una sola proyección desde N, un giro de la esfera es un giro del plano solo si su eje es el eje polar, y entonces en torno a 0. Un giro del plano en torno a c ≠ 0 fija c y ∞, que no son imágenes de dos puntos antípodas, así que ningún giro de la esfera lo produce. Para obtener un giro con cualquier centro hay que llevar el polo al eje del giro (o la esfera sobre c, con su polo en la vertical de c).',
    },
    erratum: {
      en: 'The lecture says that through the stereographic projection(s) “we recover all rotations in 2D (with any centre!!)”. That is a little too generous: with one fixed projection only the rotations about 0 come out; “any centre” needs the pole moved onto the axis, as the right-hand picture shows.',
      es: 'El texto dice que con la(s) proyección(es) estereográfica(s) «recuperamos todos los giros en 2D (¡¡con cualquier centro!!)». Es algo generoso: con una proyección fija solo salen los giros en torno a 0; «cualquier centro» requiere llevar el polo al eje, como muestra el dibujo de la derecha.',
    },
  });

  const pm = m.poleMobius;
  out.push({
    key: 'pole',
    title: { en: 'Projected from the pole P', es: 'Proyectando desde el polo P' },
    tex: gathered(
      `P = ${vecTex(m.pole)},\\quad \\mathbf u = ${vecTex(m.axis)}`,
      `M^P_q(\\zeta) = \\dfrac{a_P\\,\\zeta + b_P}{c_P\\,\\zeta + d_P}`,
      `a_P = ${cTex(coef(pm, 0))},\\quad b_P = ${cTex(coef(pm, 1))}`,
    ),
    note: m.poleEuclidean
      ? {
          en: 'P is on the axis: b = c = 0 and the map is a rotation of P’s plane about the foot of the axis. The pole follows the axis.',
          es: 'P está en el eje: b = c = 0 y la transformación es un giro del plano de P en torno al pie del eje. El polo sigue al eje.',
        }
      : {
          en: 'P is off the axis: b ≠ 0, so the map bends the grid. Press “Pole on the axis” to move P onto u.',
          es: 'P no está en el eje: b ≠ 0 y la transformación curva la cuadrícula. Pulse «Polo en el eje» para llevar P a u.',
        },
  });

  out.push({
    key: 'hopf',
    title: { en: 'The Hopf map S³ → S²', es: 'La aplicación de Hopf S³ → S²' },
    tex: gathered(
      `h(q) = q\\,i\\,\\bar q = R_q(i) \\in S^2`,
      `h^{-1}(\\mathbf b) = \\{\\, q_0 (\\cos\\varphi + i\\,${sin}\\varphi) \\,\\},\\quad h(q_0) = \\mathbf b`,
    ),
    note: {
      en: 'Multiplying q on the right by cos φ + i sin φ does not change q i q̄, so each point b of S² has a whole great circle of S³ over it: its fibre. Projected from −1, each fibre is a circle of ℝ³ (the fibre over i, through −1, is the i axis), and any two fibres are linked once.',
      es: 'Multiplicar q por la derecha por cos φ + i sen φ no cambia q i q̄, así que sobre cada punto b de S² hay toda una circunferencia máxima de S³: su fibra. Proyectada desde −1, cada fibra es una circunferencia de ℝ³ (la fibra sobre i, que pasa por −1, es el eje i), y dos fibras cualesquiera están enlazadas una vez.',
    },
  });

  const f0 = m.fibres[0];
  out.push({
    key: 'fibre',
    title: {
      en: 'The first base point’s fibre, projected',
      es: 'La fibra del primer punto base, proyectada',
    },
    tex: f0
      ? gathered(`\\mathbf b = ${vecTex(m.base[0])}`, spaceCurveTex(f0, lang))
      : `\\text{${es ? 'ningún punto base' : 'no base point'}}`,
    note: {
      en: 'Lifted back to S³, every point of this circle maps to b under h. Its colour in the view is the colour of b on the small sphere.',
      es: 'Devuelto a S³, cada punto de esta circunferencia va a b por h. Su color en la vista es el de b en la esfera pequeña.',
    },
  });
  return out;
}

/** The derivation panel's lines for this state, the step's own highlighted. */
export function derivation(snap: StereoSnapshot): readonly DerivationLine[] {
  const hl = STEP_HIGHLIGHT[snap.step - 1] ?? [];
  return lines(snap.model, snap.lang).map(({ key, ...line }) => ({ ...line, highlight: hl.includes(key) }));
}
