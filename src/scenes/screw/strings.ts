/**
 * The `screw` scene's sentences, English and Spanish: the derivation's titles and notes and the words
 * inside its formulas, the spoken summary, the panel and the view's labels. The text itself is in
 * strings.json (the translators' file); this module gives each table its type. `{slot}` templates
 * are filled with `fill` (src/kit/format.ts); TeX never comes from here (only words inside
 * `\text{…}`, through `textTex`). Naming, the same everywhere: σ_A, σ_B the poses, σ₁ = σ_A and
 * σ₂ = σ_B in the products, Δ = σ_B σ̄_A the motion from A to B.
 */
import { fill } from '../../kit/format';
import type { Text, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/** The derivation's titles and notes (plain text, `{slot}` templates). */
export const DERIVATION: Texts<keyof typeof strings.DERIVATION> = strings.DERIVATION;

/** Words inside the derivation's formulas. */
export const DERIVATION_TEX: Texts<keyof typeof strings.DERIVATION_TEX> = strings.DERIVATION_TEX;

/** The spoken summary (`describe`). */
export const DESCRIBE: Texts<keyof typeof strings.DESCRIBE> = strings.DESCRIBE;

/** The panel's words; `how` is a list of paragraphs. */
export const PANEL = strings.PANEL satisfies Readonly<Record<string, Text | readonly Text[]>>;

/** The view's labels (real subscripts: `σ_A`). */
export const VIEW: Texts<keyof typeof strings.VIEW> = strings.VIEW;

/** A `Text` with the same slots filled in both languages. */
export function filled(t: Text, slots: Readonly<Record<string, string | number>>): Text {
  return { en: fill(t.en, slots), es: fill(t.es, slots) };
}
