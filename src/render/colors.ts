/**
 * Colour tokens shared by CSS, KaTeX and three.js: one home, so that the i, j, k of a formula are the
 * i, j, k of the 3D view. One meaning per colour across all scenes: every token below has a colour
 * of its own, and every colour is used with a second cue (a label, a dash, a shape).
 *
 * Okabe–Ito's seven hues (safe for the common colour-vision deficiencies; they survive a washed-out
 * projector) name the axes, q and −q, and SLERP / NLERP; the planes take Paul Tol's muted set (made
 * for the same readers), the body and its images neutrals; the other roles (Euler, p, pq, x × y, the
 * lock, a translation, a circle, float64 and float32) hues chosen to keep every two tokens apart
 * (CIEDE2000, each theme's shade; tests/render/colors-distinct.test.ts). The hues are the lines'
 * colours on the dark and projector backgrounds; `colorFor(token, theme, use)` gives each theme its
 * shade: lines at least 3:1 against the view's background, text (labels, coloured formula letters)
 * 4.5:1 (the unit test computes every ratio). The CSS variables `--c-<token>` follow the theme.
 */

/** The tokens: what each colour means, everywhere. */
export const COLORS = {
  /** The x axis and the unit i (and whatever turns about x: the gimbal's x ring). */
  i: '#D55E00', // Okabe–Ito vermillion
  /** The y axis and the unit j. */
  j: '#009E73', // Okabe–Ito bluish green
  /** The z axis and the unit k. */
  k: '#0072B2', // Okabe–Ito blue
  /** The quaternion q (its point on S³, its arrow, q_s and q_f). */
  q: '#E69F00', // Okabe–Ito orange
  /** Its antipode −q (−q_f). */
  minusQ: '#CC79A7', // Okabe–Ito reddish purple
  /** The SLERP path and body. */
  slerp: '#56B4E9', // Okabe–Ito sky blue
  /** The NLERP path and body. */
  nlerp: '#F0E442', // Okabe–Ito yellow
  /** Euler angles: their interpolation (path and body) and the gimbal's ghost of the other order. */
  euler: '#D14747',
  /** The quaternion p (algebra), its vector part x, and that vector turned, q x q⁻¹. */
  p: '#71A112',
  /** The product pq (and qp, drawn thinner beside it). */
  pq: '#994455',
  /** The cross product x × y (and the right-hand rule's arc about it). */
  cross: '#D147D1',
  /** The gimbal lock: the aligned axes and the lost axis. */
  lock: '#C51B7D',
  /** A translation vector v (reflections in parallel planes, the screw's slide). */
  translation: '#A112A1',
  /** A circle and its image under the stereographic projection. */
  circle: '#117733',
  /** Arithmetic in float64 (the precision chart's reference) and in float32 (its rounded runs). */
  float64: '#4747D1',
  float32: '#79D2D2',
  /** The reflection planes 1–4 and their normals n₁…n₄. */
  plane1: '#CC6677', // Tol muted rose
  plane2: '#88CCEE', // Tol muted cyan
  plane3: '#7B6FD0', // Tol muted indigo, lightened to 3:1 on black
  plane4: '#DDCC77', // Tol muted sand
  /** The body (the chiral F, the aircraft). */
  body: '#8A8F98',
  /** The body's nose and marks: a darker neutral, no hue of its own. */
  bodyAccent: '#4F555E',
  /** A mirror image of the body (det −1): a dark slate beside the body's grey (light on dark themes). */
  mirrored: '#4A5160',
  /** A rotation axis u (drawn dashed): the ink of the page (white on dark themes). */
  axis: '#1B1B1B',
} as const;

export type ColorToken = keyof typeof COLORS;

/** Colours of materials that carry no meaning (machined parts, glass): one home, like the tokens. */
export const MATERIAL_COLORS = {
  metal: '#6b6f76',
  darkMetal: '#4a4d52',
  glass: '#1d3557',
  /** Dirac's belt: its front face in two bands (the twist is easy to count) and its back face. */
  beltFront: '#e4e0d6',
  beltBand: '#9b958a',
  beltBack: '#6b4f3a',
} as const;

/** The colours of the view's lights (render/lights.ts): white, over a dark grey ground. */
export const LIGHT_COLORS = { sky: '#ffffff', ground: '#444444', sun: '#ffffff', fill: '#ffffff' } as const;

export type ThemeName = 'light' | 'dark' | 'projector';

/** Per-theme colours of the view itself (background, grid, text). */
export const THEME_VIEW = {
  light: { background: '#f7f7f5', grid: '#c9c9c4', text: '#1b1b1b', lineWidthPx: 2 },
  dark: { background: '#15171b', grid: '#4a4d55', text: '#eeeeee', lineWidthPx: 2 },
  // Projector: high contrast, thick lines, readable from the back row; the grid reaches 3:1 too.
  projector: { background: '#000000', grid: '#6e6e6e', text: '#ffffff', lineWidthPx: 5 },
} as const;

/** The contrast each use needs against the view's background (WCAG: graphics 3:1, text 4.5:1). */
export const CONTRAST = { line: 3, text: 4.5 } as const;

