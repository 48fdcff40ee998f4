/**
 * One home for every colour: no scene file and no shared three.js module carries a
 * literal colour outside src/render/colors.ts. A literal is a hex colour (#rgb, #rgba, #rrggbb,
 * #rrggbbaa), rgb()/rgba()/hsl()/hsla(), a numeric 0xRRGGBB, `new Color(r, g, b)`, or a named CSS
 * colour (red, white, gray…). TypeScript is read with its parser (strings, templates, numbers and
 * `new` expressions; comments do not count); CSS without its comments, in declaration values only.
 * `transparent`, `currentColor`, `inherit` and `var(--…)` are not colours of their own.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(__dirname, '../..');
const rel = (p: string): string => relative(ROOT, p).split('\\').join('/');

function walk(dir: string): string[] {
  if (!existsSync(dir)) return [];
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...walk(path));
    else out.push(path);
  }
  return out.sort();
}

/** CSS's named colours (CSS Color 4), lower case. */
const NAMED = new Set(
  (
    'aliceblue antiquewhite aqua aquamarine azure beige bisque black blanchedalmond blue blueviolet brown ' +
    'burlywood cadetblue chartreuse chocolate coral cornflowerblue cornsilk crimson cyan darkblue darkcyan ' +
    'darkgoldenrod darkgray darkgreen darkgrey darkkhaki darkmagenta darkolivegreen darkorange darkorchid ' +
    'darkred darksalmon darkseagreen darkslateblue darkslategray darkslategrey darkturquoise darkviolet ' +
    'deeppink deepskyblue dimgray dimgrey dodgerblue firebrick floralwhite forestgreen fuchsia gainsboro ' +
    'ghostwhite gold goldenrod gray green greenyellow grey honeydew hotpink indianred indigo ivory khaki ' +
    'lavender lavenderblush lawngreen lemonchiffon lightblue lightcoral lightcyan lightgoldenrodyellow ' +
    'lightgray lightgreen lightgrey lightpink lightsalmon lightseagreen lightskyblue lightslategray ' +
    'lightslategrey lightsteelblue lightyellow lime limegreen linen magenta maroon mediumaquamarine ' +
    'mediumblue mediumorchid mediumpurple mediumseagreen mediumslateblue mediumspringgreen ' +
    'mediumturquoise mediumvioletred midnightblue mintcream mistyrose moccasin navajowhite navy oldlace ' +
    'olive olivedrab orange orangered orchid palegoldenrod palegreen paleturquoise palevioletred ' +
    'papayawhip peachpuff peru pink plum powderblue purple rebeccapurple red rosybrown royalblue ' +
    'saddlebrown salmon sandybrown seagreen seashell sienna silver skyblue slateblue slategray slategrey ' +
    'snow springgreen steelblue tan teal thistle tomato turquoise violet wheat white whitesmoke yellow ' +
    'yellowgreen'
  ).split(' '),
);

const HEX = /(^|[^\w&-])#([0-9a-f]{3}|[0-9a-f]{4}|[0-9a-f]{6}|[0-9a-f]{8})(?![\w-])/i;
const FUNC = /\b(rgba?|hsla?|hwb|lab|lch|oklab|oklch)\s*\(/i;

/** What in a piece of text (a string literal, a CSS value) is a literal colour, or null. */
export function literalColorIn(text: string, named: 'whole' | 'words'): string | null {
  const hex = HEX.exec(text);
  if (hex) return `#${hex[2]}`;
  const fn = FUNC.exec(text);
  if (fn) return `${fn[1]}()`;
  const words = named === 'whole' ? [text.trim()] : text.replace(/var\([^)]*\)/g, ' ').split(/[^a-z]+/i);
  for (const w of words) if (NAMED.has(w.toLowerCase())) return w;
  return null;
}

/** The literal colours of a TypeScript file: `line: what` for each. */
export function literalColorsInTs(path: string, source: string): string[] {
  const file = ts.createSourceFile(path, source, ts.ScriptTarget.Latest, true);
  const found: string[] = [];
  const at = (node: ts.Node, what: string): void => {
    const { line } = file.getLineAndCharacterOfPosition(node.getStart(file));
    found.push(`${line + 1}: ${what}`);
  };
  const visit = (node: ts.Node): void => {
    if (
      ts.isStringLiteralLike(node) ||
      ts.isTemplateHead(node) ||
      ts.isTemplateMiddle(node) ||
      ts.isTemplateTail(node)
    ) {
      // A whole string that is a colour name ('gray'), or a colour anywhere in it ('#888', 'rgb(…)').
      const c = literalColorIn(node.text, 'whole');
      if (c) at(node, c);
    } else if (ts.isNumericLiteral(node) && /^0x[0-9a-f]{6}$/i.test(node.getText(file))) {
      at(node, node.getText(file));
    } else if (
      ts.isNewExpression(node) &&
      /(^|\.)Color$/.test(node.expression.getText(file)) &&
      (node.arguments?.length ?? 0) >= 3
    ) {
      at(node, `new Color(${node.arguments!.map((a) => a.getText(file)).join(', ')})`);
    }
    ts.forEachChild(node, visit);
  };
  visit(file);
  return found;
}

