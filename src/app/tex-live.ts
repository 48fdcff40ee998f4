/**
 * Live numbers in typeset formulas without typesetting again. While a scene animates, its derivation
 * lines keep their shape and only their numbers move (θ = 589.3° → 590.1°). Typesetting a line again
 * costs KaTeX a parse and a layout (tens of kB of garbage a line, ten times a second); writing the new
 * digits into the text nodes that show the old ones costs nothing. This module finds those text
 * nodes, exactly: it typesets once a probe copy of the line whose every number is a unique string of
 * digits, so each number's nodes are known by what they spell, whatever order KaTeX lays them out in
 * (a fraction's denominator comes before its numerator, a matrix goes by columns, `589.3^\circ` puts
 * its last digit in the base of the superscript: `589.` and `3`).
 *
 * Pure parts (exported for tests): `splitNumbers`, `probeNumbers`, `groupRuns`, `distribute`.
 * A line whose numbers cannot be told apart for sure is simply typeset again.
 * The DOM part: `numberSlots` (after a full typeset) and `patchNumbers` (during an animation).
 */

import { isWordChar } from '../kit/format';

/*
 * A TeX number literal: a run of digits with at most one point inside (`589.3`, not `.5` or `1.2.3`),
 * not followed by a length unit (`4pt`, `0.5em`), with its sign where the minus is unary (after `=`,
 * `(`, `,`, `{`, `&`, a space or `\begin{…}`, or at the start: `= -0.5`, `(-0.07,\,`, a matrix's
 * first entry), so that a number changing sign changes only the number. A colour (`#D55E00`: `#` and
 * 3 to 8 hex digits) is not a number. That is the regular expression
 *
 *   #[0-9A-Fa-f]{3,8}|(?:(?<=^|[=(,{&\s]|\\begin\{[a-z*]+\})-)?(?<![\d.])\d+(?:\.\d+)?(?![\d.]|\s*(?:pt|em|ex|mu|px|cm|mm|bp|in)\b)
 *
 * scanned by hand (the unit test holds the two to the same answers): every live frame scans each
 * changed line, and the expression's callbacks and match arrays were most of what that allocated.
 */
/** KaTeX's minus sign. */
const MINUS = '\u2212';
const digitsOf = (n: string): string => (n[0] === '-' ? n.slice(1) : n);

const isDigit = (c: number): boolean => c >= 48 && c <= 57;
const isDigitOrPoint = (c: number): boolean => (c >= 48 && c <= 57) || c === 46;
const isHex = (c: number): boolean => (c >= 48 && c <= 57) || (c >= 65 && c <= 70) || (c >= 97 && c <= 102);
/** A regular expression's `\s`. */
function isSpace(c: number): boolean {
  if (c <= 32) return c === 32 || (c >= 9 && c <= 13);
  return (
    c === 0xa0 ||
    c === 0x1680 ||
    (c >= 0x2000 && c <= 0x200a) ||
    c === 0x2028 ||
    c === 0x2029 ||
    c === 0x202f ||
    c === 0x205f ||
    c === 0x3000 ||
    c === 0xfeff
  );
}
const UNITS = ['pt', 'em', 'ex', 'mu', 'px', 'cm', 'mm', 'bp', 'in'] as const;

/** Whether a length unit (then a word boundary) follows `at`, after any spaces. */
function unitAt(tex: string, at: number): boolean {
  let k = at;
  while (k < tex.length && isSpace(tex.charCodeAt(k))) k++;
  if (k + 2 < tex.length && isWordChar(tex.charCodeAt(k + 2))) return false;
  for (let u = 0; u < UNITS.length; u++) if (tex.startsWith(UNITS[u], k)) return true;
  return false;
}

/** Whether a minus at `m` is unary: at the start, or after `=(,{&`, a space or `\begin{…}`. */
function unaryAt(tex: string, m: number): boolean {
  if (m === 0) return true;
  const c = tex.charCodeAt(m - 1);
  if (c === 61 || c === 40 || c === 44 || c === 123 || c === 38 || isSpace(c)) return true; // = ( , { &
  if (c !== 125) return false; // }
  let k = m - 2;
  while (k >= 0) {
    const d = tex.charCodeAt(k);
    if (!((d >= 97 && d <= 122) || d === 42)) break; // a-z, *
    k--;
  }
  return k < m - 2 && k >= 6 && tex.startsWith('\\begin{', k - 6);
}

/** [start, end) of each number found by the last `scan`, in pairs. Grown as needed; one scan at a time. */
let spans = new Int32Array(64);

