/**
 * The shell's interface strings in both languages. Scenes carry their own strings (`Text`); this file
 * holds only the chrome's. The text itself is in i18n.json (the translators' file). Every entry has
 * both languages (a unit test checks it); strings are plain text and reach the page through
 * `textContent`, never as HTML.
 */
import { fill } from '../kit/format';
import strings from './i18n.json' with { type: 'json' };
import type { Lang, Texts } from '../kit/types';

/** The chrome's words and sentences. */
export const UI: Texts<keyof typeof strings.UI> = strings.UI;

export type UiKey = keyof typeof UI;

/** A UI string with `{name}` slots filled in (values are plain text). */
export function t(key: UiKey, lang: Lang, vars?: Readonly<Record<string, string | number>>): string {
  return fill(UI[key][lang], vars);
}

/** The language the browser prefers, among ours: Spanish for any `es-*`, English otherwise. */
export function browserLang(languages: readonly string[] | undefined): Lang {
  for (const l of languages ?? []) {
    const base = l.toLowerCase().split('-')[0];
    if (base === 'es') return 'es';
    if (base === 'en') return 'en';
  }
  return 'en';
}

/** Elements whose text (or one attribute) is a UI string, written again when the language changes. */
export interface TextBinder {
  /** Binds `el`'s text, or its `attr`, to `key`; returns `el`. */
  <E extends HTMLElement>(el: E, key: UiKey, attr?: string): E;
  /** Writes every bound string in `lang` (a text only where it differs). */
  render(lang: Lang): void;
}

export function createTextBinder(): TextBinder {
  const nodes: { el: HTMLElement; key: UiKey; attr?: string }[] = [];
  const bind = (<E extends HTMLElement>(el: E, key: UiKey, attr?: string): E => {
    nodes.push({ el, key, attr });
    return el;
  }) as TextBinder;
  bind.render = (lang) => {
    for (const { el, key, attr } of nodes) {
      const s = t(key, lang);
      if (attr) el.setAttribute(attr, s);
      else if (el.textContent !== s) el.textContent = s;
    }
  };
  return bind;
}
