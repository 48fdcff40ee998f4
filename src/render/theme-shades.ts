/**
 * The colour tokens' theme shades in three.js. Scenes build their materials from the tokens' values
 * (`COLORS.axis`, `COLORS.nlerp`...); before each draw the viewport passes its scene here, and every
 * material whose colour is one of a token's shades (its value, or its line shade in any theme) is
 * given that token's line shade in the current theme (`colorFor(token, theme, 'line')`: 3:1 against
 * the view's background). So the dashed ink of a rotation axis turns white on the projector's
 * black, NLERP's yellow turns dark gold on the light theme, as the labels and formulas already do,
 * with no scene knowing about themes. Colours that are no token's (metal, glass, the theme's own
 * text) are left as they are. A token's shades never collide with another's (the colour tests keep
 * every value distinct). Allocation-free: the shades are made once; the walk reuses one callback.
 */
import * as THREE from 'three';
import { COLORS, colorFor, type ColorToken, type ThemeName } from './colors';

const THEMES: readonly ThemeName[] = ['light', 'dark', 'projector'];
const TOKENS = Object.keys(COLORS) as ColorToken[];
const hexOf = (s: string): number => parseInt(s.slice(1), 16);

/** Any of a token's shades (0xRRGGBB, sRGB) → the token. */
const TOKEN_OF = new Map<number, ColorToken>();
for (const t of TOKENS) TOKEN_OF.set(hexOf(COLORS[t]), t);
for (const theme of THEMES)
  for (const t of TOKENS) {
    const h = hexOf(colorFor(t, theme, 'line'));
    if (!TOKEN_OF.has(h)) TOKEN_OF.set(h, t);
  }

/** Each theme's line shade of each token, as a three.js colour. */
const SHADE: Record<ThemeName, Map<ColorToken, THREE.Color>> = {
  light: new Map(),
  dark: new Map(),
  projector: new Map(),
};
for (const theme of THEMES)
  for (const t of TOKENS) SHADE[theme].set(t, new THREE.Color(colorFor(t, theme, 'line')));

/** The token a colour is a shade of, or undefined. */
export function tokenOfColor(color: THREE.Color): ColorToken | undefined {
  return TOKEN_OF.get(color.getHex());
}

let current: ThemeName = 'light';
let changed = 0;

function shadeMaterial(m: THREE.Material): void {
  const c = (m as THREE.Material & { color?: THREE.Color }).color;
  if (!c || !(c as THREE.Color).isColor) return;
  const token = TOKEN_OF.get(c.getHex());
  if (token === undefined) return;
  const want = SHADE[current].get(token)!;
  if (c.equals(want)) return;
  c.copy(want);
  changed++;
}

function visit(o: THREE.Object3D): void {
  const m = (o as THREE.Mesh).material;
  if (!m) return;
  if (Array.isArray(m)) for (let i = 0; i < m.length; i++) shadeMaterial(m[i]);
  else shadeMaterial(m);
}

/**
 * Gives every token-coloured material under `root` its shade for `theme`; returns how many
 * materials changed (0 on a frame where nothing new appeared and the theme stayed).
 */
export function applyThemeShades(root: THREE.Object3D, theme: ThemeName): number {
  current = theme;
  changed = 0;
  root.traverse(visit);
  return changed;
}
