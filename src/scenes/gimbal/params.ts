/**
 * The gimbal scene's parameters and presenter steps (in the main chunk: keep it small). Angles are
 * degrees in the URL, the controls and the whole scene; the model turns them into radians once.
 */
import type { NumberParam, ParamsOf, ParamSpecs, StepSpec, Text } from '../../kit/types';
import { EULER_ORDERS } from '../../math/euler-orders';

/** Labels of the 24 orders in the select: fixed (extrinsic) or moving (intrinsic) axes. */
function orderLabels(): Record<string, Text> {
  const out: Record<string, Text> = {};
  for (const o of EULER_ORDERS) {
    const moving = o !== o.toLowerCase();
    const kind = o[0].toLowerCase() === o[2].toLowerCase() ? 'Euler' : 'Tait–Bryan';
    const lab = o === 'xyz';
    out[o] = {
      en: `${o} (${kind}, ${moving ? 'moving' : 'fixed'} axes${lab ? ', this lab’s' : ''})`,
      es: `${o} (${kind}, ejes ${moving ? 'móviles' : 'fijos'}${lab ? ', la de este laboratorio' : ''})`,
    };
  }
  return out;
}

/**
 * One of the three angles: degrees in [−180°, 180°], whole-degree steps, and its help text: its place
 * in the sequence, the axis it turns about in the default order xyz, and `more` if given.
 */
function angleSpec(
  label: Text,
  defaultDeg: number,
  pos: Text,
  symbol: string,
  axis: string,
  more?: Text,
): NumberParam {
  return {
    kind: 'number',
    label,
    unit: '°',
    default: defaultDeg,
    min: -180,
    max: 180,
    step: 1,
    help: {
      en: `The ${pos.en} angle of the sequence, in degrees. In the default order xyz: ${symbol} about the ${axis} axis.${more ? ` ${more.en}` : ''} The lecture calls the rotation about x “yaw” and about z “roll”; aerospace usage swaps these two names.`,
      es: `El ${pos.es} ángulo de la secuencia, en grados. En el orden por defecto xyz: ${symbol} en torno al eje ${axis}.${more ? ` ${more.es}` : ''} El texto llama «yaw» (guiñada) al giro en torno a x y «roll» (alabeo) al giro en torno a z; en aeronáutica es al revés.`,
    },
  };
}

export const PARAMS = {
  yaw: angleSpec(
    { en: 'θ, 1st angle (xyz: about x, “yaw”)', es: 'θ, 1.er ángulo (xyz: en torno a x, «yaw»)' },
    30,
    { en: 'first', es: 'primer' },
    'θ',
    'x',
  ),
  pitch: angleSpec(
    {
      en: 'φ, 2nd angle, the middle one (xyz: about y, “pitch”)',
      es: 'φ, 2.º ángulo, el del medio (xyz: en torno a y, «pitch»)',
    },
    40,
    { en: 'second (middle)', es: 'segundo (del medio)' },
    'φ',
    'y',
    { en: 'The lock is at φ = ±90°.', es: 'El bloqueo está en φ = ±90°.' },
  ),
  roll: angleSpec(
    { en: 'ψ, 3rd angle (xyz: about z, “roll”)', es: 'ψ, 3.er ángulo (xyz: en torno a z, «roll»)' },
    20,
    { en: 'third', es: 'tercer' },
    'ψ',
    'z',
  ),
  order: {
    kind: 'enum',
    label: { en: 'Order of the rotations', es: 'Orden de los giros' },
    default: 'xyz',
    options: EULER_ORDERS,
    optionLabels: orderLabels(),
    help: {
      en: 'The axes in the order the rotations are applied: lowercase = fixed axes (extrinsic), uppercase = moving axes (intrinsic), as scipy names them. The lecture leaves the order open; xyz, M = Rz(ψ)·Ry(φ)·Rx(θ), is this lab’s convention, chosen to match the lecture’s matrices.',
      es: 'Los ejes en el orden en que se aplican los giros: minúsculas = ejes fijos (extrínsecos), mayúsculas = ejes móviles (intrínsecos), como en scipy. El texto deja el orden abierto; xyz, M = Rz(ψ)·Ry(φ)·Rx(θ), es la convención de este laboratorio, elegida para casar con las matrices del texto.',
    },
  },
} as const satisfies ParamSpecs;

export type Params = ParamsOf<typeof PARAMS>;

/** The figures of the steps: the angles at the END of each step's animation (degrees). */
const START = { yaw: 30, pitch: 40, roll: 20 } as const;
const AT_LOCK = { yaw: 30, pitch: 90, roll: 20 } as const;

export const STEPS: readonly StepSpec<Params>[] = [
  { title: { en: 'One angle at a time', es: 'Un ángulo cada vez' }, preset: START },
  { title: { en: 'Order matters', es: 'El orden importa' }, preset: START },
  { title: { en: 'Approaching ±90°', es: 'Acercándose a ±90°' }, preset: { ...START, pitch: 82 } },
  { title: { en: 'The lock and the lost axis', es: 'El bloqueo y el eje perdido' }, preset: AT_LOCK },
  { title: { en: 'The quaternion alternative', es: 'La alternativa del cuaternión' }, preset: AT_LOCK },
];
