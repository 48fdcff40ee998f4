import { describe, expect, it } from 'vitest';
import { PARAMS } from '../../src/scenes/gimbal/params';

const TAIL_EN =
  'The lecture calls the rotation about x “yaw” and about z “roll”; aerospace usage swaps these two names.';
const TAIL_ES =
  'El texto llama «yaw» (guiñada) al giro en torno a x y «roll» (alabeo) al giro en torno a z; en aeronáutica es al revés.';

describe('gimbal params: the three angles from one spec builder', () => {
  it('are degree sliders over [−180°, 180°] in whole degrees, with their own labels and defaults', () => {
    const want = [
      ['yaw', 30, 'θ, 1st angle (xyz: about x, “yaw”)', 'θ, 1.er ángulo (xyz: en torno a x, «yaw»)'],
      [
        'pitch',
        40,
        'φ, 2nd angle, the middle one (xyz: about y, “pitch”)',
        'φ, 2.º ángulo, el del medio (xyz: en torno a y, «pitch»)',
      ],
      ['roll', 20, 'ψ, 3rd angle (xyz: about z, “roll”)', 'ψ, 3.er ángulo (xyz: en torno a z, «roll»)'],
    ] as const;
    for (const [name, def, en, es] of want) {
      const { help, ...rest } = PARAMS[name];
      expect(rest, name).toStrictEqual({
        kind: 'number',
        label: { en, es },
        unit: '°',
        default: def,
        min: -180,
        max: 180,
        step: 1,
      });
      expect(Object.keys(PARAMS[name])).toEqual([
        'kind',
        'label',
        'unit',
        'default',
        'min',
        'max',
        'step',
        'help',
      ]);
      expect(help?.en.endsWith(TAIL_EN), name).toBe(true);
      expect(help?.es.endsWith(TAIL_ES), name).toBe(true);
    }
  });

  it('say each angle’s place in the sequence and its axis in the default order', () => {
    expect(PARAMS.yaw.help).toStrictEqual({
      en: `The first angle of the sequence, in degrees. In the default order xyz: θ about the x axis. ${TAIL_EN}`,
      es: `El primer ángulo de la secuencia, en grados. En el orden por defecto xyz: θ en torno al eje x. ${TAIL_ES}`,
    });
    expect(PARAMS.pitch.help).toStrictEqual({
      en: `The second (middle) angle of the sequence, in degrees. In the default order xyz: φ about the y axis. The lock is at φ = ±90°. ${TAIL_EN}`,
      es: `El segundo (del medio) ángulo de la secuencia, en grados. En el orden por defecto xyz: φ en torno al eje y. El bloqueo está en φ = ±90°. ${TAIL_ES}`,
    });
    expect(PARAMS.roll.help).toStrictEqual({
      en: `The third angle of the sequence, in degrees. In the default order xyz: ψ about the z axis. ${TAIL_EN}`,
      es: `El tercer ángulo de la secuencia, en grados. En el orden por defecto xyz: ψ en torno al eje z. ${TAIL_ES}`,
    });
  });

  it('give each angle its own spec object (no shared record a caller could change for all three)', () => {
    expect(PARAMS.yaw).not.toBe(PARAMS.pitch);
    expect(PARAMS.yaw.help).not.toBe(PARAMS.roll.help);
  });
});