/** The literal colours of a CSS file (declaration values, comments left out). */
export function literalColorsInCss(source: string): string[] {
  const found: string[] = [];
  const text = source.replace(/\/\*[\s\S]*?\*\//g, (m) => m.replace(/[^\n]/g, ' '));
  const decl = /([a-z-]+)\s*:\s*([^;{}]+)[;}]/gi;
  for (let m = decl.exec(text); m; m = decl.exec(text)) {
    if (m[1].startsWith('--') || /^(font|content|grid-template-areas|animation|transition)/i.test(m[1]))
      continue;
    const c = literalColorIn(m[2], 'words');
    if (c) found.push(`${text.slice(0, m.index).split('\n').length}: ${m[1]}: ${c}`);
  }
  return found;
}

/**
 * The only literal colours allowed outside colors.ts: the viewport's white lights (light, not a
 * colour with a meaning) and the plane gizmo's hover glow (a grey emissive, no hue).
 */
const ALLOWED: Record<string, RegExp> = {
  'src/render/plane-gizmo.ts': /^\d+: 0x(000000|555555)$/i,
};

const SCANNED = [...walk(join(ROOT, 'src/scenes')), ...walk(join(ROOT, 'src/render'))].filter(
  (p) => /\.(ts|css)$/.test(p) && !p.endsWith('.d.ts') && rel(p) !== 'src/render/colors.ts',
);

describe('no literal colour outside src/render/colors.ts', () => {
  it('finds every kind of literal colour (the detector itself)', () => {
    const ts1 = [
      "const a = '#D55E00';",
      "el.style.color = 'gray';",
      'const b = 0x336699;',
      'const c = new THREE.Color(0.5, 0.5, 0.5);',
      'const d = `rgb(${r} 0 0)`;',
      "const e = 'hsl(120 50% 50%)';",
      'const f = `1px solid #fff`;',
    ].join('\n');
    expect(literalColorsInTs('x.ts', ts1)).toEqual([
      '1: #D55E00',
      '2: gray',
      '3: 0x336699',
      '4: new Color(0.5, 0.5, 0.5)',
      '5: rgb()',
      '6: hsl()',
      '7: #fff',
    ]);
    const clean = [
      '// #D55E00 in a comment, rgb(1, 2, 3) too',
      "import { COLORS } from '../../render/colors';",
      "const a = new THREE.Color(COLORS.i); const n = 0x10; const s = '#share-url';",
      "const t = 'the red arrow'; const u = 'currentColor'; const h = `#${id}`;",
    ].join('\n');
    expect(literalColorsInTs('y.ts', clean)).toEqual([]);
    const css = [
      '/* #123456 red */',
      '.a { color: var(--c-i); border: 1px solid currentColor; }',
      '.b { background: #000; }',
      '.c { box-shadow: 0 0 1rem rgb(0 0 0 / 0.4); }',
      '.d {',
      '  outline: 2px solid white;',
      '}',
      '#fade .e { color: var(--fg); }',
    ].join('\n');
    expect(literalColorsInCss(css)).toEqual([
      '3: background: #000',
      '4: box-shadow: rgb()',
      '6: outline: white',
    ]);
  });

  it('scans the scenes and src/render (ts and css)', () => {
    expect(SCANNED.filter((p) => p.endsWith('.css')).length).toBeGreaterThanOrEqual(6);
    expect(SCANNED.some((p) => rel(p) === 'src/scenes/algebra/view.ts')).toBe(true);
  });

  for (const path of SCANNED) {
    it(rel(path), () => {
      const source = readFileSync(path, 'utf8');
      const found = path.endsWith('.css') ? literalColorsInCss(source) : literalColorsInTs(path, source);
      const allowed = ALLOWED[rel(path)];
      expect(found.filter((f) => !allowed || !allowed.test(f))).toEqual([]);
    });
  }
});
