/**
 * applyColorVariables (src/render/colors.ts) on a stand-in element and document: every token's
 * `--c-<token>` (text shade) and `--c-<token>-line` for the element's theme, and one stylesheet that
 * gives KaTeX's inline `color:<token value>` (tex.ts `colored`) the token's variable, added once.
 */
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import {
  applyColorVariables,
  COLORS,
  colorFor,
  cssColor,
  MATERIAL_COLORS,
  type ColorToken,
} from '../../src/render/colors';

function fakeDocument() {
  const byId = new Map<string, { id: string; textContent: string }>();
  const head = { append: (s: { id: string; textContent: string }) => byId.set(s.id, s) };
  return {
    head,
    byId,
    getElementById: (id: string) => byId.get(id) ?? null,
    createElement: () => ({ id: '', textContent: '' }),
  };
}

function fakeElement(doc: ReturnType<typeof fakeDocument>, theme: string) {
  const props = new Map<string, string>();
  return {
    props,
    ownerDocument: doc,
    dataset: { theme },
    style: { setProperty: (k: string, v: string) => props.set(k, v) },
  };
}

describe('applyColorVariables', () => {
  it('writes every token’s text and line shade for the theme, and the KaTeX colour rules once', () => {
    const doc = fakeDocument();
    const el = fakeElement(doc, 'projector');
    applyColorVariables(el as unknown as HTMLElement);
    applyColorVariables(fakeElement(doc, 'light') as unknown as HTMLElement);
    expect(doc.byId.size).toBe(1);
    for (const t of Object.keys(COLORS) as ColorToken[]) {
      expect(el.props.get(`--c-${t}`), t).toBe(colorFor(t, 'projector', 'text'));
      expect(el.props.get(`--c-${t}-line`), t).toBe(colorFor(t, 'projector', 'line'));
    }
    const css = doc.byId.get('qlab-tex-colors')!.textContent;
    // What KaTeX writes for \textcolor{<value>} is what the rule looks for.
    const html = katex.renderToString(`\\textcolor{${COLORS.nlerp}}{x}`, { trust: false });
    const inline = /style="(color:[^;"]+)/.exec(html)![1];
    expect(css).toContain(`[style*="${inline}"]{color:var(--c-nlerp)!important}`);
    for (const t of Object.keys(COLORS) as ColorToken[])
      expect(css, t).toContain(`[style*="color:${COLORS[t]}"]{color:var(--c-${t})!important}`);
  });

  it('cssColor names a token’s value by its variable (text or line) and leaves other colours alone', () => {
    for (const t of Object.keys(COLORS) as ColorToken[]) {
      expect(cssColor(COLORS[t])).toBe(`var(--c-${t})`);
      expect(cssColor(COLORS[t], 'line')).toBe(`var(--c-${t}-line)`);
    }
    expect(cssColor(MATERIAL_COLORS.metal)).toBe(MATERIAL_COLORS.metal);
    expect(cssColor('currentColor', 'line')).toBe('currentColor');
  });
});
