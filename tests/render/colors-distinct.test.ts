/**
 * One meaning per colour also means two meanings never look alike: every two tokens of the legend
 * (all but `bodyAccent`, a shade of the body) differ by CIEDE2000 ΔE ≥ 5 in every theme, compared as
 * drawn (each theme's line shade, colorFor). The first version of the palette had NLERP's yellow,
 * darkened to 3:1 on the light background, and Euler's olive at ΔE 2.6: the same colour. CIEDE2000
 * as Sharma, Wu and Dalal (2005) give it; their published pairs check the formula.
 */
import { describe, expect, it } from 'vitest';
import { COLORS, colorFor, type ColorToken, type ThemeName } from '../../src/render/colors';

type Lab = [number, number, number];

function lab(hex: string): Lab {
  const n = parseInt(hex.slice(1), 16);
  const lin = (c: number): number => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  };
  const [r, g, b] = [lin((n >> 16) & 255), lin((n >> 8) & 255), lin(n & 255)];
  const x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const f = (t: number): number => (t > 216 / 24389 ? Math.cbrt(t) : ((24389 / 27) * t + 16) / 116);
  return [116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))];
}

const deg = Math.PI / 180;
/** CIEDE2000 colour difference of two Lab colours (kL = kC = kH = 1). */
export function deltaE2000([L1, a1, b1]: Lab, [L2, a2, b2]: Lab): number {
  const C1 = Math.hypot(a1, b1);
  const C2 = Math.hypot(a2, b2);
  const Cb7 = ((C1 + C2) / 2) ** 7;
  const G = 0.5 * (1 - Math.sqrt(Cb7 / (Cb7 + 25 ** 7)));
  const a1p = (1 + G) * a1;
  const a2p = (1 + G) * a2;
  const C1p = Math.hypot(a1p, b1);
  const C2p = Math.hypot(a2p, b2);
  const hue = (b: number, a: number): number =>
    a === 0 && b === 0 ? 0 : (((Math.atan2(b, a) / deg) % 360) + 360) % 360;
  const h1p = hue(b1, a1p);
  const h2p = hue(b2, a2p);
  const dLp = L2 - L1;
  const dCp = C2p - C1p;
  let dh = h2p - h1p;
  if (C1p * C2p === 0) dh = 0;
  else if (dh > 180) dh -= 360;
  else if (dh < -180) dh += 360;
  const dHp = 2 * Math.sqrt(C1p * C2p) * Math.sin((dh / 2) * deg);
  const Lbp = (L1 + L2) / 2;
  const Cbp = (C1p + C2p) / 2;
  let hbp = h1p + h2p;
  if (C1p * C2p !== 0) {
    if (Math.abs(h1p - h2p) <= 180) hbp = (h1p + h2p) / 2;
    else hbp = h1p + h2p < 360 ? (h1p + h2p + 360) / 2 : (h1p + h2p - 360) / 2;
  }
  const T =
    1 -
    0.17 * Math.cos((hbp - 30) * deg) +
    0.24 * Math.cos(2 * hbp * deg) +
    0.32 * Math.cos((3 * hbp + 6) * deg) -
    0.2 * Math.cos((4 * hbp - 63) * deg);
  const dTheta = 30 * Math.exp(-(((hbp - 275) / 25) ** 2));
  const Rc = 2 * Math.sqrt(Cbp ** 7 / (Cbp ** 7 + 25 ** 7));
  const SL = 1 + (0.015 * (Lbp - 50) ** 2) / Math.sqrt(20 + (Lbp - 50) ** 2);
  const SC = 1 + 0.045 * Cbp;
  const SH = 1 + 0.015 * Cbp * T;
  const RT = -Math.sin(2 * dTheta * deg) * Rc;
  return Math.sqrt((dLp / SL) ** 2 + (dCp / SC) ** 2 + (dHp / SH) ** 2 + RT * (dCp / SC) * (dHp / SH));
}

const THEMES: ThemeName[] = ['light', 'dark', 'projector'];
const LEGEND = (Object.keys(COLORS) as ColorToken[]).filter((t) => t !== 'bodyAccent');

describe('colour tokens are told apart', () => {
  it('CIEDE2000 matches Sharma, Wu and Dalal’s test pairs', () => {
    const pairs: [Lab, Lab, number][] = [
      [[50, 2.6772, -79.7751], [50, 0, -82.7485], 2.0425],
      [[50, -1.3802, -84.2814], [50, 0, -82.7485], 1.0],
      [[50, 2.5, 0], [73, 25, -18], 27.1492],
      [[50, 2.5, 0], [50, 3.1736, 0.5854], 1.0],
      [[60.2574, -34.0099, 36.2677], [60.4626, -34.1751, 39.4387], 1.2644],
      [[22.7233, 20.0904, -46.694], [23.0331, 14.973, -42.5619], 2.0373],
    ];
    for (const [a, b, want] of pairs) expect(deltaE2000(a, b)).toBeCloseTo(want, 3);
    expect(lab('#ffffff')[0]).toBeCloseTo(100, 1);
  });

  for (const theme of THEMES) {
    it(`${theme}: every two tokens differ by ΔE₀₀ ≥ 5 as drawn`, () => {
      const close: string[] = [];
      for (let x = 0; x < LEGEND.length; x++)
        for (let y = x + 1; y < LEGEND.length; y++) {
          const d = deltaE2000(lab(colorFor(LEGEND[x], theme)), lab(colorFor(LEGEND[y], theme)));
          if (d < 5) close.push(`${LEGEND[x]}/${LEGEND[y]} ${d.toFixed(1)}`);
        }
      expect(close).toEqual([]);
    });
  }
});
