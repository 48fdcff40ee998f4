/**
 * Every sentence of the scene but its parameter labels (params.ts): derivation titles, notes and
 * errata, the readout, the panel and the view's labels, in English and Spanish. The text itself is
 * in strings.json (the translators' file; `STR` holds, in this order, the derivation for one plane,
 * for the composite, for the proof of Theorem 2.1 and for three and four planes, then the readout,
 * the panel and the view's labels); this module gives each table its type. `{slot}`s are filled
 * with `fill` (plain text); TeX never comes from here.
 */
import { fill } from '../../kit/format';
import type { Text, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** A `Text` with the same slots filled in both languages. */
export function fillText(t: Text, slots: Readonly<Record<string, string | number>>): Text {
  return { en: fill(t.en, slots), es: fill(t.es, slots) };
}

/** The double-cover scene's step that states Theorem 2.1 (the proof at step 6 links to it). */
export const THEOREM_STATEMENT_STEP = 1;

/** The names of the kinds of isometry, by the classifier's name. */
export const TYPE_NAMES: Readonly<Record<string, Text>> = strings.TYPE_NAMES;

export const STR: Texts<keyof typeof strings.STR> = strings.STR;

export type StringKey = keyof typeof STR;
