/**
 * Every sentence of the gimbal scene that is not a parameter label or a step title (those are in
 * params.ts): the derivation's titles and notes, the description, the panel, the plot and the view's
 * labels, in English and Spanish. The text itself is in strings.json (the translators' file); this
 * module gives each table its type. `{slot}`s are filled with `fill` (src/kit/format.ts).
 */
import type { Text, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** Names of the three rings, outer to inner. */
export const RING_NAMES: readonly Text[] = strings.RING_NAMES;

export const AXES_KIND: Texts<keyof typeof strings.AXES_KIND> = strings.AXES_KIND;

/** The derivation's titles, notes and errata. */
export const DERIVATION: Texts<keyof typeof strings.DERIVATION> = strings.DERIVATION;

/** The screen-reader sentence. */
export const DESCRIBE: Texts<keyof typeof strings.DESCRIBE> = strings.DESCRIBE;

/** The panel. */
export const PANEL: Texts<keyof typeof strings.PANEL> = strings.PANEL;

/** The paragraphs of the "What libraries return at the lock" note. */
export const LIBS: readonly Text[] = strings.LIBS;

/** The paragraphs of the "How this is computed" note (for readers: no file or function names). */
export const HOW: readonly Text[] = strings.HOW;

/** The paragraphs of the Apollo note. */
export const APOLLO: readonly Text[] = strings.APOLLO;

/** The rate plot. */
export const PLOT: Texts<keyof typeof strings.PLOT> = strings.PLOT;

/** The view's labels. */
export const LABELS: Texts<keyof typeof strings.LABELS> = strings.LABELS;
