/**
 * What the course sees of the practice (the embed protocol, README "Embedding"): frame → host
 * `qlab:answer` { exercise, seed, response, correct, score, attempts } after each checked answer,
 * and, while practising, `derived.exercise` { id, seed, data, attempts, solved } inside `qlab:state`.
 * Pure shapes and builders: the shell posts them. `readAnswer` is the host's side (the embed kit's
 * `lab.on('answer', fn)`): anything of another shape is null, never an error.
 */
import type { AttemptRecord } from './progress';

/** The longest response carried (SCORM 1.2's CMIString255 too). */
export const RESPONSE_MAX = 255;

export interface AnswerMessage {
  readonly type: 'qlab:answer';
  readonly exercise: string;
  readonly seed: number;
  /** The answer as plain text (the kind's `format`, or the scene state's parameters). */
  readonly response: string;
  readonly correct: boolean;
  /** In [0, 1]. */
  readonly score: number;
  /** Attempts at this exercise and seed, this one included. */
  readonly attempts: number;
}

export interface DerivedExercise {
  readonly id: string;
  readonly seed: number;
  /** The instance's numbers (plain JSON: the generator's data). */
  readonly data: unknown;
  readonly attempts: number;
  readonly solved: boolean;
}

const clampScore = (s: number): number => (Number.isFinite(s) ? Math.min(1, Math.max(0, s)) : 0);

/** The `qlab:answer` for one checked response. */
export function answerMessage(
  exercise: string,
  seed: number,
  checked: { readonly response: string; readonly correct: boolean; readonly score: number },
  record: AttemptRecord,
): AnswerMessage {
  return {
    type: 'qlab:answer',
    exercise,
    seed,
    response: checked.response.slice(0, RESPONSE_MAX),
    correct: checked.correct,
    score: clampScore(checked.score),
    attempts: record.attempts,
  };
}

/** `derived.exercise` for the open exercise. */
export function derivedExercise(
  id: string,
  seed: number,
  data: unknown,
  record: AttemptRecord,
): DerivedExercise {
  return { id, seed, data, attempts: record.attempts, solved: record.solved };
}

/** A `qlab:answer` read on the host's side; null for anything else. Never throws. */
export function readAnswer(data: unknown): AnswerMessage | null {
  if (!data || typeof data !== 'object' || Array.isArray(data)) return null;
  const d = data as Record<string, unknown>;
  if (d.type !== 'qlab:answer') return null;
  const { exercise, seed, response, correct, score, attempts } = d;
  if (typeof exercise !== 'string' || !/^[a-z][a-z0-9-]{1,63}$/.test(exercise)) return null;
  if (!Number.isInteger(seed) || (seed as number) < 0) return null;
  if (typeof response !== 'string' || typeof correct !== 'boolean') return null;
  if (typeof score !== 'number' || !(score >= 0 && score <= 1)) return null;
  if (!Number.isInteger(attempts) || (attempts as number) < 1) return null;
  return {
    type: 'qlab:answer',
    exercise,
    seed: seed as number,
    response: response.slice(0, RESPONSE_MAX),
    correct,
    score,
    attempts: attempts as number,
  };
}
