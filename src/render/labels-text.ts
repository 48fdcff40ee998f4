/**
 * The text of a 3D label (src/render/labels.ts): real subscripts, superscripts and symbols instead
 * of raw TeX (`q_s`, `S_{n_1}`, `\\theta`), written as text nodes and <sub>/<sup>, never as HTML.
 */
export interface LabelSegment {
  readonly kind: 'text' | 'sub' | 'sup';
  readonly text: string;
}

/** TeX commands a label may carry, and what they become (`mathrm`, `text`... just go). */
const TEX_SYMBOLS: Readonly<Record<string, string>> = Object.fromEntries(
  'alpha=α beta=β gamma=γ delta=δ varepsilon=ε epsilon=ε theta=θ lambda=λ mu=μ pi=π sigma=σ tau=τ phi=φ varphi=φ psi=ψ omega=ω Omega=Ω cdot=· circ=∘ times=× infty=∞ to=→ pm=± approx=≈ ne=≠ neq=≠ le=≤ ge=≥ mathbb= mathrm= text= operatorname='
    .split(' ')
    .map((kv) => kv.split('=') as [string, string]),
);

/** Replaces TeX commands by their symbols (unknown ones lose their backslash). */
function symbols(text: string): string {
  return text
    .replace(/\\([A-Za-z]+)\s?/g, (_, name: string) => TEX_SYMBOLS[name] ?? name)
    .replace(/[{}\\]/g, '');
}

/**
 * Splits a label's text into plain runs, subscripts and superscripts: `q_s` -> q, sub s; `S_{n_2}`
 * -> S, sub n2 (nested marks flatten); `-q_f` -> −q, sub f (a leading hyphen is a minus). Text with no
 * `_`, `^` or `\` comes back as one run.
 */
export function parseLabelText(text: string): LabelSegment[] {
  if (!/[_^\\]/.test(text)) return [{ kind: 'text', text: text.replace(/^-(?=\S)/, '−') }];
  const out: LabelSegment[] = [];
  let plain = '';
  let i = 0;
  const push = (kind: LabelSegment['kind'], s: string): void => {
    if (s) out.push({ kind, text: s });
  };
  while (i < text.length) {
    const c = text[i];
    if ((c === '_' || c === '^') && i + 1 < text.length) {
      let arg: string;
      if (text[i + 1] === '{') {
        let depth = 1;
        let j = i + 2;
        while (j < text.length && depth > 0) {
          if (text[j] === '{') depth++;
          else if (text[j] === '}') depth--;
          j++;
        }
        arg = text.slice(i + 2, j - 1);
        i = j;
      } else if (text[i + 1] === '\\') {
        const m = /^\\[A-Za-z]+/.exec(text.slice(i + 1));
        arg = m ? m[0] : '\\';
        i += 1 + arg.length;
      } else {
        arg = text[i + 1];
        i += 2;
      }
      push('text', symbols(plain));
      plain = '';
      push(c === '_' ? 'sub' : 'sup', symbols(arg.replace(/[_^]/g, '')));
    } else {
      plain += c;
      i++;
    }
  }
  push('text', symbols(plain));
  if (out.length > 0 && out[0].kind === 'text')
    out[0] = { kind: 'text', text: out[0].text.replace(/^-(?=\S)/, '−') };
  return out;
}

/** Writes a label's text into an element: text nodes and <sub>/<sup>, never HTML. */
export function writeLabelText(el: HTMLElement, text: string): void {
  const parts = parseLabelText(text);
  if (parts.length === 1 && parts[0].kind === 'text') {
    if (el.textContent !== parts[0].text || el.childElementCount > 0) el.textContent = parts[0].text;
    return;
  }
  el.replaceChildren(
    ...parts.map((p) => {
      if (p.kind === 'text') return document.createTextNode(p.text);
      const s = document.createElement(p.kind);
      s.textContent = p.text;
      return s;
    }),
  );
}
