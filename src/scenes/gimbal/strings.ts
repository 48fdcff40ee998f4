/**
 * Every sentence of the gimbal scene that is not a parameter label or a step title (those are in
 * params.ts): the derivation's titles and notes, the description, the panel, the plot and the view's
 * labels, in English and Spanish. `{slot}`s are filled with `fill` (src/app/format.ts).
 */
import type { Text } from '../../app/types';

type Texts = Readonly<Record<string, Text>>;

/** Names of the three rings, outer to inner. */
export const RING_NAMES: readonly Text[] = [
  { en: 'outer', es: 'exterior' },
  { en: 'middle', es: 'intermedio' },
  { en: 'inner', es: 'interior' },
];

export const AXES_KIND = {
  moving: { en: 'moving axes', es: 'ejes móviles' },
  fixed: { en: 'fixed axes', es: 'ejes fijos' },
  movingLong: { en: 'moving (intrinsic) axes', es: 'ejes móviles (intrínseco)' },
  fixedLong: { en: 'fixed (extrinsic) axes', es: 'ejes fijos (extrínseco)' },
  movingShort: { en: ', moving', es: ', móvil' },
  fixedShort: { en: ', fixed', es: ', fijo' },
} as const satisfies Texts;

/** The derivation's titles, notes and errata. */
export const DERIVATION = {
  elementaryTitle: { en: 'One rotation per ring (2.1 h)', es: 'Un giro por anillo (2.1 h)' },
  elementaryNote: {
    en: 'The lecture’s yaw, pitch and roll are R_x, R_y and R_z, each a counter-clockwise (right-hand-rule) rotation about its axis. Each slider turns one ring about its own pivot axis.',
    es: 'Los yaw, pitch y roll del texto son R_x, R_y y R_z, cada uno un giro antihorario (regla de la mano derecha) en torno a su eje. Cada deslizador gira un anillo en torno a su propio eje de pivote.',
  },
  elementaryErratum: {
    en: 'The lecture names the rotation about x “yaw” and the one about z “roll”. In aerospace usage (x forward, z down) it is the other way round: roll is about x and yaw about z. The matrices themselves are correct; here the controls are labelled by axis.',
    es: 'El texto llama «yaw» al giro en torno a x y «roll» al giro en torno a z. En aeronáutica (x hacia delante, z hacia abajo) es al revés: el alabeo (roll) es en torno a x y la guiñada (yaw) en torno a z. Las matrices son correctas; aquí los controles se etiquetan por eje.',
  },
  productTitle: {
    en: 'The orientation, order {order} ({kind})',
    es: 'La orientación, orden {order} ({kind})',
  },
  productNote: {
    en: 'Read the product as the gimbal: the left factor is the outer ring (it turns about a fixed axis), the middle factor the middle ring, the right factor the inner ring that carries the body. With fixed axes the outer ring is the rotation applied last; with moving axes, the first.',
    es: 'Lea el producto como el cardán: el factor de la izquierda es el anillo exterior (gira en torno a un eje fijo), el del medio el anillo intermedio, el de la derecha el anillo interior que lleva el cuerpo. Con ejes fijos el anillo exterior es el giro que se aplica al final; con ejes móviles, el primero.',
  },
  orderTitle: { en: 'Order matters', es: 'El orden importa' },
  orderNote: {
    en: 'The same three angles about the same axes, multiplied in the reverse order (order {ghost}), give another orientation: the ghost in the view at step 2.',
    es: 'Los mismos tres ángulos en torno a los mismos ejes, multiplicados en el orden inverso (orden {ghost}), dan otra orientación: el fantasma de la vista en el paso 2.',
  },
  rateTitle: { en: 'Degrees of freedom: the rate map J', es: 'Grados de libertad: la aplicación J' },
  rateNote: {
    en: 'Column k of J is the world direction of the axis that angle k turns about. Only the middle angle enters det J: the lock is at a middle angle of ±90° for three distinct axes, 0° or 180° for sequences like zxz.',
    es: 'La columna k de J es la dirección, en el mundo, del eje en torno al que gira el ángulo k. Solo el ángulo del medio entra en det J: el bloqueo está en un ángulo del medio de ±90° con tres ejes distintos, de 0° o 180° en secuencias como zxz.',
  },
  rateErratum: {
    en: 'The lecture says the singularity occurs when any of the angles is ±π/2. Only the middle angle matters: for M = Rz(ψ)Ry(φ)Rx(θ), det J = cos φ, so θ = ±π/2 or ψ = ±π/2 are regular.',
    es: 'El texto dice que la singularidad aparece cuando cualquiera de los ángulos vale ±π/2. Solo importa el del medio: para M = Rz(ψ)Ry(φ)Rx(θ), det J = cos φ, así que θ = ±π/2 o ψ = ±π/2 son regulares.',
  },
  lockTitle: { en: 'At the lock one axis is lost', es: 'En el bloqueo se pierde un eje' },
  lockNote: {
    en: 'At a middle angle of {lockDeg}° the inner ring’s axis lies along the outer ring’s: only {expr} matters, so turning both rings together in the right proportion leaves the body still. The axis lost is ℓ, perpendicular to the outer axis {outer} and to the middle ring’s axis: no rate of the three angles turns the body about ℓ. Turning about the outer axis ({outerSym} alone) or about the middle ring’s axis (φ alone) still works, with finite rates.',
    es: 'Con un ángulo del medio de {lockDeg}° el eje del anillo interior queda alineado con el del exterior: solo importa {expr}, así que girar los dos anillos a la vez en la proporción justa deja el cuerpo quieto. El eje que se pierde es ℓ, perpendicular al eje exterior {outer} y al eje del anillo intermedio: ninguna velocidad de los tres ángulos gira el cuerpo en torno a ℓ. Girar en torno al eje exterior (solo {outerSym}) o en torno al eje del anillo intermedio (solo φ) sigue siendo posible, con velocidades finitas.',
  },
  quatTitle: { en: 'The quaternion of the same orientation', es: 'El cuaternión de la misma orientación' },
  quatNote: {
    en: 'Each factor is q_e(α) = (cos α/2, sin α/2 e), the rotation by α about e (Theorem 2.1). The quaternion is one point of S³ (with −q): no rings, nothing to align.',
    es: 'Cada factor es q_e(α) = (cos α/2, sen α/2 e), el giro de ángulo α en torno a e (teorema 2.1). El cuaternión es un punto de S³ (con −q): no hay anillos, nada que alinear.',
  },
  recoveredTitle: { en: 'Angles recovered from q', es: 'Ángulos recuperados de q' },
  recoveredLock: { en: '(lock)', es: '(bloqueo)' },
  recoveredNoteLock: {
    en: 'At the lock only {expr} is determined; this lab then sets the first angle to 0 and puts the whole combination into the other one.',
    es: 'En el bloqueo solo queda determinada {expr}; este laboratorio pone entonces el primer ángulo a 0 y lleva toda la combinación al otro.',
  },
  recoveredNote: {
    en: 'Away from the lock the angles recovered from q have the middle angle in [−90°, 90°] (three distinct axes) or [0°, 180°] (e.g. zxz): a slider value outside that range comes back as the other, equivalent triple.',
    es: 'Lejos del bloqueo, los ángulos recuperados de q tienen el ángulo del medio en [−90°, 90°] (tres ejes distintos) o en [0°, 180°] (p. ej. zxz): un valor fuera de ese intervalo vuelve como la otra terna equivalente.',
  },
  neverTitle: { en: 'The quaternion never locks', es: 'El cuaternión nunca se bloquea' },
  neverNote: {
    en: 'A small rotation moves q by a small amount, whatever the orientation: a rotation by δ moves q along S³ by an arc of δ/2 (the straight chord in ℝ⁴ is 2 sin(δ/4)). Near the lock, only a rotation with a part along the lost axis makes the Euler angles jump.',
    es: 'Un giro pequeño mueve q poco, sea cual sea la orientación: un giro de ángulo δ mueve q sobre S³ un arco de δ/2 (la cuerda recta en ℝ⁴ mide 2 sen(δ/4)). Cerca del bloqueo, solo un giro con una parte a lo largo del eje perdido hace saltar los ángulos de Euler.',
  },
} as const satisfies Texts;

