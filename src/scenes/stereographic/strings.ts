/**
 * The scene's sentences and labels, in both languages (plain text: they reach the page through
 * `textContent` or CSS2D labels, never as HTML). The text itself is in strings.json (the
 * translators' file); this module gives each table its type. Slots are filled with `fill` from
 * src/kit/format.
 */
import type { Lang, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** Labels in the 3D view. */
export const VIEW: Texts<keyof typeof strings.VIEW> = strings.VIEW;

/** The panel's words. */
export const PANEL: Texts<keyof typeof strings.PANEL> = strings.PANEL;

export type PanelKey = keyof typeof PANEL;

export function panelText(key: PanelKey, lang: Lang): string {
  return PANEL[key][lang];
}

/** The screen-reader sentences, by step. */
export const SAY: Texts<keyof typeof strings.SAY> = strings.SAY;

/** The derivation's titles, notes and errata (plain text). */
export const DERIV: Texts<keyof typeof strings.DERIV> = strings.DERIV;
