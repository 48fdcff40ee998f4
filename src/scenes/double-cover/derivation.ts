/**
 * The derivation panel's lines: data, not code paths. TeX templates get their numbers from the model
 * (src/math), never from user text; prose is plain text in both languages. Spanish TeX writes "sen"
 * and has no English word inside \text{}.
 */
import { colored, matTex, num, quatTex, vecTex } from '../../app/tex';
import type { DerivationLine, Lang } from '../../app/types';
import { atInfinity, type DoubleCoverModel, type DoubleCoverSnapshot } from './model';

/** Which derivation lines (by key) each presenter step highlights. */
const STEP_HIGHLIGHT: readonly (readonly string[])[] = [
  ['projection'],
  ['antipode', 'sameMatrix'],
  ['loop'],
  ['loop'],
  ['belt'],
  ['quotient'],
];

const Q = colored('q', 'q');
const MQ = colored('minusQ', '-q');
const PQ = `p(${Q})`;
const PMQ = `p(${MQ})`;

function pointTex(p: readonly number[] | null): string {
  return p === null ? '\\infty' : vecTex(p);
}

/** Several formula lines, centred one under the other (long lines would overflow a phone). */
function gathered(...rows: string[]): string {
  return `\\begin{gathered}${rows.join(' \\\\ ')}\\end{gathered}`;
}

function degreesTex(deg: number): string {
  return `{${num(deg, 4)}}^\\circ`;
}

type Keyed = DerivationLine & { readonly key: string };

/** \sin, or \operatorname{sen} in Spanish. */
function sinTex(lang: Lang): string {
  return lang === 'es' ? '\\operatorname{sen}' : '\\sin';
}