/** The screen-reader sentence. */
export const DESCRIBE = {
  angle: { en: '{sym} = {deg}° about {axis}', es: '{sym} = {deg}° en torno a {axis}' },
  head: { en: 'Order {order} ({kind}): {angles}.', es: 'Orden {order} ({kind}): {angles}.' },
  lock: {
    en: '{head} Gimbal lock: the outer and inner axes are aligned, rank 2, determinant 0; only {expr} = {value}° matters. The lost axis is ℓ = {lost}: no rate of the angles turns the body about it; about the outer axis {outer} it still turns, {outerSym} alone.',
    es: '{head} Bloqueo del cardán: los ejes exterior e interior están alineados, rango 2, determinante 0; solo importa {expr} = {value}°. El eje perdido es ℓ = {lost}: ninguna velocidad de los ángulos gira el cuerpo en torno a él; en torno al eje exterior {outer} sigue girando, solo con {outerSym}.',
  },
  free: {
    en: '{head} Three degrees of freedom, determinant {det}.{near}',
    es: '{head} Tres grados de libertad, determinante {det}.{near}',
  },
  near: { en: ' Near the lock: {dist}° away.', es: ' Cerca del bloqueo: a {dist}°.' },
} as const satisfies Texts;

/** The panel. */
export const PANEL = {
  lockBig: { en: 'GIMBAL LOCK: 2 degrees of freedom', es: 'BLOQUEO DEL CARDÁN: 2 grados de libertad' },
  lockDof: {
    en: 'rank J = 2, det J = 0. The outer and inner axes are aligned (highlighted); only {expr} = {value}° matters.',
    es: 'rango J = 2, det J = 0. Los ejes exterior e interior están alineados (resaltados); solo importa {expr} = {value}°.',
  },
  freeBig: { en: '3 degrees of freedom', es: '3 grados de libertad' },
  freeDof: { en: 'rank J = 3, det J = {detName} = {det}', es: 'rango J = 3, det J = {detName} = {det}' },
  lost: {
    en: 'Lost axis ℓ = {lost}: perpendicular to the outer axis {outer} and to the middle ring’s axis {mid}. No rates of θ, φ, ψ turn the body about ℓ. Still possible: about {outer}, {outerSym} alone (the outer ring); about the middle ring’s axis, φ alone.',
    es: 'Eje perdido ℓ = {lost}: perpendicular al eje exterior {outer} y al eje del anillo intermedio {mid}. Ninguna velocidad de θ, φ, ψ gira el cuerpo en torno a ℓ. Sigue siendo posible: en torno a {outer}, solo {outerSym} (el anillo exterior); en torno al eje del anillo intermedio, solo φ.',
  },
  nearLost: {
    en: 'The axis that will be lost at the lock: ℓ = {lost} (perpendicular to the outer axis {outer} and to the middle ring’s axis).',
    es: 'El eje que se perderá en el bloqueo: ℓ = {lost} (perpendicular al eje exterior {outer} y al eje del anillo intermedio).',
  },
  middle: {
    en: 'Middle angle {sym} = {deg}°, {dist}° from the lock ({lock}°).{near}',
    es: 'Ángulo del medio {sym} = {deg}°, a {dist}° del bloqueo ({lock}°).{near}',
  },
  approaching: { en: ' Approaching the lock.', es: ' Cerca del bloqueo.' },
  tableTitle: {
    en: 'Which angle turns which ring (order {order})',
    es: 'Qué ángulo gira qué anillo (orden {order})',
  },
  headAngle: { en: 'Angle', es: 'Ángulo' },
  headAxis: { en: 'Axis', es: 'Eje' },
  headRing: { en: 'Ring', es: 'Anillo' },
  headLecture: { en: 'Lecture', es: 'Texto' },
  headAerospace: { en: 'Aerospace', es: 'Aeronáutica' },
  tableNote: {
    en: 'The lecture calls the rotation about x yaw and about z roll; aerospace usage (x forward, z down) swaps them. The aircraft in the view has its nose on +x and its fin towards +z, so for it x is roll. With fixed axes the outer ring is the rotation applied last; with moving axes, the first.',
    es: 'El texto llama yaw al giro en torno a x y roll al giro en torno a z; en aeronáutica (x hacia delante, z hacia abajo) es al revés. El avión de la vista tiene el morro en +x y la deriva hacia +z, así que en él x es el alabeo (roll). Con ejes fijos, el anillo exterior es el último giro aplicado; con ejes móviles, el primero.',
  },
  tryTitle: { en: 'Try', es: 'Pruebe' },
  toLock: { en: 'Go to the lock ({sym} → {lock}°)', es: 'Ir al bloqueo ({sym} → {lock}°)' },
  sweep: { en: 'Sweep {o} and {i} together (at the lock)', es: 'Girar {o} y {i} a la vez (en el bloqueo)' },
  sweepHelp: {
    en: 'Only at the lock: two rings turn and the body stays still.',
    es: 'Solo en el bloqueo: los dos anillos giran y el cuerpo queda quieto.',
  },
  nudge: { en: 'Turn 10° about {axis}', es: 'Girar 10° en torno a {axis}' },
  nudgeIdle: {
    en: 'Ask for a small rotation of the body about x, y or z. Near the lock, a rotation with a part along the lost axis ℓ makes the outer and inner rings swing far; a rotation about the outer axis {outer} turns the outer ring alone, by the same 10°. The quaternion moves the same small amount every time.',
    es: 'Pida un giro pequeño del cuerpo en torno a x, y o z. Cerca del bloqueo, un giro con una parte a lo largo del eje perdido ℓ hace girar mucho los anillos exterior e interior; un giro en torno al eje exterior {outer} mueve solo el anillo exterior, los mismos 10°. El cuaternión se mueve siempre lo mismo, poco.',
  },
  nudgeDone: {
    en: 'Last rotation: {delta}° about {axis}. Euler angles: {jumps}; the rings turned up to {ratio} times faster than the body. The quaternion moved |Δq| = {dq} in ℝ⁴ (the chord, 2 sin(δ/4)); along S³ its arc is δ/2 = {arc}°.',
    es: 'Último giro: {delta}° en torno a {axis}. Ángulos de Euler: {jumps}; los anillos giraron hasta {ratio} veces más rápido que el cuerpo. El cuaternión se movió |Δq| = {dq} en ℝ⁴ (la cuerda, 2 sen(δ/4)); sobre S³ su arco es δ/2 = {arc}°.',
  },
  plotIntro: {
    en: 'The “Turn 10°” buttons also pick the plot’s axis.',
    es: 'Los botones «Girar 10°» eligen también el eje de la gráfica.',
  },
  plotFree: {
    en: 'About {axis}{outerNote}: {rates} at every middle angle, the lock included, because {axis} has no part along the lost axis ℓ.',
    es: 'En torno a {axis}{outerNote}: {rates} en todo ángulo del medio, también en el bloqueo, porque {axis} no tiene parte a lo largo del eje perdido ℓ.',
  },
  outerNote: { en: ', the outer axis', es: ', el eje exterior' },
  plotLost: {
    en: 'About {axis}: φ̇ = {mid} at every middle angle, the lock included; {o}̇ and {i}̇ grow like 1/|det J| near the lock and are out of reach at it, because {axis} has a part {lost} along the lost axis ℓ.',
    es: 'En torno a {axis}: φ̇ = {mid} en todo ángulo del medio, también en el bloqueo; {o}̇ y {i}̇ crecen como 1/|det J| cerca del bloqueo y en él son inalcanzables, porque {axis} tiene una parte {lost} a lo largo del eje perdido ℓ.',
  },
  plotQ: {
    en: 'The quaternion needs nothing of the kind: |q̇| = ½|ω| always.',
    es: 'El cuaternión no necesita nada parecido: |q̇| = ½|ω| siempre.',
  },
  howSummary: { en: 'How this is computed', es: 'Cómo se calcula' },
  libsSummary: { en: 'What libraries return at the lock', es: 'Qué devuelven las bibliotecas en el bloqueo' },
  apolloSummary: { en: 'Apollo 11 and gimbal lock', es: 'Apolo 11 y el bloqueo del cardán' },
} as const satisfies Texts;

