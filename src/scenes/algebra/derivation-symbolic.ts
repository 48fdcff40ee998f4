/**
 * The lecture's matrices (8)–(10) in its own letters, q = (a₀, (a₁, a₂, a₃)), as data: each entry a
 * polynomial in a₀…a₃. One source for the TeX the derivation shows beside the live numbers and for
 * the values the tests compare with src/math (so what is printed is what is checked).
 */

/** A monomial: [coefficient, index, index, ...], e.g. [-2, 0, 3] is −2 a₀ a₃. */
export type Term = readonly number[];
/** An entry: a sum of monomials (empty: 0). */
export type Entry = readonly Term[];
/** A 4×4 matrix, row by row. */
export type SymbolicMatrix = readonly (readonly Entry[])[];

const a = (i: number, c = 1): Entry => [[c, i]];
const sq = (s1: number, s2: number, s3: number): Entry => [
  [1, 0, 0],
  [s1, 1, 1],
  [s2, 2, 2],
  [s3, 3, 3],
];

/** (8) L_q: p ↦ qp. */
export const L_SYMBOLIC: SymbolicMatrix = [
  [a(0), a(1, -1), a(2, -1), a(3, -1)],
  [a(1), a(0), a(3, -1), a(2)],
  [a(2), a(3), a(0), a(1, -1)],
  [a(3), a(2, -1), a(1), a(0)],
];

/** (9) D_q: p ↦ pq. */
export const D_SYMBOLIC: SymbolicMatrix = [
  [a(0), a(1, -1), a(2, -1), a(3, -1)],
  [a(1), a(0), a(3), a(2, -1)],
  [a(2), a(3, -1), a(0), a(1)],
  [a(3), a(2), a(1, -1), a(0)],
];

/** (10) |q|² R_q: r ↦ |q|² q r q⁻¹ (the lecture divides every entry by |q|²). */
export const R_SYMBOLIC: SymbolicMatrix = [
  [sq(1, 1, 1), [], [], []],
  [
    [],
    sq(1, -1, -1),
    [
      [2, 1, 2],
      [-2, 0, 3],
    ],
    [
      [2, 1, 3],
      [2, 0, 2],
    ],
  ],
  [
    [],
    [
      [2, 1, 2],
      [2, 0, 3],
    ],
    sq(-1, 1, -1),
    [
      [2, 2, 3],
      [-2, 0, 1],
    ],
  ],
  [
    [],
    [
      [2, 1, 3],
      [-2, 0, 2],
    ],
    [
      [2, 0, 1],
      [2, 2, 3],
    ],
    sq(-1, -1, 1),
  ],
];

/** The value of an entry at a = (a₀, a₁, a₂, a₃). */
export function evalEntry(entry: Entry, q: ArrayLike<number>): number {
  let s = 0;
  for (const t of entry) {
    let v = t[0];
    for (let f = 1; f < t.length; f++) v *= q[t[f]];
    s += v;
  }
  return s;
}

/** The matrix at a = (a₀, a₁, a₂, a₃), row-major, each entry divided by `divisor`. */
export function evalMatrix(m: SymbolicMatrix, q: ArrayLike<number>, divisor = 1): number[] {
  const out: number[] = [];
  for (const row of m) for (const e of row) out.push(evalEntry(e, q) / divisor);
  return out;
}

/** One monomial as TeX, its sign first: −2a_0a_3, a_1^2. */
function termTex(t: Term, first: boolean): string {
  const c = t[0];
  const mag = Math.abs(c);
  let factors = '';
  for (let f = 1; f < t.length;) {
    let g = f;
    while (g < t.length && t[g] === t[f]) g++;
    factors += `a_${t[f]}${g - f > 1 ? `^${g - f}` : ''}`;
    f = g;
  }
  const sign = c < 0 ? '-' : first ? '' : '+';
  return `${sign}${mag === 1 && factors ? '' : mag}${factors}`;
}

/** An entry as TeX (0 when empty; |q|^2 for the sum of the four squares). */
export function entryTex(e: Entry): string {
  if (e.length === 0) return '0';
  if (e.length === 4 && e.every((t, i) => t[0] === 1 && t[1] === i && t[2] === i)) return '|q|^2';
  return e.map((t, i) => termTex(t, i === 0)).join(' ');
}

/** The matrix as a TeX pmatrix. */
export function symbolicTex(m: SymbolicMatrix): string {
  return `\\begin{pmatrix}${m.map((row) => row.map(entryTex).join(' & ')).join(' \\\\ ')}\\end{pmatrix}`;
}

/** Pulls a column's entries this far towards the one before (a narrow panel's matrix, KaTeX mu). */
const TIGHT_COLUMN_MU = -8;

/**
 * The lower-right 3×3 block of a 4×4 matrix (the Â of R_q), set a size smaller and its columns a
 * little closer, so that the printed entries fit a side panel's column without sideways scrolling.
 */
export function symbolicBlockTex(m: SymbolicMatrix): string {
  const rows = m
    .slice(1)
    .map((row) =>
      row.slice(1).map((e, c) => (c === 0 ? entryTex(e) : `\\mkern${TIGHT_COLUMN_MU}mu ${entryTex(e)}`)),
    );
  return `{\\small\\begin{pmatrix}${rows.map((r) => r.join(' & ')).join(' \\\\ ')}\\end{pmatrix}}`;
}
