/**
 * The progress store (attempts, best score, solved per exercise and seed; a summary; reset) over an
 * injected storage, surviving garbage and a storage that throws; and the message shapes the course
 * sees: qlab:answer and derived.exercise, and the host's reader of qlab:answer.
 */
import { describe, expect, it } from 'vitest';
import { answerMessage, derivedExercise, readAnswer, RESPONSE_MAX } from '../../src/practice/messages';
import { createProgress, PROGRESS_KEY, PROGRESS_MAX, type StorageLike } from '../../src/practice/progress';

function memory(): StorageLike & { data: Map<string, string> } {
  const data = new Map<string, string>();
  return {
    data,
    getItem: (k) => data.get(k) ?? null,
    setItem: (k, v) => void data.set(k, v),
    removeItem: (k) => void data.delete(k),
  };
}

describe('the progress store', () => {
  it('counts attempts, keeps the best score and solved, per exercise and seed', () => {
    const s = memory();
    const p = createProgress(s);
    expect(p.get('algebra-product', 7)).toEqual({ attempts: 0, solved: false, bestScore: 0 });
    p.record('algebra-product', 7, 0, false);
    expect(p.record('algebra-product', 7, 1, true)).toEqual({ attempts: 2, solved: true, bestScore: 1 });
    expect(p.record('algebra-product', 7, 0, false)).toEqual({ attempts: 3, solved: true, bestScore: 1 });
    p.record('algebra-product', 8, 0.5, false);
    p.record('slerp-qt', 7, 1, true);
    const sum = p.summary();
    expect(sum).toMatchObject({ attempted: 3, solved: 2, attempts: 5, exercisesSolved: 2 });
    expect(sum.items[0]).toMatchObject({ exercise: 'slerp-qt', seed: 7 });
    // A second store on the same storage (the next page load) reads it back.
    expect(createProgress(s).get('algebra-product', 8)).toEqual({
      attempts: 1,
      solved: false,
      bestScore: 0.5,
    });
    p.reset();
    expect(s.data.has(PROGRESS_KEY)).toBe(false);
    expect(p.summary().attempted).toBe(0);
  });

  it('survives garbage, a throwing storage and no storage, and stays bounded', () => {
    const s = memory();
    s.setItem(PROGRESS_KEY, '{"not": "a list"');
    expect(createProgress(s).summary().attempted).toBe(0);
    s.setItem(
      PROGRESS_KEY,
      JSON.stringify([{ exercise: 'x', seed: 1, attempts: 1, solved: 'yes', bestScore: 2 }]),
    );
    expect(createProgress(s).summary().attempted).toBe(0);
    const throwing: StorageLike = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('quota');
      },
      removeItem: () => {
        throw new Error('denied');
      },
    };
    const p = createProgress(throwing);
    expect(p.record('gimbal-match', 1, 1, true).solved).toBe(true);
    expect(() => p.reset()).not.toThrow();
    const q = createProgress(null);
    for (let i = 0; i < PROGRESS_MAX + 20; i++) q.record('slerp-flip', i, 1, true);
    expect(q.summary().attempted).toBe(PROGRESS_MAX);
    expect(q.get('slerp-flip', 0).attempts).toBe(0);
  });
});

describe('what the course sees', () => {
  it('builds qlab:answer and derived.exercise', () => {
    const m = answerMessage(
      'reflections-reflect',
      17,
      { response: '(1, 0, 0)', correct: true, score: 3 },
      {
        attempts: 2,
        solved: true,
        bestScore: 1,
      },
    );
    expect(m).toEqual({
      type: 'qlab:answer',
      exercise: 'reflections-reflect',
      seed: 17,
      response: '(1, 0, 0)',
      correct: true,
      score: 1,
      attempts: 2,
    });
    expect(readAnswer(JSON.parse(JSON.stringify(m)))).toEqual(m);
    expect(derivedExercise('slerp-qt', 3, { t: 0.25 }, { attempts: 0, solved: false, bestScore: 0 })).toEqual(
      {
        id: 'slerp-qt',
        seed: 3,
        data: { t: 0.25 },
        attempts: 0,
        solved: false,
      },
    );
    const long = answerMessage(
      'slerp-qt',
      1,
      { response: 'x'.repeat(999), correct: false, score: 0 },
      {
        attempts: 1,
        solved: false,
        bestScore: 0,
      },
    );
    expect(long.response.length).toBe(RESPONSE_MAX);
  });

  it('the host reads nothing but a well-formed qlab:answer, and never throws', () => {
    const good = {
      type: 'qlab:answer',
      exercise: 'a-b',
      seed: 1,
      response: '',
      correct: false,
      score: 0,
      attempts: 1,
    };
    for (const bad of [
      null,
      1,
      [],
      { ...good, type: 'qlab:state' },
      { ...good, exercise: 'Bad id' },
      { ...good, seed: -1 },
      { ...good, score: 1.5 },
      { ...good, score: Number.NaN },
      { ...good, attempts: 0 },
      { ...good, correct: 'yes' },
    ])
      expect(readAnswer(bad)).toBeNull();
    expect(readAnswer(good)).toEqual(good);
  });
});
