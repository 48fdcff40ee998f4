/**
 * Every sentence of the algebra scene, in English and Spanish, in one table per part that reads it:
 * the derivation's titles, notes and errata, the panel, the view's labels and the screen-reader
 * sentences. The text itself is in strings.json (the translators' file); this module gives each
 * table its type. `{name}` slots are filled with plain-text numbers by `fill` (src/kit/format.ts).
 * Naming, the same in every step: p = (p₀, x), q = (q₀, y); where the lecture writes q in
 * components, q = (a₀, (a₁, a₂, a₃)).
 */
import type { Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** Titles, notes and errata of the derivation, by step. */
export const DERIVATION: Texts<keyof typeof strings.DERIVATION> = strings.DERIVATION;

/** Words inside the derivation's TeX (`textTex`), per language. */
export const DERIVATION_TEX: Texts<keyof typeof strings.DERIVATION_TEX> = strings.DERIVATION_TEX;

/** The panel (the i, j, k table). */
export const PANEL: Texts<keyof typeof strings.PANEL> = strings.PANEL;

/** The screen-reader sentences and the panel's readout (`describe`). */
export const DESCRIBE: Texts<keyof typeof strings.DESCRIBE> = strings.DESCRIBE;

/** The view's labels (plain text, real subscripts). */
export const VIEW: Texts<keyof typeof strings.VIEW> = strings.VIEW;
