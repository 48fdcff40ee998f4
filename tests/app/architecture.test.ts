/**
 * The house's floor plan, held by a test (issue 10): no import cycle anywhere in src/ (static,
 * type-only and dynamic imports all count), every scene folder has the same shape and its
 * scene.ts exports exactly the contract, no file in src/ is over 450 lines, and the repository
 * stands alone (nothing cites the lecture's private notes file or a folder outside the repository).
 * Imports and exports are read with the TypeScript parser, so comments and strings do not count.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(__dirname, '../..');
const SRC = join(ROOT, 'src');

function walk(dir: string, keep: (path: string) => boolean = () => true): string[] {
  if (!existsSync(dir)) return [];
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    if (name === 'node_modules' || name.startsWith('.')) continue;
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...walk(path, keep));
    else if (keep(path)) out.push(path);
  }
  return out.sort();
}

const rel = (path: string): string => relative(ROOT, path).split('\\').join('/');
const isTs = (p: string): boolean => /\.tsx?$/.test(p) && !p.endsWith('.d.ts');

function parse(path: string): ts.SourceFile {
  return ts.createSourceFile(path, readFileSync(path, 'utf8'), ts.ScriptTarget.Latest, false);
}

/** Every module specifier a file imports: `import`, `import type`, `export … from`, `import('…')`. */
export function importsOf(source: ts.SourceFile): string[] {
  const out: string[] = [];
  const visit = (node: ts.Node): void => {
    if (
      (ts.isImportDeclaration(node) || ts.isExportDeclaration(node)) &&
      node.moduleSpecifier &&
      ts.isStringLiteral(node.moduleSpecifier)
    )
      out.push(node.moduleSpecifier.text);
    else if (
      ts.isCallExpression(node) &&
      node.expression.kind === ts.SyntaxKind.ImportKeyword &&
      node.arguments.length === 1 &&
      ts.isStringLiteralLike(node.arguments[0])
    )
      out.push(node.arguments[0].text);
    ts.forEachChild(node, visit);
  };
  visit(source);
  return out;
}

/** A relative specifier resolved to a source file (`./x`, `./x.ts`, `./x.js`, `./x/index.ts`); null otherwise. */
function resolveImport(from: string, spec: string): string | null {
  if (!spec.startsWith('.')) return null;
  const base = resolve(dirname(from), spec);
  const stem = base.replace(/\.(js|ts)$/, '');
  for (const c of [base, `${stem}.ts`, `${stem}.tsx`, join(base, 'index.ts')])
    if (existsSync(c) && statSync(c).isFile() && isTs(c)) return c;
  return null;
}

/** The import graph's cycles, each as a path `a -> b -> a` (one per strongly connected component). */
export function findCycles(graph: ReadonlyMap<string, readonly string[]>): string[][] {
  // Tarjan's strongly connected components; a component of two or more files (or a file that
  // imports itself) holds a cycle, which a DFS inside the component then names.
  let index = 0;
  const idx = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const on = new Set<string>();
  const comps: string[][] = [];
  const strong = (v: string): void => {
    idx.set(v, index);
    low.set(v, index++);
    stack.push(v);
    on.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!idx.has(w)) {
        strong(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v)!, idx.get(w)!));
    }
    if (low.get(v) === idx.get(v)) {
      const comp: string[] = [];
      let w: string;
      do {
        w = stack.pop()!;
        on.delete(w);
        comp.push(w);
      } while (w !== v);
      if (comp.length > 1 || (graph.get(v) ?? []).includes(v)) comps.push(comp);
    }
  };
  for (const v of [...graph.keys()].sort()) if (!idx.has(v)) strong(v);
  return comps.map((comp) => {
    const inComp = new Set(comp);
    const start = [...comp].sort()[0];
    // Shortest way back to the start inside the component (breadth first).
    const prev = new Map<string, string>();
    const queue = [start];
    const seen = new Set([start]);
    while (queue.length) {
      const v = queue.shift()!;
      for (const w of graph.get(v) ?? []) {
        if (!inComp.has(w)) continue;
        if (w === start) {
          const path = [v];
          while (path[0] !== start) path.unshift(prev.get(path[0])!);
          return [...path, start];
        }
        if (!seen.has(w)) {
          seen.add(w);
          prev.set(w, v);
          queue.push(w);
        }
      }
    }
    return [start, start];
  });
}

describe('import cycles', () => {
  it('the cycle finder names a cycle, and finds none in a tree', () => {
    const g = new Map([
      ['a', ['b']],
      ['b', ['c']],
      ['c', ['a', 'd']],
      ['d', []],
      ['e', ['e']],
    ]);
    expect(findCycles(g)).toEqual([
      ['a', 'b', 'c', 'a'],
      ['e', 'e'],
    ]);
    expect(
      findCycles(
        new Map([
          ['a', ['b', 'c']],
          ['b', ['c']],
          ['c', []],
        ]),
      ),
    ).toEqual([]);
  });

  it('src/ has none (static, type-only and dynamic imports all count)', () => {
    const graph = new Map<string, string[]>();
    for (const file of walk(SRC, isTs)) {
      const deps = importsOf(parse(file))
        .map((s) => resolveImport(file, s))
        .filter((p): p is string => p !== null);
      graph.set(rel(file), [...new Set(deps.map(rel))]);
    }
    expect(graph.size).toBeGreaterThan(20);
    const cycles = findCycles(graph).map((c) => c.join(' -> '));
    expect(cycles, `import cycles:\n${cycles.join('\n')}`).toEqual([]);
  }, 60_000);
});

