/**
 * Colour tokens shared by CSS, KaTeX and three.js: one home, so that the i, j, k of a formula are the
 * i, j, k of the 3D view. Okabe–Ito palette (safe for the common colour-vision deficiencies, and it
 * survives a washed-out projector); each token is used with a second cue (label, dash, shape).
 */
export const OKABE_ITO = {
  orange: '#E69F00',
  skyBlue: '#56B4E9',
  bluishGreen: '#009E73',
  yellow: '#F0E442',
  blue: '#0072B2',
  vermillion: '#D55E00',
  reddishPurple: '#CC79A7',
  black: '#000000',
} as const;

/** Semantic colours. `i`, `j`, `k` are the x, y, z axes (the pure units). */
export const COLORS = {
  i: OKABE_ITO.vermillion,
  j: OKABE_ITO.bluishGreen,
  k: OKABE_ITO.blue,
  plane1: OKABE_ITO.orange,
  plane2: OKABE_ITO.skyBlue,
  plane3: OKABE_ITO.reddishPurple,
  plane4: OKABE_ITO.yellow,
  q: OKABE_ITO.orange,
  minusQ: OKABE_ITO.reddishPurple,
  body: '#8a8f98',
  bodyAccent: OKABE_ITO.orange,
  mirrored: OKABE_ITO.reddishPurple,
  axis: OKABE_ITO.reddishPurple,
  slerp: OKABE_ITO.orange,
  nlerp: OKABE_ITO.skyBlue,
  euler: OKABE_ITO.vermillion,
} as const;

export type ColorToken = keyof typeof COLORS;

export type ThemeName = 'light' | 'dark' | 'projector';

/** Per-theme colours of the view itself (background, grid, text). */
export const THEME_VIEW = {
  light: { background: '#f7f7f5', grid: '#c9c9c4', text: '#1b1b1b', lineWidthPx: 2 },
  dark: { background: '#15171b', grid: '#3a3d44', text: '#eeeeee', lineWidthPx: 2 },
  // Projector: high contrast, thick lines, readable from the back row.
  projector: { background: '#000000', grid: '#5a5a5a', text: '#ffffff', lineWidthPx: 5 },
} as const;

/** Writes the tokens as CSS custom properties (`--c-i`, `--c-plane1`, ...) on an element. */
export function applyColorVariables(el: HTMLElement): void {
  for (const [name, value] of Object.entries(COLORS)) el.style.setProperty(`--c-${name}`, value);
}

/** Colours of materials that carry no meaning (machined parts, glass): one home, like the tokens. */
export const MATERIAL_COLORS = {
  metal: '#6b6f76',
  darkMetal: '#4a4d52',
  glass: '#1d3557',
  /** A highlight (aligned gimbal axes): the palette's yellow, with a thicker solid line as second cue. */
  highlight: OKABE_ITO.yellow,
} as const;
