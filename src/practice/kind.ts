/**
 * An answer kind, defined once (house style: a registry for every open-ended kind, as KaTeX's
 * `defineFunction`): how a typed answer of that kind is read (`parse`, never throwing: a value or a
 * message that says what does not parse, in the reader's language), written back (`format`: plain
 * text a student could type), typeset for the live preview (`tex`: from the parsed numbers only, so
 * no user text ever reaches TeX), compared (`equal`, with the spec's tolerance and match rule), and
 * the sentence the statement carries about the tolerance and the accepted forms (`tolerance`).
 * kinds.ts lists them; the code that needs one asks `answerKind(spec.kind)`.
 */
import type { ExprError } from './expr';
import { PARSE, say } from './strings';
import type { KindName, Lang, Parsed, SpecOf, ValueOf } from './types';

export interface AnswerKind<K extends KindName> {
  readonly name: K;
  parse(text: string, lang: Lang, spec: SpecOf<K>): Parsed<ValueOf<K>>;
  format(value: ValueOf<K>, spec: SpecOf<K>): string;
  tex(value: ValueOf<K>, spec: SpecOf<K>, lang: Lang): string;
  equal(a: ValueOf<K>, b: ValueOf<K>, spec: SpecOf<K>): boolean;
  tolerance(spec: SpecOf<K>, lang: Lang): string;
}

/** Registers nothing by itself: returns the definition, typed (kinds.ts collects them). */
export function defineAnswerKind<K extends KindName>(def: AnswerKind<K>): AnswerKind<K> {
  return def;
}

/** The reader's message for an expression error. */
export function exprMessage(error: ExprError, lang: Lang, want?: number): string {
  const at = error.at ?? 0;
  const token = error.token ?? '';
  switch (error.code) {
    case 'end':
      return say(PARSE['unexpected-end'], lang);
    case 'count':
    case 'decimal-comma':
      return say(PARSE[error.code], lang, { found: token, want: want ?? '' });
    default:
      return say(PARSE[error.code], lang, { at, token });
  }
}

/** A failed parse with the catalogue's message. */
export function refuse<V>(message: string): Parsed<V> {
  return { ok: false, message };
}

/** The largest |a_i − b_i|. */
export function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/** A tolerance as the statement prints it: `0.005`. */
export function tolText(tol: number): string {
  return String(Number(tol.toPrecision(3)));
}
