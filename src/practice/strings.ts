/**
 * The practice core's sentences, en and es (strings.json: the translators' file). Exercises keep
 * their own statements, hints and feedback beside their definitions.
 */
import type { Lang, Text, Texts } from '../kit/types';
import { fill } from '../kit/format';
import strings from './strings.json';

export const PARSE: Texts<keyof typeof strings.PARSE> = strings.PARSE;
export const TOLERANCE: Texts<keyof typeof strings.TOLERANCE> = strings.TOLERANCE;
export const MISTAKE: Texts<keyof typeof strings.MISTAKE> = strings.MISTAKE;
export const VERDICT: Texts<keyof typeof strings.VERDICT> = strings.VERDICT;

/** A catalogue entry in `lang`, its `{slot}`s filled. */
export function say(text: Text, lang: Lang, slots: Readonly<Record<string, string | number>> = {}): string {
  return fill(text[lang], slots);
}
