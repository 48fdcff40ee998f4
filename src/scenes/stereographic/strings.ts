/**
 * The scene's sentences and labels, in both languages (plain text: they reach the page through
 * `textContent` or CSS2D labels, never as HTML). The text itself is in strings.json (the
 * translators' file); this module gives each table its type. Each table is named by the part that
 * reads it. Slots are filled with `fill` from src/kit/format.
 */
import type { Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** Labels in the 3D view. */
export const VIEW: Texts<keyof typeof strings.VIEW> = strings.VIEW;

/** The panel's words. */
export const PANEL: Texts<keyof typeof strings.PANEL> = strings.PANEL;

export type PanelKey = keyof typeof PANEL;

/** The screen-reader sentences, by step. */
export const DESCRIBE: Texts<keyof typeof strings.DESCRIBE> = strings.DESCRIBE;

/** The derivation's titles, notes and errata (plain text). */
export const DERIVATION: Texts<keyof typeof strings.DERIVATION> = strings.DERIVATION;

/** Words set inside the derivation's formulas (`textTex`). */
export const DERIVATION_TEX: Texts<keyof typeof strings.DERIVATION_TEX> = strings.DERIVATION_TEX;