/** The paragraphs of the "What libraries return at the lock" note. */
export const LIBS: readonly Text[] = [
  {
    en: 'At the lock the first and third angles are not determined, only their sum or difference, so every library picks one by a rule of its own.',
    es: 'En el bloqueo el primer y el tercer ángulo no están determinados, solo su suma o su diferencia, así que cada biblioteca elige uno con una regla propia.',
  },
  {
    en: 'This lab: the lock is declared when the middle angle is within 10⁻⁷ rad of its singular value; the first angle is then set to 0 and the other carries the whole combination (for xyz at φ = ±90°: θ = 0, ψ = ψ ∓ θ).',
    es: 'Este laboratorio: el bloqueo se declara cuando el ángulo del medio está a menos de 10⁻⁷ rad de su valor singular; entonces el primer ángulo vale 0 y el otro lleva toda la combinación (para xyz en φ = ±90°: θ = 0, ψ = ψ ∓ θ).',
  },
  {
    en: 'three.js (its Euler angles from a rotation matrix, read in its source): the middle angle comes from an arcsine of one matrix entry; when that entry’s absolute value reaches 0.9999999 (about 0.026° from the lock) it sets the angle of the third letter of its order name to 0. Its orders are moving-axes, Tait–Bryan only: its ZYX is this lab’s xyz, Rz·Ry·Rx, and there it sets x = θ = 0, as this lab does.',
    es: 'three.js (sus ángulos de Euler a partir de una matriz de giro, leído en su código): el ángulo del medio sale del arcoseno de una entrada de la matriz; cuando su valor absoluto llega a 0,9999999 (unos 0,026° del bloqueo) pone a 0 el ángulo de la tercera letra del nombre del orden. Sus órdenes son de ejes móviles y solo Tait–Bryan: su ZYX es el xyz de este laboratorio, Rz·Ry·Rx, y ahí pone x = θ = 0, como este laboratorio.',
  },
  {
    en: 'scipy (per its documentation): in a gimbal lock it raises a warning and sets the third angle to zero; the angles returned still represent the rotation. The warning says “Gimbal lock detected”.',
    es: 'scipy (según su documentación): en un bloqueo emite un aviso y pone a cero el tercer ángulo; los ángulos devueltos siguen representando el giro. El aviso dice «Gimbal lock detected».',
  },
];