const channel = (c: number): number => {
  const s = c / 255;
  return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
};
function rgb(hex: string): [number, number, number] {
  const n = parseInt(hex.slice(1), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}
/** WCAG relative luminance of `#rrggbb`. */
export function luminance(hex: string): number {
  const [r, g, b] = rgb(hex);
  return 0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b);
}
/** WCAG contrast ratio of two `#rrggbb` colours (1 … 21). */
export function contrastRatio(a: string, b: string): number {
  const x = luminance(a);
  const y = luminance(b);
  return (Math.max(x, y) + 0.05) / (Math.min(x, y) + 0.05);
}
const hex2 = (v: number): string =>
  Math.round(Math.max(0, Math.min(255, v)))
    .toString(16)
    .padStart(2, '0');

/**
 * The colour itself when it reaches `ratio` against `background`, else the nearest shade that does:
 * mixed towards black on a light background, towards white on a dark one (same hue family).
 */
export function shadeFor(color: string, background: string, ratio: number): string {
  if (contrastRatio(color, background) >= ratio) return color.toLowerCase();
  const towards = luminance(background) > 0.18 ? 0 : 255;
  const [r, g, b] = rgb(color);
  for (let t = 0.02; t <= 1.0001; t += 0.02) {
    const c = `#${hex2(r + (towards - r) * t)}${hex2(g + (towards - g) * t)}${hex2(b + (towards - b) * t)}`;
    if (contrastRatio(c, background) >= ratio) return c;
  }
  return towards === 0 ? '#000000' : '#ffffff';
}

/** Neutrals that turn over on a dark background (dark ink becomes light ink, not a grey). */
const ON_DARK: Partial<Record<ColorToken, string>> = {
  mirrored: '#C9CED8',
  axis: '#F2F2F2',
  bodyAccent: '#2E3238',
};

type Shades = Record<ThemeName, Record<'line' | 'text', Record<ColorToken, string>>>;
const SHADES: Shades = (() => {
  const out = {} as Shades;
  for (const theme of ['light', 'dark', 'projector'] as const) {
    out[theme] = { line: {} as Record<ColorToken, string>, text: {} as Record<ColorToken, string> };
    for (const use of ['line', 'text'] as const)
      for (const [token, value] of Object.entries(COLORS) as [ColorToken, string][])
        out[theme][use][token] = shadeFor(
          (theme !== 'light' && ON_DARK[token]) || value,
          THEME_VIEW[theme].background,
          CONTRAST[use],
        );
  }
  return out;
})();

/** A token's colour in a theme: `line` (3:1 against the view, for three.js) or `text` (4.5:1). */
export function colorFor(token: ColorToken, theme: ThemeName, use: 'line' | 'text' = 'line'): string {
  return SHADES[theme][use][token];
}

const VAR_TEXT = new Map<string, string>();
const VAR_LINE = new Map<string, string>();
for (const t of Object.keys(COLORS) as ColorToken[]) {
  VAR_TEXT.set(COLORS[t], `var(--c-${t})`);
  VAR_LINE.set(COLORS[t], `var(--c-${t}-line)`);
}
/**
 * A token's value as its CSS variable (`var(--c-<token>)` for text, `var(--c-<token>-line)` for a
 * line or a mark), so an element styled with it follows the theme; any other colour as it is. No
 * allocation (the strings are made once).
 */
export function cssColor(color: string, use: 'text' | 'line' = 'text'): string {
  return (use === 'text' ? VAR_TEXT : VAR_LINE).get(color) ?? color;
}

/** Any colour (a token's value, or a neutral) made readable as text in a theme. */
export function textColor(color: string, theme: ThemeName): string {
  return /^#[0-9a-f]{6}$/i.test(color) ? shadeFor(color, THEME_VIEW[theme].background, CONTRAST.text) : color;
}

function themeOf(el: HTMLElement): ThemeName {
  const t = el.dataset.theme;
  return t === 'dark' || t === 'projector' ? t : 'light';
}

/**
 * Writes the tokens as CSS custom properties on an element, in the shade its theme
 * (`data-theme`) needs for text: `--c-i`, `--c-plane1`, ... (and `--c-<token>-line` for lines), and
 * keeps them so when the theme changes; coloured letters of KaTeX formulas follow them too.
 */
export function applyColorVariables(el: HTMLElement): void {
  // KaTeX writes a token's \textcolor as an inline `color:<value>` (tex.ts `colored`, its value as
  // is): these rules give it the token's text shade for the theme, as every other text has.
  const doc = el.ownerDocument;
  if (!doc.getElementById('qlab-tex-colors')) {
    const style = doc.createElement('style');
    style.id = 'qlab-tex-colors';
    style.textContent = (Object.keys(COLORS) as ColorToken[])
      .map((t) => `.katex [style*="color:${COLORS[t]}"]{color:var(--c-${t})!important}`)
      .join('');
    doc.head.append(style);
  }
  let last: ThemeName | null = null;
  const write = (): void => {
    const theme = themeOf(el);
    if (theme === last) return;
    last = theme;
    for (const token of Object.keys(COLORS) as ColorToken[]) {
      el.style.setProperty(`--c-${token}`, colorFor(token, theme, 'text'));
      el.style.setProperty(`--c-${token}-line`, colorFor(token, theme, 'line'));
    }
  };
  write();
  if (typeof MutationObserver !== 'undefined')
    new MutationObserver(write).observe(el, { attributes: true, attributeFilter: ['data-theme'] });
}
