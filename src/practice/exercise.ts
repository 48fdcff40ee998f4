/**
 * An exercise, defined once (`defineExercise`, in the shape KaTeX's `defineFunction` gives a TeX
 * command): its id and scene, a generator from a seeded Rng (the same seed, the same numbers), a
 * statement (en/es, KaTeX), an answer spec (kind, match rule, tolerance), a checker, the common wrong
 * answers with their own feedback, a hint and a worked solution (TeX lines). The checker core
 * (`evaluate`) reads a typed answer with the kind, judges it, and names the mistake it recognises.
 *
 * The checker is either the kind's equality with `expected(data)` (which honours the spec: q or −q
 * for a rotation, a real multiple where allowed, angles modulo 360°, the tolerance the statement
 * states), or the exercise's own `check` (a scene state, a set of right answers).
 */
import { answerKind } from './kinds';
import { createRng, type Rng } from './rng';
import { VERDICT, say } from './strings';
import type { CheckResult, KindName, Lang, SceneId, SpecOf, Text, ValueOf } from './types';

/** A statement: the sentence in the reader's language, and the formula (TeX from numbers). */
export interface Statement {
  readonly text: string;
  readonly tex: string;
}

/**
 * A common wrong answer: `wrong(data)` is that answer for this instance (null where the mistake
 * cannot happen in it; the tests feed it back); `detect` recognises it in a response (by default:
 * the kind's equality with `wrong(data)`).
 */
export interface MistakeDef<D, V> {
  readonly key: string;
  readonly wrong: (data: D) => V | null;
  readonly detect?: (data: D, response: V) => boolean;
  readonly feedback: Text;
}
export interface Mistake<D, V> extends MistakeDef<D, V> {
  readonly detect: (data: D, response: V) => boolean;
}

export interface ExerciseDef<D, K extends KindName> {
  /** Unique, `<scene>-<name>`, URL-safe. */
  readonly id: string;
  readonly scene: SceneId;
  readonly title: Text;
  /** A plain, JSON-safe instance (it travels in `derived.exercise.data`). */
  generate(rng: Rng): D;
  statement(data: D, lang: Lang): Statement;
  readonly answer: SpecOf<K>;
  /** The spec for one instance, where it depends on it (the unit an angle is asked in); same kind. */
  answerFor?(data: D): SpecOf<K>;
  /** The right answer (the kind's equality with the spec's rule judges a response against it). */
  expected?(data: D): ValueOf<K>;
  /** A checker of the exercise's own, instead of `expected`. */
  check?(data: D, response: ValueOf<K>): CheckResult;
  /** Right answers for the tests and the solution (defaults to `[expected(data)]`). */
  accepted?(data: D): readonly ValueOf<K>[];
  readonly mistakes: readonly MistakeDef<D, ValueOf<K>>[];
  hint(data: D, lang: Lang): string;
  /** The worked solution, TeX lines (the scene's own derivation lines where it has them). */
  solution(data: D, lang: Lang): readonly string[];
  /** Why an instance is degenerate, or null: the generator's promise (tested over many seeds). */
  degenerate?(data: D): string | null;
}

export interface Exercise<D = unknown, K extends KindName = KindName> extends ExerciseDef<D, K> {
  readonly mistakes: readonly Mistake<D, ValueOf<K>>[];
  check(data: D, response: ValueOf<K>): CheckResult;
  accepted(data: D): readonly ValueOf<K>[];
}

/** Any exercise, as the registry holds it. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type AnyExercise = Exercise<any, KindName>;

const ID = /^[a-z][a-z0-9-]{1,63}$/;

/**
 * Checks and completes a definition: the default checker from `expected`, each mistake's default
 * detector from its wrong answer.
 * @throws RangeError for a bad id, or a definition with neither `expected` nor `check`.
 */
export function defineExercise<D, K extends KindName>(def: ExerciseDef<D, K>): Exercise<D, K> {
  if (!ID.test(def.id)) throw new RangeError(`defineExercise: "${def.id}" is not a valid exercise id`);
  const kind = answerKind(def.answer.kind as K);
  const specFor = (data: D): SpecOf<K> => def.answerFor?.(data) ?? def.answer;
  const expected = def.expected;
  let check = def.check;
  if (!check) {
    if (!expected) throw new RangeError(`defineExercise: ${def.id} needs expected or check`);
    check = (data, response) => {
      const ok = kind.equal(response, expected(data), specFor(data));
      return { correct: ok, score: ok ? 1 : 0 };
    };
  }
  const accepted =
    def.accepted ??
    ((data: D) => {
      if (!expected) throw new RangeError(`defineExercise: ${def.id} needs accepted`);
      return [expected(data)];
    });
  const mistakes = def.mistakes.map((m) => ({
    ...m,
    detect:
      m.detect ??
      ((data: D, response: ValueOf<K>) => {
        const w = m.wrong(data);
        return w !== null && kind.equal(response, w, specFor(data));
      }),
  }));
  const ex: Exercise<D, K> = { ...def, check, accepted, mistakes };
  return { ...ex, generate: (rng) => soundInstance(ex, rng) };
}

