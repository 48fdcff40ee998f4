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

/**
 * A TeX number literal, with its sign where the minus is unary (after `=`, `(`, `,`, `{`, `&`, a
 * space or `\begin{…}`: `= -0.5`, `(-0.07,\,`, a matrix's first entry), so that a number changing
 * sign changes only the number; colours (`#D55E00`) and lengths (`4pt`, `0.5em`) are not numbers.
 */
const NUMBER =
  /#[0-9A-Fa-f]{3,8}|(?:(?<=^|[=(,{&\s]|\\begin\{[a-z*]+\})-)?(?<![\d.])\d+(?:\.\d+)?(?![\d.]|\s*(?:pt|em|ex|mu|px|cm|mm|bp|in)\b)/g;
/** KaTeX's minus sign. */
const MINUS = '\u2212';
const digitsOf = (n: string): string => (n[0] === '-' ? n.slice(1) : n);

export interface TexNumbers {
  /** The TeX with every shown number replaced by `#`: two lines with one skeleton differ only in numbers. */
  readonly skeleton: string;
  readonly numbers: readonly string[];
}

/** The shown numbers of a TeX string, in source order, and what is left around them. */
export function splitNumbers(tex: string): TexNumbers {
  const numbers: string[] = [];
  const skeleton = tex.replace(NUMBER, (m) => {
    if (m[0] === '#') return m;
    numbers.push(m);
    return '#';
  });
  return { skeleton, numbers };
}

/**
 * The same TeX with the i-th number replaced by a probe that no other number of it spells: `7`, the
 * index in three digits, `7` (a last digit of its own, as KaTeX may set it apart, like `3` above);
 * braced where it stands for an unbraced sub- or superscript (`a_0`, `S^3`).
 */
export function probeNumbers(tex: string): { tex: string; probes: string[] } {
  const probes: string[] = [];
  const out = tex.replace(NUMBER, (m: string, at: number) => {
    if (m[0] === '#') return m;
    const p = `7${String(probes.length).padStart(3, '0')}7`;
    probes.push(p);
    // The sign stays (the probe has the line's structure); `a_0` takes one digit as its
    // subscript: the probe is braced to stay whole there.
    const sign = m[0] === '-' ? '-' : '';
    return tex[at - 1] === '_' || tex[at - 1] === '^' ? `{${sign}${p}}` : `${sign}${p}`;
  });
  return { tex: out, probes };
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
    piece.cut.node.data = piece.cut.parts.join('');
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

/**
 * Writes the numbers of `tex` into a line typeset earlier. False when `tex` has another shape than
 * the slots' line (or a number too short for its pieces): the caller typesets it again, which also
 * replaces whatever was half written.
 */
export function patchNumbers(slots: NumberSlots, tex: string): boolean {
  const { skeleton, numbers } = splitNumbers(tex);
  if (skeleton !== slots.skeleton || numbers.length !== slots.numbers.length) return false;
  for (let k = 0; k < numbers.length; k++) {
    if (numbers[k] === slots.numbers[k]) continue;
    // A sign that changes: the typeset minus is emptied or filled again; a number typeset positive
    // gets its minus written just before its digits (and taken away again).
    const negative = numbers[k][0] === '-';
    const typesetNegative = slots.minus[k].length > 0;
    // (A number typeset positive whose digits do not start a text node has nowhere for a minus.)
    if (negative && !typesetNegative && slots.plus[k].length !== slots.runs[k].length) return false;
    for (const m of slots.minus[k]) m.data = negative ? MINUS : '';
    for (const p of slots.plus[k]) setSign(p, negative);
    const value = digitsOf(numbers[k]);
    for (const run of slots.runs[k]) {
      const parts = distribute(value, run.map(textOf));
      if (!parts) return false;
      run.forEach((p, i) => {
        p.cut.parts[p.part] = parts[i];
        p.cut.node.data = p.cut.parts.join('');
      });
    }
    slots.numbers[k] = numbers[k];
  }
  if (slots.annotation) slots.annotation.data = tex;
  return true;
}
