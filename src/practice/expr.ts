/**
 * The tiny expression reader behind every typed answer: numbers, fractions, √ / sqrt, π / pi, unary
 * minus, brackets, implicit products (`2π`, `(√3/2)k`, `sqrt(3)/2 k`) and the units i, j, k. No
 * `eval`, no regular expression over the whole input, bounded length and nesting: it reads what
 * people write and says, with a code and a position, what it could not read. Never throws.
 *
 * A value is a linear form a + b i + c j + d k, stored [a, b, c, d] (scalar first, as quaternions
 * are): a product or a quotient needs one real side (ij is not read: the student writes k), so the
 * reader is linear algebra, not Hamilton's product. Which units may appear is the caller's choice
 * (a quaternion i, j, k; a complex number i; a number or an angle none).
 */

/** The longest input read, in characters; longer input is refused (`too-long`). */
export const MAX_INPUT = 160;
/** The deepest nesting of brackets and roots. */
export const MAX_DEPTH = 8;

/** a + b i + c j + d k. */
export type Linear = [number, number, number, number];

/** What could not be read, for the kinds' messages (strings.json, `PARSE`). */
export type ExprErrorCode =
  | 'empty'
  | 'too-long'
  | 'too-deep'
  | 'unexpected'
  | 'end'
  | 'unclosed'
  | 'unit-product'
  | 'unit-divide'
  | 'unit-root'
  | 'unit-not-allowed'
  | 'divide-zero'
  | 'root-negative'
  | 'number'
  | 'count'
  | 'decimal-comma';

export interface ExprError {
  readonly code: ExprErrorCode;
  /** 1-based character position in the normalised input, when there is one. */
  readonly at?: number;
  /** The piece that could not be read (at most 12 characters), shown as plain text only. */
  readonly token?: string;
}

export type ExprResult<T> =
  { readonly ok: true; readonly value: T } | { readonly ok: false; readonly error: ExprError };

type Tok =
  | { t: 'num'; v: number; at: number; sp: boolean; src: string }
  | { t: 'op'; v: '+' | '-' | '*' | '/'; at: number; sp: boolean; src: string }
  | { t: 'open' | 'close' | 'comma' | 'sqrt' | 'pi'; at: number; sp: boolean; src: string }
  | { t: 'unit'; v: 1 | 2 | 3; at: number; sp: boolean; src: string }
  | { t: 'bad'; at: number; sp: boolean; src: string };

const REPLACE: Readonly<Record<string, string>> = {
  '\u2212': '-',
  '\u2013': '-',
  '\u2014': '-',
  '\ufe63': '-',
  '\uff0d': '-',
  '\u00d7': '*',
  '\u00b7': '*',
  '\u22c5': '*',
  '\u2219': '*',
  '\u00f7': '/',
  '\u2215': '/',
  '\u00a0': ' ',
  '\u2009': ' ',
  '\u202f': ' ',
  '\t': ' ',
  '\n': ' ',
  '\r': ' ',
  '\u27e8': '(',
  '\u27e9': ')',
  '[': '(',
  ']': ')',
  '{': '(',
  '}': ')',
};

/** Input as the reader sees it: one minus sign, one product sign, one kind of bracket, plain spaces. */
export function normalizeInput(text: string): string {
  let out = '';
  for (const c of text) out += REPLACE[c] ?? c;
  return out.trim();
}

const short = (s: string): string => (s.length > 12 ? `${s.slice(0, 12)}…` : s);
const isDigit = (c: string): boolean => c >= '0' && c <= '9';
const isLetter = (c: string): boolean => /\p{L}/u.test(c);

function tokenize(s: string): Tok[] | ExprError {
  const toks: Tok[] = [];
  let i = 0;
  let sp = false;
  while (i < s.length) {
    const c = s[i];
    const at = i + 1;
    if (c === ' ') {
      sp = true;
      i++;
      continue;
    }
    if (isDigit(c) || (c === '.' && isDigit(s[i + 1] ?? ''))) {
      let j = i;
      while (j < s.length && (isDigit(s[j]) || s[j] === '.')) j++;
      const src = s.slice(i, j);
      if ((src.match(/\./g) ?? []).length > 1) return { code: 'number', at, token: short(src) };
      toks.push({ t: 'num', v: Number(src), at, sp, src });
      i = j;
    } else if (isLetter(c)) {
      let j = i;
      while (j < s.length && isLetter(s[j])) j++;
      const src = s.slice(i, j);
      const w = src.toLowerCase();
      if (w === 'pi' || w === 'π') toks.push({ t: 'pi', at, sp, src });
      else if (w === 'sqrt' || w === 'raiz' || w === 'raíz') toks.push({ t: 'sqrt', at, sp, src });
      else if (/^[ijk]$/.test(w)) toks.push({ t: 'unit', v: w === 'i' ? 1 : w === 'j' ? 2 : 3, at, sp, src });
      else if (/^[ijk]+$/.test(w)) return { code: 'unit-product', at, token: short(src) };
      else toks.push({ t: 'bad', at, sp, src });
      i = j;
    } else {
      const op = c === '+' || c === '-' || c === '*' || c === '/' ? c : null;
      if (op) toks.push({ t: 'op', v: op, at, sp, src: c });
      else if (c === '(') toks.push({ t: 'open', at, sp, src: c });
      else if (c === ')') toks.push({ t: 'close', at, sp, src: c });
      else if (c === ',' || c === ';') toks.push({ t: 'comma', at, sp, src: c });
      else if (c === '√') toks.push({ t: 'sqrt', at, sp, src: c });
      else toks.push({ t: 'bad', at, sp, src: c });
      i += c.length;
    }
    sp = false;
  }
  return toks;
}

