/** The TeX helpers every derivation shares: the sine's name, gathered rows, words in a formula. */
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { gathered, sinTex, textTex } from '../../src/kit/tex';

const renders = (tex: string): string => katex.renderToString(tex, { throwOnError: true });

describe('kit/tex helpers', () => {
  it('the sine is sin in English and sen in Spanish, and both typeset', () => {
    expect(sinTex('en')).toBe('\\sin');
    expect(sinTex('es')).toBe('\\operatorname{sen}');
    expect(renders(`${sinTex('es')}\\theta`)).toContain('sen');
  });

  it('gathered puts each row on a line of its own', () => {
    const tex = gathered('a = 1', 'b = 2', 'c = 3');
    expect(tex).toBe('\\begin{gathered}a = 1 \\\\ b = 2 \\\\ c = 3\\end{gathered}');
    expect(() => renders(tex)).not.toThrow();
  });

  it('words in a formula come in the reader’s language, with TeX’s special characters escaped', () => {
    const t = { en: 'onto', es: 'sobreyectiva' };
    expect(textTex(t, 'en')).toBe('\\text{onto}');
    expect(textTex(t, 'es')).toBe('\\text{sobreyectiva}');
    const nasty = { en: '50% of {x} & $y_1 #2 ^~\\', es: '' };
    const tex = textTex(nasty, 'en');
    expect(() => renders(tex)).not.toThrow();
    const html = renders(tex);
    for (const ch of ['%', '{', '}', '&', '$', '#']) expect(html).toContain(ch === '&' ? '&amp;' : ch);
  });
});
