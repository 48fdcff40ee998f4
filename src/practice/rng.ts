/**
 * The practice mode's seeded generator: an exercise's numbers come from `seed` (an integer in the
 * URL, `seed=17`), so a lecturer who hands out "exercise 3, seed 17" gives every student the same
 * instance, and a sheet can give each student a seed of their own. mulberry32 (a 32-bit state, a
 * full period of 2³², good enough statistics for drawing small instances); the exercise's id is
 * hashed into the state, so one seed gives unrelated numbers in two exercises.
 */

/** The largest seed a URL may give (seeds are 32-bit unsigned integers). */
export const SEED_MAX = 0xffffffff;

/** A seeded source of numbers, and the few draws the exercise generators need. */
export interface Rng {
  /** A number in [0, 1). */
  next(): number;
  /** An integer in [lo, hi], both included. */
  int(lo: number, hi: number): number;
  /** One element of a non-empty list. */
  pick<T>(items: readonly T[]): T;
  /** +1 or −1, each half the time. */
  sign(): 1 | -1;
  /** A shuffled copy of the list (Fisher–Yates). */
  shuffle<T>(items: readonly T[]): T[];
}

/** FNV-1a of a string, 32 bits: the exercise id's share of the generator's state. */
export function hash32(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

/**
 * The generator for `seed` (an integer in [0, SEED_MAX]), salted with `salt` (the exercise's id).
 * @throws RangeError for a seed that is not such an integer.
 */
export function createRng(seed: number, salt = ''): Rng {
  if (!Number.isInteger(seed) || seed < 0 || seed > SEED_MAX)
    throw new RangeError(`createRng: the seed must be an integer in [0, ${SEED_MAX}]`);
  let a = (seed ^ hash32(salt)) >>> 0;
  const next = (): number => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const int = (lo: number, hi: number): number => {
    if (!Number.isInteger(lo) || !Number.isInteger(hi) || hi < lo)
      throw new RangeError('Rng.int: the bounds must be integers with lo ≤ hi');
    return lo + Math.floor(next() * (hi - lo + 1));
  };
  return {
    next,
    int,
    pick<T>(items: readonly T[]): T {
      if (items.length === 0) throw new RangeError('Rng.pick: the list is empty');
      return items[int(0, items.length - 1)];
    },
    sign: () => (next() < 0.5 ? 1 : -1),
    shuffle<T>(items: readonly T[]): T[] {
      const out = items.slice();
      for (let i = out.length - 1; i > 0; i--) {
        const j = int(0, i);
        const t = out[i];
        out[i] = out[j];
        out[j] = t;
      }
      return out;
    },
  };
}

/** A seed read from the URL: a decimal integer in [0, SEED_MAX]; null for anything else. */
export function parseSeed(text: string | null | undefined): number | null {
  if (typeof text !== 'string' || !/^\d{1,10}$/.test(text.trim())) return null;
  const n = Number(text.trim());
  return n <= SEED_MAX ? n : null;
}
