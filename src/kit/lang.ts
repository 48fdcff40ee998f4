/** The interface's two languages and the strings that come in both. */
export type Lang = 'en' | 'es';

/** A string in both interface languages. */
export interface Text {
  readonly en: string;
  readonly es: string;
}

/**
 * A catalogue table: a `Text` for each key. The en/es catalogues are JSON data files beside the
 * module that uses them (`strings.json`, `i18n.json`...); that module types each table with this,
 * e.g. `export const SAY: Texts<keyof typeof strings.SAY> = strings.SAY`.
 */
export type Texts<K extends string = string> = { readonly [P in K]: Text };

/** Picks the string for a language. */
export function tr(text: Text, lang: Lang): string {
  return text[lang];
}