/** Finds the numbers of `tex` (with their unary minus): their spans in `spans`; returns how many. */
function scan(tex: string): number {
  let n = 0;
  const len = tex.length;
  let i = 0;
  while (i < len) {
    const c = tex.charCodeAt(i);
    if (c === 35) {
      // '#': a colour of 3 to 8 hex digits is passed over whole.
      let k = i + 1;
      while (k < len && k - i <= 8 && isHex(tex.charCodeAt(k))) k++;
      i = k - i - 1 >= 3 ? k : i + 1;
      continue;
    }
    if (!isDigitOrPoint(c) || (i > 0 && isDigitOrPoint(tex.charCodeAt(i - 1)))) {
      i++;
      continue;
    }
    // A run of digits and points: a number when it is digits[.digits], whole.
    let e = i;
    let points = 0;
    let pointAt = -1;
    while (e < len && isDigitOrPoint(tex.charCodeAt(e))) {
      if (tex.charCodeAt(e) === 46) {
        points++;
        pointAt = e;
      }
      e++;
    }
    const ok = isDigit(c) && (points === 0 || (points === 1 && pointAt < e - 1)) && !unitAt(tex, e);
    if (ok) {
      if (2 * n + 2 > spans.length) {
        const grown = new Int32Array(spans.length * 2);
        grown.set(spans);
        spans = grown;
      }
      spans[2 * n] = i > 0 && tex.charCodeAt(i - 1) === 45 && unaryAt(tex, i - 1) ? i - 1 : i;
      spans[2 * n + 1] = e;
      n++;
    }
    i = e;
  }
  return n;
}

export interface TexNumbers {
  /** The TeX with every shown number replaced by `#`: two lines with one skeleton differ only in numbers. */
  readonly skeleton: string;
  readonly numbers: readonly string[];
}

/** The shown numbers of a TeX string, in source order, and what is left around them. */
export function splitNumbers(tex: string): TexNumbers {
  const n = scan(tex);
  const numbers: string[] = [];
  let skeleton = '';
  let from = 0;
  for (let k = 0; k < n; k++) {
    skeleton += `${tex.slice(from, spans[2 * k])}#`;
    numbers.push(tex.slice(spans[2 * k], spans[2 * k + 1]));
    from = spans[2 * k + 1];
  }
  return { skeleton: skeleton + tex.slice(from), numbers };
}

/** Whether `tex`, its `n` numbers (just scanned) taken out, spells `skeleton`: no string is made. */
function hasSkeleton(tex: string, n: number, skeleton: string): boolean {
  let j = 0;
  let from = 0;
  for (let k = 0; k <= n; k++) {
    const to = k < n ? spans[2 * k] : tex.length;
    if (j + (to - from) > skeleton.length) return false;
    for (let i = from; i < to; i++) if (tex.charCodeAt(i) !== skeleton.charCodeAt(j++)) return false;
    if (k === n) break;
    if (skeleton.charCodeAt(j++) !== 35) return false; // '#'
    from = spans[2 * k + 1];
  }
  return j === skeleton.length;
}

/** Whether tex[start, end) spells `s`. */
function spells(tex: string, start: number, end: number, s: string): boolean {
  if (end - start !== s.length) return false;
  for (let i = 0; i < s.length; i++) if (tex.charCodeAt(start + i) !== s.charCodeAt(i)) return false;
  return true;
}

/**
 * The same TeX with the i-th number replaced by a probe that no other number of it spells: `7`, the
 * index in three digits, `7` (a last digit of its own, as KaTeX may set it apart, like `3` above);
 * braced where it stands for an unbraced sub- or superscript (`a_0`, `S^3`).
 */
export function probeNumbers(tex: string): { tex: string; probes: string[] } {
  const n = scan(tex);
  const probes: string[] = [];
  let out = '';
  let from = 0;
  for (let k = 0; k < n; k++) {
    const at = spans[2 * k];
    const p = `7${String(k).padStart(3, '0')}7`;
    probes.push(p);
    // The sign stays (the probe has the line's structure); `a_0` takes one digit as its
    // subscript: the probe is braced to stay whole there.
    const sign = tex.charCodeAt(at) === 45 ? '-' : '';
    const before = tex[at - 1];
    out += tex.slice(from, at);
    out += before === '_' || before === '^' ? `{${sign}${p}}` : `${sign}${p}`;
    from = spans[2 * k + 1];
  }
  return { tex: out + tex.slice(from), probes };
}

/**
 * Which run of consecutive `texts` spells each of `wanted` (distinct strings, in any order along the
 * texts): the indices of the texts per wanted string, or null unless the texts are exactly the
 * wanted strings, each cut into pieces once.
 */