class Fail {
  constructor(readonly error: ExprError) {}
}

const isZero = (v: Linear): boolean => v[1] === 0 && v[2] === 0 && v[3] === 0;

/** Recursive descent over one expression's tokens; `units` lists the unit numbers allowed. */
function readExpression(toks: readonly Tok[], units: ReadonlySet<number>): Linear {
  let pos = 0;
  let depth = 0;
  const peek = (): Tok | undefined => toks[pos];
  const fail = (code: ExprErrorCode, tok?: Tok): never => {
    throw new Fail(tok ? { code, at: tok.at, token: short(tok.src) } : { code });
  };
  const isOp = (tok: Tok | undefined, v: string): boolean => tok?.t === 'op' && tok.v === v;
  const startsImplicit = (tok: Tok | undefined): boolean =>
    !!tok && (tok.t === 'open' || tok.t === 'sqrt' || tok.t === 'pi' || tok.t === 'unit');

  const atom = (): Linear => {
    const tok = peek();
    if (!tok) return fail('end');
    pos++;
    switch (tok.t) {
      case 'num':
        return [tok.v, 0, 0, 0];
      case 'pi':
        return [Math.PI, 0, 0, 0];
      case 'unit': {
        if (!units.has(tok.v)) fail('unit-not-allowed', tok);
        const v: Linear = [0, 0, 0, 0];
        v[tok.v] = 1;
        return v;
      }
      case 'sqrt': {
        if (++depth > MAX_DEPTH) fail('too-deep', tok);
        const arg = atom();
        depth--;
        if (!isZero(arg)) fail('unit-root', tok);
        if (arg[0] < 0) fail('root-negative', tok);
        return [Math.sqrt(arg[0]), 0, 0, 0];
      }
      case 'open': {
        if (++depth > MAX_DEPTH) fail('too-deep', tok);
        const v = sum();
        depth--;
        if (peek()?.t !== 'close') fail('unclosed', tok);
        pos++;
        return v;
      }
      default:
        return fail('unexpected', tok);
    }
  };
  const unary = (): Linear => {
    if (isOp(peek(), '-')) {
      pos++;
      const v = unary();
      return [-v[0], -v[1], -v[2], -v[3]];
    }
    if (isOp(peek(), '+')) {
      pos++;
      return unary();
    }
    return atom();
  };
  const times = (a: Linear, b: Linear, tok: Tok | undefined): Linear => {
    if (!isZero(a) && !isZero(b)) fail('unit-product', tok);
    const s = isZero(a) ? a[0] : b[0];
    const v = isZero(a) ? b : a;
    return [s * v[0], s * v[1], s * v[2], s * v[3]];
  };
  const term = (): Linear => {
    let v = unary();
    for (;;) {
      const tok = peek();
      if (isOp(tok, '*')) {
        pos++;
        v = times(v, unary(), tok);
      } else if (isOp(tok, '/')) {
        pos++;
        const d = unary();
        if (!isZero(d)) fail('unit-divide', tok);
        if (d[0] === 0) fail('divide-zero', tok);
        v = [v[0] / d[0], v[1] / d[0], v[2] / d[0], v[3] / d[0]];
      } else if (startsImplicit(tok)) {
        v = times(v, atom(), tok);
      } else return v;
    }
  };
  const sum = (): Linear => {
    let v = term();
    for (;;) {
      const tok = peek();
      if (isOp(tok, '+') || isOp(tok, '-')) {
        pos++;
        const w = term();
        const s = isOp(tok, '+') ? 1 : -1;
        v = [v[0] + s * w[0], v[1] + s * w[1], v[2] + s * w[2], v[3] + s * w[3]];
      } else return v;
    }
  };

  const v = sum();
  if (pos < toks.length) {
    fail('unexpected', toks[pos]);
  }
  if (!v.every(Number.isFinite)) fail('number');
  return v;
}

function guarded<T>(f: () => T): ExprResult<T> {
  try {
    return { ok: true, value: f() };
  } catch (e) {
    if (e instanceof Fail) return { ok: false, error: e.error };
    return { ok: false, error: { code: 'unexpected' } };
  }
}

