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
 *
 * Bodies, the figures' subject, are lit, and a lit face turned from the lights is drawn far darker
 * than its token: on a dark background the F's shaded faces and its nose sank to about 1.1:1. So on
 * a dark theme an opaque body's material also glows (its `emissive`, the colour itself scaled) just
 * enough that a face no light reaches is drawn at BODY_CONTRAST against the background; lit faces
 * are brighter still. On the light theme a body glows not at all: its faces are never lighter than
 * its token's line shade (the lights give a matt face at most 0.94 of its colour, lights.ts), which
 * has 3:1 already. A body is a material of a body token's colour (`BODY_TOKENS`: the body, its
 * accent, its mirror image), or one marked with `markBody` (a body drawn in another token's hue).
 */
import * as THREE from 'three';
import { COLORS, CONTRAST, colorFor, luminance, THEME_VIEW, type ColorToken, type ThemeName } from './colors';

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

/** The tokens whose colour makes a material a body's (see the file's comment). */
export const BODY_TOKENS: readonly ColorToken[] = ['body', 'bodyAccent', 'mirrored'];
const BODY_TOKEN_SET = new Set<ColorToken>(BODY_TOKENS);

/**
 * The contrast a body's darkest face keeps against a dark theme's background: the 3:1 of graphics
 * (CONTRAST.line) and a margin for the 8-bit rounding of the drawn colour.
 */
export const BODY_CONTRAST = CONTRAST.line + 0.1;

/**
 * The least relative luminance (WCAG, of linear RGB) a body's face is drawn at in each theme: what
 * reaches BODY_CONTRAST against a dark background; 0 on a light one.
 */
export const BODY_FLOOR: Readonly<Record<ThemeName, number>> = (() => {
  const out = {} as Record<ThemeName, number>;
  for (const theme of THEMES) {
    const bg = luminance(THEME_VIEW[theme].background);
    out[theme] = bg > 0.18 ? 0 : BODY_CONTRAST * (bg + 0.05) - 0.05;
  }
  return out;
})();

/** Marks `material` as a body's (it glows on dark themes, see the file's comment); returns it. */
export function markBody<M extends THREE.Material>(material: M): M {
  material.userData.body = true;
  return material;
}

/** WCAG relative luminance of a three.js colour (its components are linear RGB). */
function linearLuminance(c: THREE.Color): number {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

/**
 * The glow (emissive colour) of a body of colour `color` in `theme`, into `out`: the colour scaled to
 * the theme's BODY_FLOOR luminance (black on the light theme, or for a colour with no light at all).
 * A face is drawn at least this bright whatever light reaches it.
 */
export function bodyGlow(color: THREE.Color, theme: ThemeName, out: THREE.Color): THREE.Color {
  const l = linearLuminance(color);
  const k = l > 0 ? BODY_FLOOR[theme] / l : 0;
  return out.setRGB(color.r * k, color.g * k, color.b * k, THREE.LinearSRGBColorSpace);
}

let current: ThemeName = 'light';
let changed = 0;
const _glow = new THREE.Color();

type Shaded = THREE.Material & { color?: THREE.Color; emissive?: THREE.Color };

function shadeMaterial(m: THREE.Material): void {
  const c = (m as Shaded).color;
  if (!c || !(c as THREE.Color).isColor) return;
  const token = TOKEN_OF.get(c.getHex());
  let moved = false;
  if (token !== undefined) {
    const want = SHADE[current].get(token)!;
    if (!c.equals(want)) {
      c.copy(want);
      moved = true;
    }
  }
  const e = (m as Shaded).emissive;
  if (e && e.isColor && (m.userData.body === true || (token !== undefined && BODY_TOKEN_SET.has(token)))) {
    // A see-through body (a ghost) is meant to be faint: it does not glow.
    if (m.transparent) _glow.setRGB(0, 0, 0);
    else bodyGlow(c, current, _glow);
    if (!e.equals(_glow)) {
      e.copy(_glow);
      moved = true;
    }
  }
  if (moved) changed++;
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
