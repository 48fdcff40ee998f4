/**
 * Every exercise, over 200 seeds: the instance is sound (not degenerate; every listed wrong answer
 * differs from the right one and from the others), plain JSON and the same for the same seed; the
 * checker accepts the right answer in each accepted form and each equivalent the statement allows
 * (q or −q, λq, whole turns), and refuses each listed wrong answer with its own feedback, given as
 * a value and typed; statements, hints and solutions exist in both languages and typeset with KaTeX.
 */
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import {
  evaluate,
  fullStatement,
  instance,
  specOf,
  unsound,
  type AnyExercise,
} from '../../src/practice/exercise';
import { answerKind } from '../../src/practice/kinds';
import { EXERCISES, exercisesFor, SCENE_ORDER } from '../../src/practice/registry';
import type { Lang } from '../../src/practice/types';
import { equivalentsOf, formsOf } from './forms';

const SEEDS = Array.from({ length: 200 }, (_, i) => (i * 2654435761) >>> 0);
const LANGS: readonly Lang[] = ['en', 'es'];

function typesets(tex: string): void {
  expect(() =>
    katex.renderToString(tex, { throwOnError: true, strict: 'ignore', trust: false }),
  ).not.toThrow();
}

describe('the exercise set', () => {
  it('has at least 24 exercises, at least 4 in every scene, with unique ids', () => {
    expect(EXERCISES.length).toBeGreaterThanOrEqual(24);
    for (const scene of SCENE_ORDER) expect(exercisesFor(scene).length, scene).toBeGreaterThanOrEqual(4);
    expect(new Set(EXERCISES.map((e) => e.id)).size).toBe(EXERCISES.length);
    for (const ex of EXERCISES) expect(ex.id.startsWith(`${ex.scene}-`), ex.id).toBe(true);
  });
});

describe.each(EXERCISES.map((ex) => [ex.id, ex] as const))('%s', (_id, ex: AnyExercise) => {
  it('draws sound, plain, reproducible instances', () => {
    for (const seed of SEEDS) {
      const data = instance(ex, seed);
      expect(unsound(ex, data), `seed ${seed}`).toBeNull();
      expect(JSON.parse(JSON.stringify(data))).toEqual(data);
      expect(instance(ex, seed)).toEqual(data);
    }
  });

  it('accepts the right answer in every accepted form and every allowed equivalent', () => {
    const kind = answerKind(ex.answer.kind);
    for (const seed of SEEDS) {
      const data = instance(ex, seed);
      const spec = specOf(ex, data);
      for (const right of ex.accepted(data)) {
        const values = [right, ...equivalentsOf(right, spec)];
        for (const v of values) {
          const e = evaluate(ex, data, v as never, 'en');
          expect(e.parsed && e.correct, `seed ${seed}: ${JSON.stringify(v)}`).toBe(true);
          if (e.parsed) expect(e.score).toBe(1);
        }
        for (const text of formsOf(right, spec)) {
          const e = evaluate(ex, data, text, 'es');
          expect(e.parsed && e.correct, `seed ${seed}: "${text}" ${e.parsed ? '' : e.message}`).toBe(true);
        }
        expect(evaluate(ex, data, kind.format(right as never, spec as never), 'en')).toMatchObject(
          ex.answer.kind === 'scene-state' ? { parsed: false } : { parsed: true, correct: true },
        );
      }
    }
  });

  it('refuses each listed wrong answer with its own feedback, as a value and typed', () => {
    const seen = new Set<string>();
    for (const seed of SEEDS) {
      const data = instance(ex, seed);
      const spec = specOf(ex, data);
      for (const m of ex.mistakes) {
        const wrong = m.wrong(data);
        if (wrong === null) continue;
        seen.add(m.key);
        for (const lang of LANGS) {
          const e = evaluate(ex, data, wrong as never, lang);
          expect(e, `seed ${seed}: ${m.key}`).toMatchObject({
            parsed: true,
            correct: false,
            score: 0,
            feedbackKey: m.key,
          });
          if (e.parsed) expect(e.feedback).toBe(m.feedback[lang]);
        }
        const typed = formsOf(wrong, spec)[1];
        if (typed !== undefined)
          expect(evaluate(ex, data, typed, 'en'), `seed ${seed}: ${m.key} typed "${typed}"`).toMatchObject({
            correct: false,
            feedbackKey: m.key,
          });
      }
    }
    expect([...seen].sort(), 'every listed mistake happens in some instance').toEqual(
      ex.mistakes.map((m) => m.key).sort(),
    );
  });

  it('states, hints and solves in both languages, in TeX that KaTeX typesets', () => {
    for (const seed of SEEDS.slice(0, 20)) {
      const data = instance(ex, seed);
      for (const lang of LANGS) {
        const st = fullStatement(ex, data, lang);
        expect(st.text.length).toBeGreaterThan(20);
        const tol = answerKind(ex.answer.kind).tolerance(specOf(ex, data) as never, lang);
        expect(st.text.endsWith(tol), 'the statement says its tolerance').toBe(true);
        typesets(st.tex);
        expect(ex.hint(data, lang).length).toBeGreaterThan(10);
        const lines = ex.solution(data, lang);
        expect(lines.length).toBeGreaterThan(0);
        for (const line of lines) typesets(line);
        for (const right of ex.accepted(data)) {
          const e = evaluate(ex, data, right as never, lang);
          if (e.parsed && e.preview) typesets(e.preview);
        }
      }
      expect(fullStatement(ex, data, 'en').text).not.toBe(fullStatement(ex, data, 'es').text);
    }
    for (const m of ex.mistakes)
      expect(m.feedback.en && m.feedback.es && m.feedback.en !== m.feedback.es).toBeTruthy();
  });
});