/** Draws at most this many instances before a generator is declared broken. */
const MAX_DRAWS = 200;

/**
 * Why an instance cannot be used, or null: the exercise's own `degenerate`, a right answer its
 * checker refuses, a listed wrong answer it accepts, or a wrong answer that another mistake
 * (listed earlier) claims, so that its feedback would not be its own.
 */
export function unsound<D, K extends KindName>(ex: Exercise<D, K>, data: D): string | null {
  const own = ex.degenerate?.(data) ?? null;
  if (own) return own;
  for (const a of ex.accepted(data)) if (!ex.check(data, a).correct) return 'a right answer is refused';
  for (const m of ex.mistakes) {
    const w = m.wrong(data);
    if (w === null) continue;
    if (ex.check(data, w).correct) return `the wrong answer ${m.key} is accepted`;
    const first = ex.mistakes.find((o) => o.detect(data, w));
    if (first !== m) return `the wrong answer ${m.key} is taken for ${first?.key ?? 'nothing'}`;
  }
  return null;
}

/** The first sound instance the raw generator draws from `rng` (deterministic for a seed). */
function soundInstance<D, K extends KindName>(ex: Exercise<D, K>, rng: Rng): D {
  let why = '';
  for (let i = 0; i < MAX_DRAWS; i++) {
    // The instance as it travels (derived.exercise.data, qlab:set-state): plain JSON, −0 read as 0.
    const data = JSON.parse(JSON.stringify(ex.generate(rng))) as D;
    const bad = unsound(ex, data);
    if (bad === null) return data;
    why = bad;
  }
  throw new RangeError(`${ex.id}: no sound instance in ${MAX_DRAWS} draws (last: ${why})`);
}

/** The answer spec of `ex` for this instance. */
export function specOf<D, K extends KindName>(ex: Exercise<D, K>, data: D): SpecOf<K> {
  return ex.answerFor?.(data) ?? ex.answer;
}

/** The instance of `ex` for `seed`: its generator run on the seeded Rng salted with its id. */
export function instance<D>(ex: Exercise<D, KindName>, seed: number): D {
  return ex.generate(createRng(seed, ex.id));
}

/** The statement with the kind's sentence on tolerance and accepted forms appended. */
export function fullStatement<D>(ex: Exercise<D, KindName>, data: D, lang: Lang): Statement {
  const st = ex.statement(data, lang);
  const tol = answerKind(ex.answer.kind).tolerance(specOf(ex, data) as never, lang);
  return { text: tol ? `${st.text} ${tol}` : st.text, tex: st.tex };
}

/** What the checker core says about one response. */
export type Evaluation<V = unknown> =
  | { readonly parsed: false; readonly message: string }
  | {
      readonly parsed: true;
      readonly value: V;
      /** The response as plain text (for the LMS and `qlab:answer`). */
      readonly response: string;
      /** The parsed value typeset (numbers only). */
      readonly preview: string;
      readonly correct: boolean;
      readonly score: number;
      readonly feedbackKey?: string;
      readonly feedback: string;
    };

/** Reads a typed answer with the exercise's kind (a message when it does not parse). */
export function parseResponse<D, K extends KindName>(ex: Exercise<D, K>, data: D, text: string, lang: Lang) {
  return answerKind(ex.answer.kind as K).parse(text, lang, specOf(ex, data));
}

/**
 * The checker core: parses `input` (typed text, or the value itself: a scene's parameters, a picked
 * option), checks it, and when it is wrong names the first listed mistake it matches. Never throws
 * on user input.
 */
export function evaluate<D, K extends KindName>(
  ex: Exercise<D, K>,
  data: D,
  input: string | ValueOf<K>,
  lang: Lang,
): Evaluation<ValueOf<K>> {
  const kind = answerKind(ex.answer.kind as K);
  const spec = specOf(ex, data);
  let value: ValueOf<K>;
  if (typeof input === 'string' || input === null || input === undefined) {
    const r = kind.parse(input ?? '', lang, spec);
    if (!r.ok) return { parsed: false, message: r.message };
    value = r.value;
  } else value = input;
  let verdict: CheckResult;
  try {
    verdict = ex.check(data, value);
  } catch {
    verdict = { correct: false, score: 0 };
  }
  let key = verdict.feedbackKey;
  if (!verdict.correct && key === undefined)
    key = ex.mistakes.find((m) => safe(() => m.detect(data, value)))?.key;
  const mistake = key === undefined ? undefined : ex.mistakes.find((m) => m.key === key);
  const feedback = verdict.correct ? VERDICT.correct : (mistake?.feedback ?? VERDICT.wrong);
  return {
    parsed: true,
    value,
    response: kind.format(value, spec),
    preview: kind.tex(value, spec, lang),
    correct: verdict.correct,
    score: Math.min(1, Math.max(0, verdict.score)),
    ...(key === undefined ? {} : { feedbackKey: key }),
    feedback: say(feedback, lang),
  };
}

function safe(f: () => boolean): boolean {
  try {
    return f();
  } catch {
    return false;
  }
}
