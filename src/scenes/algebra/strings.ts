/**
 * Every sentence of the algebra scene, in English and Spanish: the derivation's titles, notes and
 * errata, the panel, the view's labels and the screen-reader sentences. The text itself is in
 * strings.json (the translators' file); this module gives each table its type. `{name}` slots are
 * filled with plain-text numbers by `fill` (src/kit/format.ts). Naming, the same in every step:
 * p = (p₀, x), q = (q₀, y); where the lecture writes q in components, q = (a₀, (a₁, a₂, a₃)).
 */
import type { Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** Titles, notes and errata of the derivation, by step. */
export const D: Texts<keyof typeof strings.D> = strings.D;

/** Words inside TeX (\text{...}), per language. */
export const TEX_WORDS: Texts<keyof typeof strings.TEX_WORDS> = strings.TEX_WORDS;

/** The panel. */
export const PANEL: Texts<keyof typeof strings.PANEL> = strings.PANEL;

/** The screen-reader sentences and the panel's readout. */
export const SAY: Texts<keyof typeof strings.SAY> = strings.SAY;

/** The view's labels (plain text, real subscripts). */
export const LABELS: Texts<keyof typeof strings.LABELS> = strings.LABELS;
