/**
 * The colour tokens (src/render/colors.ts), the label layer's second cue: one meaning per colour
 * (no two tokens share a value), and every token readable in every theme: lines at least 3:1
 * against the view's background, text (labels, coloured letters of a formula) 4.5:1; the projector
 * theme's own text and grid too. Contrast ratios as WCAG 2 defines them.
 */
import { describe, expect, it } from 'vitest';
import { COLOR_LEGEND } from '../../src/app/dialogs';
import {
  COLORS,
  colorFor,
  contrastRatio,
  shadeFor,
  textColor,
  THEME_VIEW,
  type ColorToken,
  type ThemeName,
} from '../../src/render/colors';

const THEMES: ThemeName[] = ['light', 'dark', 'projector'];
const TOKENS = Object.keys(COLORS) as ColorToken[];

describe('contrastRatio', () => {
  it('matches WCAG’s reference values', () => {
    expect(contrastRatio('#000000', '#ffffff')).toBeCloseTo(21, 5);
    expect(contrastRatio('#ffffff', '#ffffff')).toBeCloseTo(1, 5);
    expect(contrastRatio('#777777', '#ffffff')).toBeCloseTo(4.48, 2);
    expect(contrastRatio('#0072B2', '#000000')).toBeCloseTo(4.05, 2);
  });
});

describe('colour tokens', () => {
  it('one meaning per colour: no two tokens share a value, and every token is in the legend', () => {
    const values = TOKENS.map((t) => COLORS[t].toLowerCase());
    expect(new Set(values).size).toBe(values.length);
    for (const theme of THEMES) {
      const lines = TOKENS.map((t) => colorFor(t, theme, 'line'));
      expect(new Set(lines).size, theme).toBe(lines.length);
    }
    expect(Object.keys(COLOR_LEGEND).sort()).toEqual(TOKENS.filter((t) => t !== 'bodyAccent').sort());
    for (const [token, text] of Object.entries(COLOR_LEGEND)) {
      expect(text.en.trim().length, token).toBeGreaterThan(0);
      expect(text.es.trim().length, token).toBeGreaterThan(0);
    }
  });

  for (const theme of THEMES) {
    it(`${theme}: every line 3:1 and every text 4.5:1 against the view's background`, () => {
      const bg = THEME_VIEW[theme].background;
      for (const t of TOKENS) {
        expect(contrastRatio(colorFor(t, theme, 'line'), bg), `${t} line`).toBeGreaterThanOrEqual(3);
        expect(contrastRatio(colorFor(t, theme, 'text'), bg), `${t} text`).toBeGreaterThanOrEqual(4.5);
      }
      expect(contrastRatio(THEME_VIEW[theme].text, bg)).toBeGreaterThanOrEqual(4.5);
    });
  }

  it('the projector keeps the hues themselves (all reach 3:1 on black) and a 3:1 grid', () => {
    const bg = THEME_VIEW.projector.background;
    for (const t of TOKENS.filter((x) => !['mirrored', 'axis', 'bodyAccent'].includes(x)))
      expect(colorFor(t, 'projector', 'line'), t).toBe(COLORS[t].toLowerCase());
    expect(contrastRatio(THEME_VIEW.projector.grid, bg)).toBeGreaterThanOrEqual(3);
  });

  it('shadeFor keeps a colour that already contrasts, and darkens or lightens one that does not', () => {
    expect(shadeFor('#0072B2', '#ffffff', 4.5)).toBe('#0072b2');
    const dark = shadeFor('#F0E442', '#f7f7f5', 4.5);
    expect(contrastRatio(dark, '#f7f7f5')).toBeGreaterThanOrEqual(4.5);
    const light = shadeFor('#332288', '#000000', 3);
    expect(contrastRatio(light, '#000000')).toBeGreaterThanOrEqual(3);
    expect(textColor('#F0E442', 'light')).toBe(dark);
    expect(textColor('currentColor', 'light')).toBe('currentColor');
  });
});
