/**
 * The practice core's place in the house: pure TypeScript (no three.js, no KaTeX, the DOM only in
 * files named *-dom.ts), exercises that import only src/math and src/practice (so each can move
 * beside its scene), nothing of the shell or the scenes, and out of the first load (no import of
 * src/practice from the shell or a scene's index.ts). Its catalogue has en and es for every entry,
 * with the same slots.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import strings from '../../src/practice/strings.json';

const ROOT = resolve(__dirname, '../..');
const PRACTICE = join(ROOT, 'src/practice');

function walk(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? walk(p) : p.endsWith('.ts') ? [p] : [];
  });
}
function imports(file: string): string[] {
  const src = ts.createSourceFile(file, readFileSync(file, 'utf8'), ts.ScriptTarget.Latest, false);
  const out: string[] = [];
  const visit = (n: ts.Node): void => {
    if (
      (ts.isImportDeclaration(n) || ts.isExportDeclaration(n)) &&
      n.moduleSpecifier &&
      ts.isStringLiteral(n.moduleSpecifier)
    )
      out.push(n.moduleSpecifier.text);
    else if (
      ts.isCallExpression(n) &&
      n.expression.kind === ts.SyntaxKind.ImportKeyword &&
      ts.isStringLiteralLike(n.arguments[0])
    )
      out.push(n.arguments[0].text);
    ts.forEachChild(n, visit);
  };
  visit(src);
  return out;
}
const rel = (p: string): string => relative(ROOT, p).split('\\').join('/');
const target = (file: string, spec: string): string =>
  spec.startsWith('.') ? rel(resolve(dirname(file), spec)) : spec;

describe('src/practice', () => {
  const files = walk(PRACTICE);

  it('imports no three.js, no KaTeX, no shell and no scene code', () => {
    for (const f of files)
      for (const s of imports(f)) {
        const t = target(f, s);
        expect(t, rel(f)).not.toMatch(/^(three|katex)(\/|$)|^src\/(app|scenes|render\/(?!colors))/);
      }
  });

  it('touches the DOM only in *-dom.ts files', () => {
    for (const f of files.filter((p) => !p.endsWith('-dom.ts'))) {
      const code = readFileSync(f, 'utf8').replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, '');
      expect(code, rel(f)).not.toMatch(/\b(window|document|localStorage|navigator|location)\s*[.[]/);
    }
  });

  it('exercises import only src/math and src/practice', () => {
    for (const f of files.filter((p) => p.includes('/exercises/')))
      for (const s of imports(f)) expect(target(f, s), rel(f)).toMatch(/^src\/(math|practice)\//);
  });

  it('stays out of the first load: neither the shell nor a scene index imports it', () => {
    const first = [
      ...walk(join(ROOT, 'src/app')),
      ...readdirSync(join(ROOT, 'src/scenes')).map((id) => join(ROOT, 'src/scenes', id, 'index.ts')),
      join(ROOT, 'src/main.ts'),
    ];
    for (const f of first)
      for (const s of imports(f)) expect(target(f, s), rel(f)).not.toMatch(/^src\/practice/);
  });

  it('keeps every file under 450 lines', () => {
    for (const f of files)
      expect(readFileSync(f, 'utf8').split('\n').length, rel(f)).toBeLessThanOrEqual(450);
  });

  it('has en and es for every catalogue entry, with the same slots', () => {
    const slots = (s: string): string => (s.match(/\{\w+\}/g) ?? []).sort().join();
    for (const [table, entries] of Object.entries(strings))
      for (const [key, t] of Object.entries(entries as Record<string, { en: string; es: string }>)) {
        expect(Object.keys(t).sort(), `${table}.${key}`).toEqual(['en', 'es']);
        expect(t.en.trim() && t.es.trim(), `${table}.${key}`).toBeTruthy();
        expect(slots(t.en), `${table}.${key}`).toBe(slots(t.es));
        expect(/[{}]/.test(t.en.replace(/\{\w+\}/g, '')), `${table}.${key}: a stray brace`).toBe(false);
      }
  });
});