function lex(text: string): Tok[] | ExprError {
  if (typeof text !== 'string') return { code: 'empty' };
  if (text.length > MAX_INPUT * 2) return { code: 'too-long' };
  const s = normalizeInput(text);
  if (s.length === 0) return { code: 'empty' };
  if (s.length > MAX_INPUT) return { code: 'too-long' };
  return tokenize(s);
}

/** One expression: a linear form with the allowed units (1 = i, 2 = j, 3 = k). */
export function readLinear(text: string, units: readonly (1 | 2 | 3)[] = []): ExprResult<Linear> {
  const toks = lex(text);
  if (!Array.isArray(toks)) return { ok: false, error: toks };
  const allowed = new Set<number>(units);
  return guarded(() => {
    const comma = toks.find((t) => t.t === 'comma');
    if (comma) throw new Fail({ code: 'unexpected', at: comma.at, token: comma.src });
    return readExpression(toks, allowed);
  });
}

/** One real number (no units): `3/4`, `-√2/2`, `2π/3`. */
export function readNumber(text: string): ExprResult<number> {
  const r = readLinear(text);
  return r.ok ? { ok: true, value: r.value[0] } : r;
}

/** The tokens split at the top-level commas; a bracket around everything is dropped first. */
function splitTop(toks: readonly Tok[]): Tok[][] {
  let body = toks.slice();
  while (body.length >= 2 && body[0].t === 'open' && body[body.length - 1].t === 'close') {
    let d = 0;
    let whole = true;
    for (let i = 0; i < body.length; i++) {
      if (body[i].t === 'open') d++;
      else if (body[i].t === 'close' && --d === 0 && i < body.length - 1) whole = false;
    }
    if (!whole) break;
    body = body.slice(1, -1);
  }
  const items: Tok[][] = [[]];
  let d = 0;
  for (const tok of body) {
    if (tok.t === 'open') d++;
    if (tok.t === 'close') d--;
    if (tok.t === 'comma' && d === 0) items.push([]);
    else items[items.length - 1].push(tok);
  }
  return items;
}

/** Items at the top level, the lecture's nested `(a0, (a1, a2, a3))` flattened. */
function flatItems(toks: readonly Tok[], depth = 0): Tok[][] {
  const items = splitTop(toks);
  if (items.length === 1 || depth > 2) return items;
  return items.flatMap((it) => {
    const inner = splitTop(it);
    return inner.length > 1 ? flatItems(it, depth + 1) : [it];
  });
}

/** Whitespace-separated chunks of one comma-free item (`[0.5 1 0 0]`), at the top level. */
function spaceChunks(toks: readonly Tok[]): Tok[][] {
  const chunks: Tok[][] = [];
  let d = 0;
  for (const tok of toks) {
    if (tok.sp && d === 0 && chunks.length) chunks.push([]);
    if (!chunks.length) chunks.push([]);
    if (tok.t === 'open') d++;
    if (tok.t === 'close') d--;
    chunks[chunks.length - 1].push(tok);
  }
  return chunks;
}

/**
 * A tuple of `n` real numbers written as a list (`0.5,1,0,0`, `(0.5, 1, 0, 0)`, `[0.5 1 0 0]`,
 * `(a0, (a1, a2, a3))`), or, when it is one expression, that expression as a linear form with the
 * allowed units (`0.5 + i - 2k`, `-j`): the caller turns the form into its tuple. `count` when a
 * list has the wrong length, `decimal-comma` when that looks like a decimal comma (`0,5`).
 */
export function readTuple(
  text: string,
  n: number,
  units: readonly (1 | 2 | 3)[],
): ExprResult<{ list: number[] } | { linear: Linear }> {
  const toks = lex(text);
  if (!Array.isArray(toks)) return { ok: false, error: toks };
  const allowed = new Set<number>(units);
  const none = new Set<number>();
  return guarded(() => {
    const items = flatItems(toks);
    if (items.length > 1) {
      if (items.length !== n) {
        const s = normalizeInput(text);
        const decimalComma = /\d,\d/.test(s) && !/\d, /.test(s) && items.length > n;
        throw new Fail({ code: decimalComma ? 'decimal-comma' : 'count', token: String(items.length) });
      }
      return {
        list: items.map((it) => {
          if (it.length === 0) throw new Fail({ code: 'count', token: String(items.length) });
          return readExpression(it, none)[0];
        }),
      };
    }
    const chunks = spaceChunks(items[0]);
    if (chunks.length === n && n > 1) {
      const list: number[] = [];
      for (const c of chunks) {
        const r = guarded(() => readExpression(c, none));
        if (!r.ok) break;
        list.push(r.value[0]);
      }
      if (list.length === n) return { list };
    }
    return { linear: readExpression(items[0], allowed) };
  });
}