/** The paragraphs of the "How this is computed" note (for readers: no file or function names). */
export const HOW: readonly Text[] = [
  {
    en: 'The angle rates solve J α̇ = ω in the frame of the outer axis, the middle ring’s axis and the lost axis ℓ (perpendicular to both). The inner ring’s axis has no part along the middle ring’s, so only ω’s part along ℓ is divided by det J: that part alone grows near the lock. At the lock a turn about the outer axis goes to the outer ring alone (the inner rate is 0), the limit of the same formula.',
    es: 'Las velocidades de los ángulos resuelven J α̇ = ω en la base del eje exterior, el eje del anillo intermedio y el eje perdido ℓ (perpendicular a ambos). El eje del anillo interior no tiene parte a lo largo del intermedio, así que solo la parte de ω a lo largo de ℓ se divide por det J: solo esa parte crece cerca del bloqueo. En el bloqueo, un giro en torno al eje exterior lo hace solo el anillo exterior (la velocidad del interior es 0), el límite de la misma fórmula.',
  },
  {
    en: 'det J and the rank come from their closed forms (cos φ or ±sin φ), not from a numerical determinant; the lock is declared within 10⁻⁷ rad of the singular middle angle.',
    es: 'det J y el rango salen de sus fórmulas cerradas (cos φ o ±sen φ), no de un determinante numérico; el bloqueo se declara a menos de 10⁻⁷ rad del ángulo del medio singular.',
  },
  {
    en: 'During a small rotation the rings follow the body’s quaternion: at each frame the Euler triple nearest to the previous one is taken, so the rings turn continuously, fast where the middle angle passes near the lock.',
    es: 'Durante un giro pequeño los anillos siguen al cuaternión del cuerpo: en cada fotograma se toma la terna de Euler más cercana a la anterior, así que los anillos giran sin saltos, deprisa donde el ángulo del medio pasa cerca del bloqueo.',
  },
];