export function groupRuns(texts: readonly string[], wanted: readonly string[]): number[][] | null {
  const index = new Map<string, number>();
  let longest = 0;
  for (let k = 0; k < wanted.length; k++) {
    if (index.has(wanted[k])) return null;
    index.set(wanted[k], k);
    longest = Math.max(longest, wanted[k].length);
  }
  const out: (number[] | null)[] = wanted.map(() => null);
  let found = 0;
  let run: number[] = [];
  let spelled = '';
  for (let i = 0; i < texts.length; i++) {
    spelled += texts[i];
    run.push(i);
    const k = index.get(spelled);
    if (k !== undefined) {
      if (out[k]) return null;
      out[k] = run;
      found++;
      run = [];
      spelled = '';
    } else if (spelled.length >= longest) return null;
  }
  if (run.length > 0 || found !== wanted.length) return null;
  return out as number[][];
}

/**
 * A new value for a number shown in pieces: every piece but the first keeps its length (KaTeX sets
 * only trailing digits apart), the first takes the rest. Null when the value is too short for that.
 */
export function distribute(value: string, pieces: readonly string[]): string[] | null {
  if (pieces.length === 1) return [value];
  let tail = 0;
  for (let k = 1; k < pieces.length; k++) tail += pieces[k].length;
  if (value.length <= tail) return null;
  const out = [value.slice(0, value.length - tail)];
  let at = value.length - tail;
  for (let k = 1; k < pieces.length; k++) {
    out.push(value.slice(at, at + pieces[k].length));
    at += pieces[k].length;
  }
  return out;
}

/** A text node of a typeset line cut into text and digits: `parts[1]`, `parts[3]`, … are digits. */
interface Cut {
  readonly node: Text;
  readonly parts: string[];
}
/** One piece of a shown number: part `part` of cut `cut`. */
interface Piece {
  readonly cut: Cut;
  readonly part: number;
}

/**
 * Where a number typeset positive puts a minus it takes later, just before its first digits. In the
 * HTML, in the same text node: KaTeX sets a unary minus as an ordinary symbol beside its digits with
 * no space between, so `−0.25` in one node looks the same. In the MathML, in an `<mo>` before the
 * `<mn>`, as KaTeX writes it (made the first time the number turns negative, then kept).
 */
interface SignSlot {
  readonly piece: Piece;
  readonly mathml: boolean;
  mo: Text | null;
}

/** Where a typeset line shows its numbers: the pieces of each, in the HTML and the MathML. */
export interface NumberSlots {
  readonly skeleton: string;
  /** The numbers as the TeX has them now (with their signs). */
  readonly numbers: string[];
  /** Per number, its runs of pieces: the HTML's, then the MathML's. */
  readonly runs: readonly (readonly (readonly Piece[])[])[];
  /** Per number that was negative when typeset, the text nodes of its minus sign (HTML, MathML). */
  readonly minus: readonly (readonly Text[])[];
  /** Per number that was positive when typeset, where a minus it takes goes (HTML, MathML). */
  readonly plus: readonly (readonly SignSlot[])[];
  readonly annotation: Text | null;
}

/** The digit runs of the text under `root` (the MathML's TeX annotation left out), in order. */
function pieces(root: Element | null): Piece[] {
  const out: Piece[] = [];
  if (!root) return out;
  const walker = root.ownerDocument.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode() as Text | null; n; n = walker.nextNode() as Text | null) {
    if (n.parentElement?.localName === 'annotation' || !/\d/.test(n.data)) continue;
    const parts = n.data.split(/([\d.]+)/);
    const cut = { node: n, parts };
    for (let i = 1; i < parts.length; i += 2) out.push({ cut, part: i });
  }
  return out;
}
const textOf = (p: Piece): string => p.cut.parts[p.part];

/**
 * The number slots of `el`, just typeset from `tex` by `typeset` (which is called once more, on a
 * detached element, for the probe copy). Null when the line shows no number or its numbers cannot be
 * told apart for sure: such a line is typeset again when it changes.
 */
