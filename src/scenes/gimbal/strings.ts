/**
 * Every sentence of the gimbal scene that is not a parameter label or a step title (those are in
 * params.ts), in English and Spanish, by the part that reads it: the derivation's titles, notes and
 * errata (`DERIVATION`), the screen-reader sentence (`DESCRIBE`), the panel (`PANEL`, with its
 * ring names, rate plot and three notes: `PANEL_RINGS`, `PANEL_PLOT`, `PANEL_LIBS`, `PANEL_HOW`,
 * `PANEL_APOLLO`) and the view's labels (`VIEW`, `VIEW_RINGS`). The text itself is in strings.json
 * (the translators' file); this module gives each table its type. `{slot}`s are filled with `fill`
 * (src/kit/format.ts).
 */
import { fill } from '../../kit/format';
import type { Text, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** A `Text` with the same slots filled in both languages. */
export function fillText(t: Text, slots: Readonly<Record<string, string | number>>): Text {
  return { en: fill(t.en, slots), es: fill(t.es, slots) };
}

/** The derivation's titles, notes and errata. */
export const DERIVATION: Texts<keyof typeof strings.DERIVATION> = strings.DERIVATION;

/** The screen-reader sentence and the readouts' words. */
export const DESCRIBE: Texts<keyof typeof strings.DESCRIBE> = strings.DESCRIBE;

/** The panel. */
export const PANEL: Texts<keyof typeof strings.PANEL> = strings.PANEL;

/** Names of the three rings, outer to inner, in the panel's table and the rate plot's legend. */
export const PANEL_RINGS: readonly Text[] = strings.PANEL_RINGS;

/** The rate plot (its accessible description too). */
export const PANEL_PLOT: Texts<keyof typeof strings.PANEL_PLOT> = strings.PANEL_PLOT;

/** The lecture's names for the rotations about x, y, z (2.1 h), quoted: the print's English words. */
export const PANEL_LECTURE_WORDS: readonly Text[] = strings.PANEL_LECTURE_WORDS;

/**
 * The aerospace names (x forward, z down) of the rotations about x, y, z: roll, pitch, yaw (alabeo,
 * cabeceo, guiñada); the lecture swaps the first and the last (docs/lecture-notes.md W6).
 */
export const PANEL_AEROSPACE_WORDS: readonly Text[] = strings.PANEL_AEROSPACE_WORDS;

/** The paragraphs of the "What libraries return at the lock" note. */
export const PANEL_LIBS: readonly Text[] = strings.PANEL_LIBS;

/** The paragraphs of the "How this is computed" note (for readers: no file or function names). */
export const PANEL_HOW: readonly Text[] = strings.PANEL_HOW;

/** The paragraphs of the Apollo note. */
export const PANEL_APOLLO: readonly Text[] = strings.PANEL_APOLLO;

/** The view's labels. */
export const VIEW: Texts<keyof typeof strings.VIEW> = strings.VIEW;

/** Names of the three rings, outer to inner, in the view's ring labels. */
export const VIEW_RINGS: readonly Text[] = strings.VIEW_RINGS;