/** The paragraphs of the Apollo note. */
export const APOLLO: readonly Text[] = [
  {
    en: 'The lecture mentions Apollo 11. The Apollo guidance platform (the inertial measurement unit) was held by three gimbals, outer, middle and inner, so some attitudes of the spacecraft relative to the platform had to be avoided: near the lock the platform could no longer be held still. On Apollo 11, Houston told Michael Collins that he was manoeuvring close to gimbal lock, and he asked for “a fourth gimbal for Christmas” (Gemini’s platform had four).',
    es: 'El texto menciona el Apolo 11. La plataforma de guiado del Apolo (la unidad de medida inercial) iba montada en tres cardanes, exterior, intermedio e interior, así que había que evitar algunas actitudes de la nave respecto a la plataforma: cerca del bloqueo la plataforma ya no podía mantenerse quieta. En el Apolo 11, Houston avisó a Michael Collins de que maniobraba cerca del bloqueo, y él pidió «un cuarto cardán por Navidad» (la plataforma del Gemini tenía cuatro).',
  },
  {
    en: 'Sources: the Apollo Lunar Surface Journal note “Gimbal Angles, Gimbal Lock, and a Fourth Gimbal for Christmas” (E. M. Jones and P. Fjeld), and MIT Instrumentation Laboratory report E-1344, “Considerations of Apollo IMU Gimbal Lock” (D. Hoag, 1963). The warning and lock angles of the real system are not quoted here because they were not checked.',
    es: 'Fuentes: la nota del Apollo Lunar Surface Journal «Gimbal Angles, Gimbal Lock, and a Fourth Gimbal for Christmas» (E. M. Jones y P. Fjeld) y el informe E-1344 del MIT Instrumentation Laboratory, «Considerations of Apollo IMU Gimbal Lock» (D. Hoag, 1963). Los ángulos de aviso y de bloqueo del sistema real no se citan aquí porque no se comprobaron.',
  },
];