function lines(m: DoubleCoverModel, lang: Lang): Keyed[] {
  const sin = sinTex(lang);
  const th = degreesTex(m.angleDeg);
  const u = vecTex(m.u);
  const inf = atInfinity(m);
  const out: Keyed[] = [];

  out.push({
    key: 'theorem',
    title: {
      en: 'Theorem 2.1: the polar form and its rotation',
      es: 'Teorema 2.1: la forma polar y su giro',
    },
    tex: gathered(
      `\\theta = ${th},\\quad \\mathbf u = ${u}`,
      `${Q} = \\left(\\cos\\tfrac{\\theta}{2},\\ ${sin}\\tfrac{\\theta}{2}\\,\\mathbf u\\right) = ${colored('q', quatTex(m.q))}`,
    ),
    note: {
      en: 'Theorem 2.1: for a unit vector u and an angle θ, R_q(x) = q x q⁻¹ is the rotation by θ about u, counter-clockwise seen from the tip of u looking back at the origin (right-hand rule). Its proof, by two reflections, is in the reflections scene, step 6.',
      es: 'Teorema 2.1: para un vector unitario u y un ángulo θ, R_q(x) = q x q⁻¹ es el giro de ángulo θ en torno a u, antihorario visto desde la punta de u mirando hacia el origen (regla de la mano derecha). Su demostración, con dos reflexiones, está en la escena de reflexiones, paso 6.',
    },
    erratum: {
      en: 'The printed statement of Theorem 2.1 says “clockwise”. With x ↦ q x q⁻¹ and right-handed axes the rotation is counter-clockwise seen from the tip of u, looking back at the origin; it looks clockwise to someone who stands at the origin and looks out along u.',
      es: 'El enunciado impreso del teorema 2.1 dice «en sentido horario». Con x ↦ q x q⁻¹ y ejes dextrógiros el giro es antihorario visto desde la punta de u, mirando hacia el origen; parece horario a quien está en el origen y mira hacia fuera en la dirección de u.',
    },
  });

  out.push({
    key: 'antipode',
    title: { en: 'The antipode −q', es: 'El antípoda −q' },
    tex:
      `${MQ} = \\left(\\cos\\tfrac{\\theta + 2\\pi}{2},\\ ${sin}\\tfrac{\\theta + 2\\pi}{2}\\,\\mathbf u\\right) = ` +
      colored('minusQ', quatTex(m.minusQ)),
    note: {
      en: '−q is the polar form of θ + 360° about the same axis (equally, 360° − θ about −u): a different point of S³, the same rotation.',
      es: '−q es la forma polar de θ + 360° en torno al mismo eje (o de 360° − θ en torno a −u): otro punto de S³, el mismo giro.',
    },
  });

  out.push({
    key: 'sameMatrix',
    title: {
      en: 'Observation (b): R_λq = R_q, here with λ = −1',
      es: 'Observación (b): R_λq = R_q, aquí con λ = −1',
    },
    tex: `R_{${Q}} = ${matTex(m.R, 3, 3)}\\qquad R_{${MQ}} = ${matTex(m.RMinus, 3, 3)}`,
    note: {
      en: `Each entry of R_q is quadratic in the components of q (over |q|²), so the sign cancels: the two matrices, each computed from its own quaternion, agree to ${m.matrixDiff === 0 ? 'the last digit' : m.matrixDiff.toExponential(1)}. Both points drive the same body.`,
      es: `Cada entrada de R_q es cuadrática en las componentes de q (dividida por |q|²), así que el signo se cancela: las dos matrices, cada una calculada con su propio cuaternión, coinciden ${m.matrixDiff === 0 ? 'hasta la última cifra' : `hasta ${m.matrixDiff.toExponential(1)}`}. Los dos puntos mueven el mismo cuerpo.`,
    },
  });

  out.push({
    key: 'quotient',
    title: { en: 'SO(3) ≅ S³/{±1} ≅ ℝP³', es: 'SO(3) ≅ S³/{±1} ≅ ℝP³' },
    tex: gathered(
      `S^3 \\to SO(3),\\ q \\mapsto R_q\\ \\text{${lang === 'es' ? 'sobreyectiva' : 'onto'}},\\quad \\ker = \\{1, -1\\}`,
      `\\Longrightarrow\\ SO(3) \\cong S^3/\\{\\pm 1\\} \\cong \\mathbb{R}P^3`,
    ),
    note: {
      en: 'Onto: every rotation has an axis and an angle (Euler’s rotation theorem), and Theorem 2.1 gives a q for them. Kernel: R_q = I only for real q, so q = ±1 on S³. A rotation is a pair {q, −q} of antipodal points: as a manifold SO(3) is ℝP³, as a group S³/{±1}.',
      es: 'Sobreyectividad: todo giro tiene eje y ángulo (teorema de rotación de Euler), y el teorema 2.1 da un q para ellos. Núcleo: R_q = I solo para q real, así que q = ±1 en S³. Un giro es un par {q, −q} de puntos antípodas: como variedad SO(3) es ℝP³, como grupo S³/{±1}.',
    },
    erratum: {
      en: 'The lecture credits the identification to Theorem 2.1 alone. The theorem shows that the map is onto SO(3); the kernel {±1} (observation (b) and its converse) is the other half.',
      es: 'El texto atribuye la identificación solo al teorema 2.1. El teorema da la sobreyectividad de la aplicación en SO(3); el núcleo {±1} (la observación (b) y su recíproco) es la otra mitad.',
    },
  });

  const pq = m.p;
  out.push({
    key: 'projection',
    title: { en: 'Stereographic projection from −1', es: 'Proyección estereográfica desde −1' },
    tex:
      pq === null
        ? `${PQ} = \\frac{\\mathbf x}{1 + a_0}:\\quad ${Q} = -1,\\ \\ 1 + a_0 = 0 \\ \\Rightarrow\\ ${PQ} = \\infty`
        : gathered(
            `${PQ} = \\frac{\\mathbf x}{1 + a_0} = \\tan\\tfrac{\\theta}{4}\\,\\mathbf u`,
            `= \\frac{${vecTex(m.q.slice(1))}}{${num(m.partsQ.onePlusA0, 6)}} = ${colored('q', vecTex(pq))}`,
          ),
    note: {
      en: '1 is the origin, the pure unit quaternions are the unit sphere, −1 is the point at infinity. A great circle through 1 and −1 becomes a line through the origin: the i, j, k lines of the frame, and the line along u that q travels.',
      es: '1 es el origen, los cuaterniones puros unitarios son la esfera unidad, −1 es el punto del infinito. Un círculo máximo por 1 y −1 se convierte en una recta por el origen: las rectas i, j, k del marco y la recta según u que recorre q.',
    },
  });

  const parts = m.partsQ;
  out.push({
    key: 'projectionAccurate',
    title: { en: 'Near −1: the accurate form', es: 'Cerca de −1: la forma precisa' },
    tex: gathered(
      `1 + a_0 = ${num(parts.onePlusA0, 9)},\\quad |\\mathbf x|^2 = ${num(parts.xNormSq, 9)},\\quad 1 - a_0 = ${num(parts.oneMinusA0, 9)}`,
      pq === null
        ? `\\mathbf x = 0:\\ ${PQ} = \\infty`
        : `${PQ} = \\frac{\\mathbf x\\,(1 - a_0)}{|\\mathbf x|^2} = ${colored('q', vecTex(pq, 6))}`,
    ),
    note: {
      en: 'Both forms agree on S³, since |x|² = (1 + a0)(1 − a0). When a0 < 0 (q near −1), 1 + a0 loses digits to cancellation (a relative error of 9e-5 at a rotation of 2π − 1e-6); x(1 − a0)/|x|² stays accurate there.',
      es: 'Las dos formas coinciden en S³, pues |x|² = (1 + a0)(1 − a0). Si a0 < 0 (q cerca de −1), 1 + a0 pierde cifras por cancelación (un error relativo de 9e-5 en un giro de 2π − 1e-6); x(1 − a0)/|x|² sigue siendo precisa ahí.',
    },
  });

  out.push({
    key: 'antipodeLine',
    title: {
      en: 'p(q) and p(−q): one line through 1, opposite sides, |p(q)|·|p(−q)| = 1',
      es: 'p(q) y p(−q): una recta por 1, lados opuestos, |p(q)|·|p(−q)| = 1',
    },
    tex:
      inf === null
        ? gathered(
            `${PMQ} = -\\frac{${PQ}}{|${PQ}|^2} = ${colored('minusQ', pointTex(m.pMinus))}`,
            `|${PQ}|\\,|${PMQ}| = ${num(m.pNorm ?? 0, 4)} \\times ${num(m.pMinusNorm ?? 0, 4)} = ${num(m.normProduct ?? 0, 12)}`,
          )
        : inf === 'q'
          ? `${Q} = -1:\\ ${PQ} = \\infty,\\quad ${MQ} = 1:\\ ${PMQ} = ${colored('minusQ', pointTex(m.pMinus))}`
          : `${Q} = 1:\\ ${PQ} = ${colored('q', pointTex(m.p))},\\quad ${MQ} = -1:\\ ${PMQ} = \\infty`,
    note: {
      en: 'p(−q) = −x/(1 − a0): the direction opposite to x, and length 1/|p(q)|. Inside the unit sphere on one side, outside on the other; the further q is from 1, the closer −q is.',
      es: 'p(−q) = −x/(1 − a0): el sentido opuesto al de x, y longitud 1/|p(q)|. Dentro de la esfera unidad por un lado, fuera por el otro; cuanto más lejos está q de 1, más cerca está −q.',
    },
  });

  out.push({
    key: 'loop',
    title: { en: 'The loop θ ↦ q(θ), θ from 0 to 4π', es: 'El lazo θ ↦ q(θ), θ de 0 a 4π' },
    tex: gathered(
      `${Q}(0) = 1,\\quad ${Q}(2\\pi) = -1,\\quad ${Q}(4\\pi) = 1;\\qquad R_{${Q}(2\\pi)} = R_{${Q}(4\\pi)} = I`,
      `${Q}(${th}) = ${colored('q', quatTex(m.q))}`,
    ),
    note: {
      en: 'q travels a great circle of S³ through 1 and −1 (projected: the line along u, through infinity). After one turn the body is back, but q is at −1, the antipode of where it started: the path in S³ is not closed. Only after two turns is q back at 1. So the 360° loop of rotations cannot be shrunk to a point, while the 720° loop can: π₁(SO(3)) = ℤ/2.',
      es: 'q recorre un círculo máximo de S³ por 1 y −1 (proyectado: la recta según u, pasando por el infinito). Tras una vuelta el cuerpo ha vuelto, pero q está en −1, el antípoda de donde empezó: el camino en S³ no se cierra. Solo tras dos vueltas vuelve q a 1. Por eso el lazo de giros de 360° no se puede encoger a un punto y el de 720° sí: π₁(SO(3)) = ℤ/2.',
    },
  });

  const tau = m.untwist;
  out.push({
    key: 'belt',
    title: { en: 'The belt trick (Dirac)', es: 'El truco del cinturón (Dirac)' },
    tex: gathered(
      `F_\\tau(s) = R(2\\pi s, \\mathbf u)\\,R(2\\pi s, \\mathbf v_\\tau),\\quad \\mathbf v_\\tau = \\cos(\\pi\\tau)\\,\\mathbf u + ${sin}(\\pi\\tau)\\,\\mathbf w`,
      `\\tau = ${num(tau, 2)}:\\quad f_\\tau(1) = (\\cos\\pi, ${sin}\\pi\\,\\mathbf u)(\\cos\\pi, ${sin}\\pi\\,\\mathbf v_\\tau) = (-1)(-1) = 1`,
    ),
    note: {
      en: `The belt is a path s ↦ F(s) in SO(3) from the wall (I, s = 0) to the body (R_q, s = 1). Turning the body by θ about u twists it: F(s) = R(sθ, u). At θ = 4π write the twist as two 2π twists and swing the second axis v from u through w (⊥ u) to −u: the ends never move (each factor is I at s = 1), and at τ = 1 the belt is flat, F = I. At θ = 2π no such deformation exists: its lift to S³ ends at −1, and a continuous deformation cannot move it to 1; try it at 360°: the same swing flattens the belt only by turning the body once more (about u × w), while q travels on from −1 back to 1, which is the 720° loop again. ${m.untwistable ? (m.angleDeg === 0 ? 'Now θ = 0: nothing to undo.' : 'Now θ = 720°: the belt can be untwisted.') : `Now θ = ${num(m.angleDeg, 4)}°: this twist cannot be undone with the body held still.`}`,
      es: `El cinturón es un camino s ↦ F(s) en SO(3) de la pared (I, s = 0) al cuerpo (R_q, s = 1). Girar el cuerpo θ en torno a u lo retuerce: F(s) = R(sθ, u). Con θ = 4π se escribe la torsión como dos de 2π y se hace girar el segundo eje v de u, pasando por w (⊥ u), a −u: los extremos no se mueven (cada factor es I en s = 1) y con τ = 1 el cinturón queda plano, F = I. Con θ = 2π no hay tal deformación: su levantamiento a S³ acaba en −1, y ninguna deformación continua lo lleva a 1; pruébelo a 360°: el mismo giro solo aplana el cinturón haciendo girar el cuerpo una vez más (en torno a u × w), mientras q viaja de −1 de vuelta a 1, que es otra vez el lazo de 720°. ${m.untwistable ? (m.angleDeg === 0 ? 'Ahora θ = 0: no hay nada que deshacer.' : 'Ahora θ = 720°: el cinturón se puede destorcer.') : `Ahora θ = ${num(m.angleDeg, 4)}°: esta torsión no se puede deshacer con el cuerpo quieto.`}`,
    },
  });

  return out;
}

/** The derivation panel's lines for a state, the current step's lines highlighted. */
export function derivation(snap: DoubleCoverSnapshot): DerivationLine[] {
  const marks = STEP_HIGHLIGHT[Math.min(STEP_HIGHLIGHT.length, Math.max(1, snap.step)) - 1];
  return lines(snap.model, snap.lang).map(({ key, ...line }) => ({
    ...line,
    highlight: marks.includes(key),
  }));
}
