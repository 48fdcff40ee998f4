/**
 * The house's floor plan, held by a test: no import cycle anywhere in src/ (static, type-only and
 * dynamic imports all count); every scene folder has the same shape, the same names inside (each
 * view.ts exports `createView` and a type `View`, each panel.ts `createPanel` and `Panel`, extra
 * files say which part they belong to) and its scene.ts exports exactly the contract; the kit,
 * render and the scenes import nothing of the shell (src/app); no file in src/ is over 450 lines and
 * no function over 150 (its inner functions counted in); docs/architecture.md names every folder of
 * src/; and the repository stands alone (nothing cites the lecture's private notes file or a folder
 * outside the repository). Imports and exports are read with the TypeScript parser, so comments and
 * strings do not count.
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

/** The files every scene folder has (docs/architecture.md). */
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

/** The names a module exports as types (interfaces, type aliases, `export type { … }`). */
function typeExports(source: ts.SourceFile): string[] {
  const names: string[] = [];
  const exported = (n: ts.Node): boolean =>
    ts.canHaveModifiers(n) && (ts.getModifiers(n) ?? []).some((m) => m.kind === ts.SyntaxKind.ExportKeyword);
  for (const st of source.statements) {
    if ((ts.isInterfaceDeclaration(st) || ts.isTypeAliasDeclaration(st)) && exported(st))
      names.push(st.name.text);
    else if ((ts.isClassDeclaration(st) || ts.isEnumDeclaration(st)) && exported(st) && st.name)
      names.push(st.name.text);
    else if (ts.isExportDeclaration(st) && st.exportClause && ts.isNamedExports(st.exportClause))
      for (const el of st.exportClause.elements) if (st.isTypeOnly || el.isTypeOnly) names.push(el.name.text);
  }
  return names.sort();
}

/** The part an extra file of a scene belongs to, said by its name's prefix. */
const EXTRA_FILE = /^(view|panel|model|derivation)-[a-z0-9]+(?:-[a-z0-9]+)*\.(ts|css|json)$/;
/** Names that meant different things in different scenes. */
const BANNED_SCENE_FILES = ['rig.ts', 'plot.ts', 'plots.ts'];

describe('the same names in every scene', () => {
  for (const id of sceneIds) {
    const dir = join(SCENES_DIR, id);
    it(`src/scenes/${id}: view.ts exports createView and View, panel.ts createPanel and Panel`, () => {
      const found: string[] = [];
      for (const [file, factory, type] of [
        ['view.ts', 'createView', 'View'],
        ['panel.ts', 'createPanel', 'Panel'],
      ] as const) {
        const path = join(dir, file);
        if (!existsSync(path)) continue;
        const src = parse(path);
        if (!valueExports(src).includes(factory)) found.push(`${file} does not export ${factory}`);
        if (!typeExports(src).includes(type)) found.push(`${file} does not export a type ${type}`);
      }
      expect(found, `src/scenes/${id}`).toEqual([]);
    });
    it(`src/scenes/${id}: every extra file is named view-…, panel-…, model-… or derivation-…; no rig.ts, plot.ts, plots.ts`, () => {
      const standard = new Set([...SCENE_FILES, `${id}.css`]);
      const odd = readdirSync(dir)
        .filter((f) => statSync(join(dir, f)).isFile() && !standard.has(f))
        .filter((f) => BANNED_SCENE_FILES.includes(f) || !EXTRA_FILE.test(f));
      expect(odd, `src/scenes/${id}: files not named for their part`).toEqual([]);
    });
  }
});

describe('the kit apart from the shell', () => {
  it('nothing in src/kit, src/render or src/scenes imports src/app (static, type-only or dynamic)', () => {
    const APP = join(SRC, 'app');
    const found: string[] = [];
    for (const layer of ['kit', 'render', 'scenes'])
      for (const file of walk(join(SRC, layer), isTs))
        for (const spec of importsOf(parse(file))) {
          const to = resolveImport(file, spec);
          if (to && (to === APP || to.startsWith(`${APP}/`))) found.push(`${rel(file)} imports ${rel(to)}`);
        }
    expect(found, found.join('\n')).toEqual([]);
  });
});

/** Functions longer than `max` lines, each counted with the functions inside it (the outermost only). */
export function longFunctions(file: string, source: string, max: number): string[] {
  const sf = ts.createSourceFile(file, source, ts.ScriptTarget.Latest, true);
  const out: string[] = [];
  const nameOf = (n: ts.Node): string => {
    const named = (n as { name?: ts.Node }).name;
    if (named) return named.getText(sf);
    const p = n.parent;
    if (p && (ts.isVariableDeclaration(p) || ts.isPropertyAssignment(p) || ts.isPropertyDeclaration(p)))
      return p.name.getText(sf);
    return '(anonymous)';
  };
  const visit = (n: ts.Node): void => {
    if (ts.isFunctionLike(n) && (n as { body?: ts.Node }).body) {
      const first = sf.getLineAndCharacterOfPosition(n.getStart(sf)).line;
      const last = sf.getLineAndCharacterOfPosition(n.end).line;
      const lines = last - first + 1;
      if (lines > max) {
        out.push(`${file}:${first + 1} ${nameOf(n)}: ${lines} lines`);
        return; // its inner functions are counted in it
      }
    }
    ts.forEachChild(n, visit);
  };
  visit(sf);
  return out;
}

describe('functions of a size one can read', () => {
  it('the measure counts inner functions in their outer one and reports the outermost', () => {
    const inner = Array.from({ length: 8 }, (_, i) => `    const x${i} = ${i};`).join('\n');
    const src = `function outer() {\n  function inner() {\n${inner}\n  }\n  return inner;\n}\nconst arrow = () => 1;\n`;
    expect(longFunctions('a.ts', src, 10)).toEqual(['a.ts:1 outer: 13 lines']);
    expect(longFunctions('a.ts', src, 13)).toEqual([]);
  });
  it('no function in src/ is over 150 lines (inner functions included)', () => {
    const long = walk(SRC, isTs).flatMap((f) => longFunctions(rel(f), readFileSync(f, 'utf8'), 150));
    expect(long, `functions over 150 lines:\n${long.join('\n')}`).toEqual([]);
  });
});

describe('the code layout is written down', () => {
  it('docs/architecture.md names every folder of src/', () => {
    const doc = join(ROOT, 'docs', 'architecture.md');
    const text = existsSync(doc) ? readFileSync(doc, 'utf8') : '';
    const folders = foldersOf(SRC);
    const missing = folders.map(rel).filter((f) => !new RegExp(`(^|[^\\w/-])${f}(/|\\b)`).test(text));
    expect(existsSync(doc), 'docs/architecture.md exists').toBe(true);
    expect(missing, `folders docs/architecture.md does not name:\n${missing.join('\n')}`).toEqual([]);
  });
});

/** Every folder under `dir` (not `dir` itself), sorted. */
function foldersOf(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    if (name.startsWith('.') || name === 'node_modules') continue;
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(path, ...foldersOf(path));
  }
  return out.sort();
}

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
