import fc from 'fast-check';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { distribute, groupRuns, probeNumbers, splitNumbers } from '../../src/app/tex-live';
import { matTex, num, quatIjkTex } from '../../src/kit/tex';

describe('splitNumbers', () => {
  it('finds the shown numbers, not colours or lengths', () => {
    const { skeleton, numbers } = splitNumbers(
      '\\textcolor{#D55E00}{\\theta} = 589.3^\\circ \\\\[4pt] \\hspace{0.5em} x_1 + 10^{3}',
    );
    expect(numbers).toEqual(['589.3', '1', '10', '3']);
    expect(skeleton).toBe('\\textcolor{#D55E00}{\\theta} = #^\\circ \\\\[4pt] \\hspace{0.5em} x_# + #^{#}');
  });
  it('two lines of one template differ only in their numbers, signs included', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -5, max: 5, noNaN: true }), { minLength: 9, maxLength: 9 }),
        (m) => {
          const a = splitNumbers(matTex(m, 3, 3));
          const b = splitNumbers(
            matTex(
              m.map((x) => -x),
              3,
              3,
            ),
          );
          // A unary minus belongs to its number: a sign that flips leaves the skeleton as it is.
          expect(a.skeleton).toBe(b.skeleton);
          expect(b.numbers).toEqual(m.map((x) => num(-x)));
        },
      ),
    );
  });
  it('is the regular expression it was written from (scanned by hand, the same numbers and skeleton)', () => {
    const NUMBER =
      /#[0-9A-Fa-f]{3,8}|(?:(?<=^|[=(,{&\s]|\\begin\{[a-z*]+\})-)?(?<![\d.])\d+(?:\.\d+)?(?![\d.]|\s*(?:pt|em|ex|mu|px|cm|mm|bp|in)\b)/g;
    const byRegex = (tex: string): { skeleton: string; numbers: string[] } => {
      const numbers: string[] = [];
      const skeleton = tex.replace(NUMBER, (m) => {
        if (m[0] === '#') return m;
        numbers.push(m);
        return '#';
      });
      return { skeleton, numbers };
    };
    const piece = fc.constantFrom(
      ...['0', '1', '25', '7', '.', '-', '=', '(', ',', '{', '}', '&', ' ', '\n', '\u00a0', '#'],
      ...['a', 'F', 'e', 'm', 'p', 't', 'x', 'in', 'pt', ' em', 'mux', '_', '^', '\\', '\\begin{pmatrix}'],
      ...['\\begin{a*}', '\\begin{}', 'begin{b}', '#D55E00', '#abc', '#12', '\\circ', '−'],
    );
    fc.assert(
      fc.property(fc.array(piece, { maxLength: 24 }), (pieces) => {
        const tex = pieces.join('');
        const got = splitNumbers(tex);
        const want = byRegex(tex);
        expect(got.numbers).toEqual(want.numbers);
        expect(got.skeleton).toBe(want.skeleton);
      }),
      { numRuns: 5000 },
    );
    for (const tex of [
      '#1234567890',
      '#abcdefab5',
      '-1 = -2',
      '\\begin{pmatrix}-1&-0.5\\end{pmatrix}',
      '2 in',
      '2 inch',
    ])
      expect(splitNumbers(tex)).toEqual(byRegex(tex));
  });
  it('a binary minus is not a sign', () => {
    expect(splitNumbers('x - 0.5 = -0.25').numbers).toEqual(['0.5', '-0.25']);
    expect(splitNumbers('a_0 - 1').numbers).toEqual(['0', '1']);
  });
});

describe('probeNumbers', () => {
  it('replaces each number by a probe no other number of the line spells', () => {
    const { tex, probes } = probeNumbers('q = ' + quatIjkTex([0.5, 0.5, 0.5, 0.5]));
    expect(new Set(probes).size).toBe(probes.length);
    expect(splitNumbers(tex).numbers).toEqual(probes);
  });
});

describe('groupRuns', () => {
  it('cuts pieces into the wanted strings', () => {
    expect(groupRuns(['589.', '3', '10'], ['589.3', '10'])).toEqual([[0, 1], [2]]);
    // In any order along the texts (a denominator before its numerator).
    expect(groupRuns(['70017', '7000', '7'], ['70007', '70017'])).toEqual([[1, 2], [0]]);
    expect(groupRuns(['2', '1'], ['12'])).toBeNull();
    expect(groupRuns(['1', '2', '3'], ['12'])).toBeNull();
    expect(groupRuns(['12'], ['1', '2'])).toBeNull();
    expect(groupRuns(['1', '1'], ['1', '1'])).toBeNull();
    // Every wanted string must be found.
    expect(groupRuns(['70007'], ['70007', '70017'])).toBeNull();
  });
  it('finds every number of KaTeX output, whatever order KaTeX lays them out in', () => {
    // A fraction sets its denominator first, a matrix goes by columns: probes still tell them apart.
    for (const tex of [
      '\\frac{1.5}{2.25} + \\theta = 589.3^\\circ',
      matTex([1, 2, 3, 4, 5, 6, 7, 8, 9], 3, 3),
      `q = ${quatIjkTex([0.1, -0.2, 0.3, -0.4])}`,
      // Negative numbers: the minus is typeset apart from the digits.
      matTex([1, -2, 3, -4.5, 5, 6, -7, 8, 9], 3, 3),
      '\\theta = -12.5^\\circ',
      // Unbraced sub- and superscripts take one digit: the probes must stay whole there.
      '1 + a_0 = 2,\\quad |\\mathbf x|^2 = 0.25,\\quad S^3',
      '\\begin{gathered}1 + a_0 = 2,\\quad |\\mathbf x|^2 = 0,\\quad 1 - a_0 = 0 \\\\ p(q) = \\frac{\\mathbf x\\,(1 - a_0)}{|\\mathbf x|^2} = (0,\\,0,\\,0)\\end{gathered}',
      '\\begin{gathered}p(q) = \\frac{\\mathbf x}{1 + a_0} = \\tan\\tfrac{\\theta}{4}\\,\\mathbf u \\\\ = \\frac{(0,\\,0,\\,0)}{2} = (0,\\,0,\\,0)\\end{gathered}',
    ]) {
      const { tex: probed, probes } = probeNumbers(tex);
      const html = katex.renderToString(probed, { output: 'html' });
      const texts = [...html.matchAll(/>([\d.]+)</g)].map((m) => m[1]);
      expect(groupRuns(texts, probes), tex).not.toBeNull();
      // The real line's digits in the same places spell its numbers in source order.
      const real = [...katex.renderToString(tex, { output: 'html' }).matchAll(/>([\d.]+)</g)].map(
        (m) => m[1],
      );
      const runs = groupRuns(texts, probes)!;
      expect(runs.map((run) => run.map((i) => real[i]).join(''))).toEqual(
        splitNumbers(tex).numbers.map((n) => n.replace(/^-/, '')),
      );
    }
  });
});

describe('distribute', () => {
  it('keeps the trailing pieces their length', () => {
    expect(distribute('600.1', ['589.', '3'])).toEqual(['600.', '1']);
    expect(distribute('7', ['12'])).toEqual(['7']);
    expect(distribute('5', ['1', '2'])).toBeNull();
  });
});
