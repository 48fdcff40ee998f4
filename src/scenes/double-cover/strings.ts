/**
 * The scene's own interface strings, in both languages (plain text: they reach the page through
 * `textContent` or CSS2D labels, never as HTML). The text itself is in strings.json (the
 * translators' file); this module gives each table its type.
 */
import { fill } from '../../kit/format';
import type { Lang, Texts } from '../../kit/types';
import strings from './strings.json' with { type: 'json' };

type ViewKey = keyof typeof strings.VIEW;

/**
 * The view's labels in one language. The body's label reads "{body}: R_q = R_−q", the subscripts
 * set as subscripts.
 */
export type ViewText = Readonly<Record<ViewKey, string>>;

const VIEW: Texts<ViewKey> = strings.VIEW;

function viewIn(lang: Lang): ViewText {
  const out = {} as Record<ViewKey, string>;
  for (const key of Object.keys(VIEW) as ViewKey[]) out[key] = VIEW[key][lang];
  return out;
}

/** The view's labels, by language (built once from the table of `Text`s). */
export const VIEW_TEXT: Readonly<Record<Lang, ViewText>> = { en: viewIn('en'), es: viewIn('es') };

/** The panel's words and sentences. */
export const PANEL_TEXT: Texts<keyof typeof strings.PANEL_TEXT> = strings.PANEL_TEXT;

export type PanelKey = keyof typeof PANEL_TEXT;

/** A panel string in `lang`, its `{slots}` filled. */
export function ptext(key: PanelKey, lang: Lang, slots?: Readonly<Record<string, string>>): string {
  return fill(PANEL_TEXT[key][lang], slots);
}

/** The screen-reader sentences (describe.ts). */
export const SAY: Texts<keyof typeof strings.SAY> = strings.SAY;

/** The derivation's titles, notes and errata (plain text; `{slot}` templates filled by derivation.ts). */
export const DERIV: Texts<keyof typeof strings.DERIV> = strings.DERIV;