export function numberSlots(
  el: HTMLElement,
  tex: string,
  typeset: (into: HTMLElement, tex: string) => void,
): NumberSlots | null {
  const { skeleton, numbers } = splitNumbers(tex);
  if (numbers.length === 0) return null;
  const probe = probeNumbers(tex);
  const scratch = el.ownerDocument.createElement('div');
  typeset(scratch, probe.tex);
  const runsOf: Piece[][][] = numbers.map(() => []);
  const minus: Text[][] = numbers.map(() => []);
  const plus: SignSlot[][] = numbers.map(() => []);
  for (const part of ['.katex-html', '.katex-mathml']) {
    const runs = groupRuns(pieces(scratch.querySelector(part)).map(textOf), probe.probes);
    // The line itself has the probe's structure: the same pieces, now spelling the real numbers.
    const root = el.querySelector(part);
    const real = pieces(root);
    if (!root || !runs || real.length !== runs.reduce((n, r) => n + r.length, 0)) return null;
    const walker = el.ownerDocument.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let k = 0; k < runs.length; k++) {
      const got = runs[k].map((i) => real[i]);
      if (got.map(textOf).join('') !== digitsOf(numbers[k])) return null;
      runsOf[k].push(got);
      if (numbers[k][0] !== '-') {
        // Its minus, if it takes one, goes just before its first digits.
        const mathml = part === '.katex-mathml';
        const first = got[0];
        if (first.part === 1 && first.cut.parts[0] === '')
          if (!mathml || first.cut.node.parentElement?.localName === 'mn')
            plus[k].push({ piece: first, mathml, mo: null });
        continue;
      }
      // A negative number's minus is the text just before its digits.
      walker.currentNode = got[0].cut.node;
      const before = walker.previousNode();
      if (
        got[0].part !== 1 ||
        got[0].cut.parts[0] !== '' ||
        !(before instanceof Text) ||
        before.data !== MINUS
      )
        return null;
      minus[k].push(before);
    }
  }
  const ann = el.querySelector('annotation')?.firstChild;
  return {
    skeleton,
    numbers: [...numbers],
    runs: runsOf,
    minus,
    plus,
    annotation: ann instanceof Text ? ann : null,
  };
}

/** Writes or takes away the minus of a number typeset positive (see SignSlot). */
function setSign(slot: SignSlot, negative: boolean): void {
  const { piece } = slot;
  if (!slot.mathml) {
    piece.cut.parts[piece.part - 1] = negative ? MINUS : '';
    piece.cut.node.data = joined(piece.cut.parts);
    return;
  }
  if (!slot.mo && negative) {
    const mn = piece.cut.node.parentElement!;
    const mo = mn.ownerDocument.createElementNS(mn.namespaceURI, 'mo');
    slot.mo = mo.appendChild(mn.ownerDocument.createTextNode(''));
    mn.before(mo);
  }
  if (slot.mo) slot.mo.data = negative ? MINUS : '';
}

/** A text node's text from its parts (most are one number alone, or with a sign slot before it). */
function joined(parts: readonly string[]): string {
  if (parts.length === 3) return parts[0] + parts[1] + parts[2];
  let out = '';
  for (let i = 0; i < parts.length; i++) out += parts[i];
  return out;
}

/** Writes a number's digits into its run of pieces; false when they do not fit (see distribute). */
function writeRun(run: readonly Piece[], value: string): boolean {
  if (run.length === 1) {
    const { cut, part } = run[0];
    cut.parts[part] = value;
    cut.node.data = joined(cut.parts);
    return true;
  }
  const parts = distribute(value, run.map(textOf));
  if (!parts) return false;
  for (let i = 0; i < run.length; i++) {
    run[i].cut.parts[run[i].part] = parts[i];
    run[i].cut.node.data = joined(run[i].cut.parts);
  }
  return true;
}

/**
 * Writes the numbers of `tex` into a line typeset earlier. False when `tex` has another shape than
 * the slots' line (or a number too short for its pieces): the caller typesets it again, which also
 * replaces whatever was half written. Makes no string but the numbers that changed.
 */
export function patchNumbers(slots: NumberSlots, tex: string): boolean {
  const n = scan(tex);
  if (n !== slots.numbers.length || !hasSkeleton(tex, n, slots.skeleton)) return false;
  for (let k = 0; k < n; k++) {
    const start = spans[2 * k];
    const end = spans[2 * k + 1];
    if (spells(tex, start, end, slots.numbers[k])) continue;
    const number = tex.slice(start, end);
    // A sign that changes: the typeset minus is emptied or filled again; a number typeset positive
    // gets its minus written just before its digits (and taken away again).
    const negative = number.charCodeAt(0) === 45;
    const minus = slots.minus[k];
    const plus = slots.plus[k];
    // (A number typeset positive whose digits do not start a text node has nowhere for a minus.)
    if (negative && minus.length === 0 && plus.length !== slots.runs[k].length) return false;
    for (let i = 0; i < minus.length; i++) minus[i].data = negative ? MINUS : '';
    for (let i = 0; i < plus.length; i++) setSign(plus[i], negative);
    const value = digitsOf(number);
    const runs = slots.runs[k];
    for (let r = 0; r < runs.length; r++) if (!writeRun(runs[r], value)) return false;
    slots.numbers[k] = number;
  }
  if (slots.annotation) slots.annotation.data = tex;
  return true;
}