/** The rate plot. */
export const PLOT = {
  heading: {
    en: 'Angle rates needed to turn about {axis} (ω = 1)',
    es: 'Velocidades para girar en torno a {axis} (ω = 1)',
  },
  xLabel: { en: 'middle angle {sym}', es: 'ángulo del medio {sym}' },
  now: { en: 'now', es: 'ahora' },
  yLabel: { en: 'angle rate', es: 'velocidad angular' },
  series: { en: '{rate} ({ring} ring)', es: '{rate} (anillo {ring})' },
  outOfReach: { en: '{o}̇ and {i}̇ out of reach (lost axis)', es: '{o}̇ y {i}̇ inalcanzables (eje perdido)' },
  title: {
    en: 'Plot: the rates of θ, φ, ψ needed to turn about {axis} at unit rate, against the middle angle, beside |q̇| = ½. Now ({sym} = {deg}°): {values}.',
    es: 'Gráfica: velocidades de θ, φ, ψ necesarias para girar en torno a {axis} a velocidad 1, según el ángulo del medio, junto a |q̇| = ½. Ahora ({sym} = {deg}°): {values}.',
  },
} as const satisfies Texts;

/** The view's labels. */
export const LABELS = {
  ring: { en: '{sym} ({axis}) {ring}', es: '{sym} ({axis}) {ring}' },
  ghost: { en: 'ghost: order {order}', es: 'fantasma: orden {order}' },
  twin: { en: 'q: no rings, no lock', es: 'q: sin anillos, sin bloqueo' },
  lost: { en: 'ℓ, the lost axis', es: 'ℓ, el eje perdido' },
  aligned: { en: 'aligned axes', es: 'ejes alineados' },
} as const satisfies Texts;