/** The files every scene folder has (issue 10; the README's "Code layout"). */
const SCENE_FILES = [
  'index.ts',
  'params.ts',
  'model.ts',
  'derivation.ts',
  'describe.ts',
  'strings.ts',
  'strings.json',
  'view.ts',
  'panel.ts',
  'scene.ts',
];
const SCENE_EXPORTS = ['derivation', 'derive', 'describe', 'model', 'mount'];

/** The names a module exports as values (types and interfaces vanish at run time and are not counted). */
function valueExports(source: ts.SourceFile): string[] {
  const names: string[] = [];
  const exported = (n: ts.Node): boolean =>
    ts.canHaveModifiers(n) && (ts.getModifiers(n) ?? []).some((m) => m.kind === ts.SyntaxKind.ExportKeyword);
  for (const st of source.statements) {
    if (ts.isExportDeclaration(st)) {
      if (st.isTypeOnly) continue;
      if (!st.exportClause) names.push('*');
      else if (ts.isNamedExports(st.exportClause)) {
        for (const el of st.exportClause.elements) if (!el.isTypeOnly) names.push(el.name.text);
      } else names.push(`* as ${st.exportClause.name.text}`);
    } else if (ts.isExportAssignment(st)) names.push('default');
    else if (exported(st)) {
      const isDefault = (ts.getModifiers(st as ts.HasModifiers) ?? []).some(
        (m) => m.kind === ts.SyntaxKind.DefaultKeyword,
      );
      if (ts.isFunctionDeclaration(st) || ts.isClassDeclaration(st))
        names.push(isDefault ? 'default' : (st.name?.text ?? 'default'));
      else if (ts.isVariableStatement(st))
        for (const d of st.declarationList.declarations)
          names.push(ts.isIdentifier(d.name) ? d.name.text : d.name.getText(source));
      else if (ts.isEnumDeclaration(st)) names.push(st.name.text);
    }
  }
  return names.sort();
}

const SCENES_DIR = join(SRC, 'scenes');
const sceneIds = existsSync(SCENES_DIR)
  ? readdirSync(SCENES_DIR)
      .filter((n) => statSync(join(SCENES_DIR, n)).isDirectory())
      .sort()
  : [];

describe('every scene folder has the same shape', () => {
  it('there are scenes', () => {
    expect(sceneIds.length).toBeGreaterThanOrEqual(5);
  });
  for (const id of sceneIds) {
    it(`src/scenes/${id}: ${[...SCENE_FILES, `${id}.css`].join(', ')}; scene.ts exports ${SCENE_EXPORTS.join(', ')}`, () => {
      const dir = join(SCENES_DIR, id);
      const missing = [...SCENE_FILES, `${id}.css`].filter((f) => !existsSync(join(dir, f)));
      expect(missing, `src/scenes/${id} lacks`).toEqual([]);
      const exportsOf = valueExports(parse(join(dir, 'scene.ts')));
      expect(exportsOf, `src/scenes/${id}/scene.ts exports`).toEqual(SCENE_EXPORTS);
    });
  }
});

describe('small files', () => {
  it('no file in src/ is over 450 lines', () => {
    const long = walk(SRC)
      .map((f) => ({ file: rel(f), lines: readFileSync(f, 'utf8').split('\n').length }))
      .filter((x) => x.lines > 450)
      .map((x) => `${x.file}: ${x.lines} lines`);
    expect(long, `files over 450 lines:\n${long.join('\n')}`).toEqual([]);
  });
});

describe('the repository stands alone', () => {
  // Spelt in pieces so that this file does not cite them itself.
  const NOTES = new RegExp(`(?<![\\w-])${['notes', 'md'].join('\\.')}`);
  const SHARED = ['..', 'shared'].join('/');
  const TEXT = /\.(ts|tsx|js|mjs|cjs|json|md|css|html|txt|ya?ml|svg)$/;
  it('nothing in src/, tests/, README.md or docs/ cites the private notes file or a folder beside the repository', () => {
    const files = [
      ...walk(SRC, (p) => TEXT.test(p)),
      ...walk(join(ROOT, 'tests'), (p) => TEXT.test(p)),
      ...walk(join(ROOT, 'docs'), (p) => TEXT.test(p)),
      join(ROOT, 'README.md'),
    ];
    const found: string[] = [];
    for (const f of files) {
      readFileSync(f, 'utf8')
        .split('\n')
        .forEach((line, i) => {
          if (NOTES.test(line) || line.includes(SHARED))
            found.push(`${rel(f)}:${i + 1}: ${line.trim().slice(0, 100)}`);
        });
    }
    expect(found, `references outside the repository:\n${found.join('\n')}`).toEqual([]);
  });
});
