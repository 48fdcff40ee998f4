/**
 * Every sentence of the scene but its parameter labels (params.ts), in English and Spanish, by the
 * part that reads it: the derivation's titles, notes and errata (`DERIVATION`), the readout and the
 * screen-reader sentence (`DESCRIBE`, with the kinds of isometry `DESCRIBE_TYPES`), the panel
 * (`PANEL`, and the errors of its form `PANEL_ERRORS`) and the view's labels (`VIEW`). The text
 * itself is in strings.json (the translators' file); this module gives each table its type.
 * `{slot}`s are filled with `fill` (plain text); TeX never comes from here.
 */
import { fill } from '../../kit/format';
import type { Text, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** A `Text` with the same slots filled in both languages. */
export function fillText(t: Text, slots: Readonly<Record<string, string | number>>): Text {
  return { en: fill(t.en, slots), es: fill(t.es, slots) };
}

/** Two texts one after the other, in both languages. */
export function joinText(a: Text, b: Text): Text {
  return { en: a.en + b.en, es: a.es + b.es };
}

/** The double-cover scene's step that states Theorem 2.1 (the proof at step 6 links to it). */
export const THEOREM_STATEMENT_STEP = 1;

export const DERIVATION: Texts<keyof typeof strings.DERIVATION> = strings.DERIVATION;

export const DESCRIBE: Texts<keyof typeof strings.DESCRIBE> = strings.DESCRIBE;

/** The names of the kinds of isometry, by the classifier's name. */
export const DESCRIBE_TYPES: Readonly<Record<string, Text>> = strings.DESCRIBE_TYPES;

export const PANEL: Texts<keyof typeof strings.PANEL> = strings.PANEL;

/** What the form "a rigid motion into four planes" says when its numbers will not do. */
export const PANEL_ERRORS: Texts<keyof typeof strings.PANEL_ERRORS> = strings.PANEL_ERRORS;

export const VIEW: Texts<keyof typeof strings.VIEW> = strings.VIEW;

export type PanelKey = keyof typeof PANEL;
