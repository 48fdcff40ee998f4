/**
 * The scene's own interface strings, in both languages (plain text: they reach the page through
 * `textContent` or CSS2D labels, never as HTML). The text itself is in strings.json (the
 * translators' file); this module gives each table its type. Each table is named by the part that
 * reads it.
 */
import { fill } from '../../kit/format';
import type { Lang, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

/**
 * The view's labels. The body's label reads "{body}: R_q = R_−q", the subscripts set as subscripts
 * by the label layer.
 */
export const VIEW: Texts<keyof typeof strings.VIEW> = strings.VIEW;

export type ViewKey = keyof typeof VIEW;

/** The panel's words and sentences (and the scene's announcements). */
export const PANEL: Texts<keyof typeof strings.PANEL> = strings.PANEL;

export type PanelKey = keyof typeof PANEL;

/** A panel string in `lang`, its `{slots}` filled. */
export function ptext(key: PanelKey, lang: Lang, slots?: Readonly<Record<string, string>>): string {
  return fill(PANEL[key][lang], slots);
}

/** The screen-reader sentences (describe.ts). */
export const DESCRIBE: Texts<keyof typeof strings.DESCRIBE> = strings.DESCRIBE;

/** The derivation's titles, notes and errata (plain text; `{slot}` templates filled by derivation.ts). */
export const DERIVATION: Texts<keyof typeof strings.DERIVATION> = strings.DERIVATION;
