/**
 * The student's progress, kept in the browser (localStorage in the page, injected here so the
 * store stays pure): attempts, best score and solved for each exercise and seed, a summary for the
 * Practice tab, and a reset. Nothing is sent anywhere from here. A storage that throws (private
 * mode, a full quota) or holds garbage is survived: the store then lives in memory.
 */

/** The part of the Web Storage API the store uses. */
export interface StorageLike {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

export const PROGRESS_KEY = 'qlab.practice.v1';
/** At most this many (exercise, seed) records are kept; the oldest go first. */
export const PROGRESS_MAX = 500;

export interface AttemptRecord {
  readonly attempts: number;
  readonly solved: boolean;
  /** The best score in [0, 1] so far. */
  readonly bestScore: number;
}

export interface ProgressItem extends AttemptRecord {
  readonly exercise: string;
  readonly seed: number;
}

export interface ProgressSummary {
  /** Distinct (exercise, seed) pairs tried, and solved. */
  readonly attempted: number;
  readonly solved: number;
  /** Every attempt, over all of them. */
  readonly attempts: number;
  /** Distinct exercises solved at some seed. */
  readonly exercisesSolved: number;
  /** Most recent first. */
  readonly items: readonly ProgressItem[];
}

export interface ProgressStore {
  record(exercise: string, seed: number, score: number, correct: boolean): AttemptRecord;
  get(exercise: string, seed: number): AttemptRecord;
  summary(): ProgressSummary;
  reset(): void;
}

const EMPTY: AttemptRecord = { attempts: 0, solved: false, bestScore: 0 };
const keyOf = (exercise: string, seed: number): string => `${exercise}#${seed}`;

function readAll(storage: StorageLike | null, key: string): Map<string, ProgressItem> {
  const out = new Map<string, ProgressItem>();
  try {
    const raw = storage?.getItem(key);
    const list: unknown = raw ? JSON.parse(raw) : [];
    if (!Array.isArray(list)) return out;
    for (const it of list.slice(-PROGRESS_MAX)) {
      const o = it as Partial<ProgressItem>;
      if (
        typeof o.exercise === 'string' &&
        o.exercise.length <= 64 &&
        Number.isInteger(o.seed) &&
        Number.isInteger(o.attempts) &&
        typeof o.solved === 'boolean' &&
        typeof o.bestScore === 'number' &&
        o.bestScore >= 0 &&
        o.bestScore <= 1
      )
        out.set(keyOf(o.exercise, o.seed!), {
          exercise: o.exercise,
          seed: o.seed!,
          attempts: o.attempts!,
          solved: o.solved,
          bestScore: o.bestScore,
        });
    }
  } catch {
    // garbage or a storage that throws: start afresh
  }
  return out;
}

/** The progress store over `storage` (null: in memory only). */
export function createProgress(storage: StorageLike | null, key: string = PROGRESS_KEY): ProgressStore {
  const items = readAll(storage, key);
  const save = (): void => {
    try {
      storage?.setItem(key, JSON.stringify([...items.values()]));
    } catch {
      // the store keeps working in memory
    }
  };
  return {
    record(exercise, seed, score, correct) {
      const k = keyOf(exercise, seed);
      const old = items.get(k) ?? { ...EMPTY, exercise, seed };
      const s = Number.isFinite(score) ? Math.min(1, Math.max(0, score)) : 0;
      const next: ProgressItem = {
        exercise,
        seed,
        attempts: old.attempts + 1,
        solved: old.solved || correct,
        bestScore: Math.max(old.bestScore, s),
      };
      items.delete(k);
      items.set(k, next);
      while (items.size > PROGRESS_MAX) items.delete(items.keys().next().value!);
      save();
      return { attempts: next.attempts, solved: next.solved, bestScore: next.bestScore };
    },
    get(exercise, seed) {
      const it = items.get(keyOf(exercise, seed));
      return it ? { attempts: it.attempts, solved: it.solved, bestScore: it.bestScore } : EMPTY;
    },
    summary() {
      const list = [...items.values()].reverse();
      return {
        attempted: list.length,
        solved: list.filter((i) => i.solved).length,
        attempts: list.reduce((n, i) => n + i.attempts, 0),
        exercisesSolved: new Set(list.filter((i) => i.solved).map((i) => i.exercise)).size,
        items: list,
      };
    },
    reset() {
      items.clear();
      try {
        storage?.removeItem(key);
      } catch {
        // nothing to undo
      }
    },
  };
}
