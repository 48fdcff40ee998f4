/**
 * The `slerp` scene's sentences, English and Spanish, in one table per part that reads them: the
 * panel, the view's labels, the derivation's titles and notes, and the spoken summary. The text
 * itself is in strings.json (the translators' file); this module gives each table its type. `{slot}`
 * templates are filled with `fill` (src/kit/format.ts). In the scene's own DOM, `q_s`, `q_f` and
 * `q_t` are written with real subscripts (`richParts`); text the shell shows as plain text
 * (derivation notes, step titles, control labels) names the ends in words instead.
 */
import type { Text, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/**
 * The panel's words: the transport, the figures' captions and axes, the axis–angle form and the
 * "how" paragraphs (one `Text` each, the paragraphs a list).
 */
export const PANEL = strings.PANEL satisfies Readonly<Record<string, Text | readonly Text[]>>;

/**
 * The view's words: the three methods' names on the bodies (the speed chart's legend in the panel
 * uses the same names, as the key to the view's colours).
 */
export const VIEW = strings.VIEW satisfies Readonly<Record<string, Texts>>;

/** The derivation's titles and notes (plain text, `{slot}` templates). */
export const DERIVATION: Texts<keyof typeof strings.DERIVATION> = strings.DERIVATION;

/** The spoken summary (`describe`). */
export const DESCRIBE: Texts<keyof typeof strings.DESCRIBE> = strings.DESCRIBE;

/** A piece of text: plain, or a letter set as a subscript. */
export type RichPart = string | { readonly sub: string };

/** Splits `q_s`, `q_f`, `q_t` (and any x_y of one letter) into text and subscripts, for the scene's DOM. */
export function richParts(text: string): RichPart[] {
  const out: RichPart[] = [];
  const re = /([A-Za-zα-ω])_([A-Za-z0-9])/g;
  let last = 0;
  for (let m = re.exec(text); m; m = re.exec(text)) {
    out.push(text.slice(last, m.index) + m[1]);
    out.push({ sub: m[2] });
    last = m.index + m[0].length;
  }
  out.push(text.slice(last));
  return out.filter((p) => p !== '');
}
