/**
 * The en/es text catalogues: every scene's `strings.json` and the shell's `i18n.json`,
 * `dialogs.json` and `notices.json`. Each is data, a translator's file: tables of `{ "en", "es" }`
 * entries (a table may group entries in nested tables or in a list of paragraphs). Every entry has
 * exactly the two languages, both non-empty strings with the same `{slot}`s and the same leading and
 * trailing space, and no HTML-looking markup (the page sets them as text). Every table is read by
 * the module beside the file, the only module that imports it.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { basename, dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(__dirname, '../..');
const SRC = join(ROOT, 'src');

const FILES = import.meta.glob<unknown>(
  ['../../src/scenes/*/strings.json', '../../src/app/{i18n,dialogs,notices}.json'],
  { eager: true, import: 'default' },
);
/** The catalogues by their path from the repository root. */
const CATALOGUES = new Map(
  Object.entries(FILES).map(([path, data]) => [
    relative(ROOT, resolve(__dirname, path)).split('\\').join('/'),
    data,
  ]),
);

/** The `{slot}` names of a template (the syntax of `fill`, src/kit/format.ts), sorted. */
const slots = (s: string): string[] => (s.match(/\{\w+\}/g) ?? []).sort();
/** A tag, a closing tag, a comment or a character reference: text set as text would show it raw. */
const MARKUP = /<[/!?a-zA-Z]|&(#\d+|#x[0-9a-fA-F]+|[a-zA-Z]+);/;

/** What is wrong with one catalogue, as `path: problem` lines (none when it is right). */
export function catalogueProblems(data: unknown): string[] {
  const out: string[] = [];
  const isObject = (v: unknown): v is Record<string, unknown> =>
    typeof v === 'object' && v !== null && !Array.isArray(v);
  const entry = (path: string, v: Record<string, unknown>): void => {
    const keys = Object.keys(v).sort();
    if (keys.join() !== 'en,es') out.push(`${path}: has the keys ${keys.join(', ')}, not exactly en, es`);
    const { en, es } = v;
    if (typeof en !== 'string' || typeof es !== 'string') {
      out.push(`${path}: en and es must both be strings`);
      return;
    }
    if (!en.trim() || !es.trim()) {
      out.push(`${path}: an empty language`);
      return;
    }
    if (slots(en).join() !== slots(es).join())
      out.push(
        `${path}: slots ${slots(en).join(' ') || '(none)'} in en, ${slots(es).join(' ') || '(none)'} in es`,
      );
    const stray = (s: string): boolean => /[{}]/.test(s.replace(/\{\w+\}/g, ''));
    if (stray(en) || stray(es)) out.push(`${path}: a brace that is not part of a {slot}`);
    if (MARKUP.test(en) || MARKUP.test(es)) out.push(`${path}: HTML-looking markup`);
    if (/^\s/.test(en) !== /^\s/.test(es) || /\s$/.test(en) !== /\s$/.test(es))
      out.push(`${path}: leading or trailing space in one language only`);
  };
  const node = (path: string, v: unknown): void => {
    if (isObject(v) && ('en' in v || 'es' in v)) entry(path, v);
    else if (Array.isArray(v) || isObject(v)) {
      const items = Array.isArray(v) ? v.map((x, i) => [String(i), x] as const) : Object.entries(v);
      if (items.length === 0) out.push(`${path}: an empty table`);
      for (const [k, x] of items) node(`${path}.${k}`, x);
    } else out.push(`${path}: ${JSON.stringify(v)} is neither an {en, es} entry nor a table`);
  };
  if (!isObject(data)) return ['(top): a catalogue is an object of named tables'];
  if (Object.keys(data).length === 0) out.push('(top): no tables');
  for (const [name, table] of Object.entries(data)) {
    if (isObject(table) && ('en' in table || 'es' in table))
      out.push(`${name}: a table, not a single entry, belongs at the top`);
    else node(name, table);
  }
  return out;
}

describe('the catalogue checker', () => {
  it('passes a good catalogue and names each kind of broken entry', () => {
    const good = {
      A: { x: { en: 'Turn {deg}° about {axis}.', es: 'Giro de {deg}° en torno a {axis}.' } },
      B: [{ en: ' One.', es: ' Uno.' }],
      C: { group: { y: { en: 'q₀ < 0, φ > 90°, x < y', es: 'q₀ < 0, φ > 90°, x < y' } } },
    };
    expect(catalogueProblems(good)).toEqual([]);
    const bad = (table: unknown): string[] => catalogueProblems({ T: { k: table } });
    expect(bad({ en: 'a', es: 'b', fr: 'c' })).toEqual(['T.k: has the keys en, es, fr, not exactly en, es']);
    expect(bad({ en: 'a', sp: 'b' })[0]).toMatch(/not exactly en, es/);
    expect(bad({ en: 'a', es: 2 })).toEqual(['T.k: en and es must both be strings']);
    expect(bad({ en: 'a', es: '  ' })).toEqual(['T.k: an empty language']);
    expect(bad({ en: '{deg}°', es: '{grados}°' })).toEqual(['T.k: slots {deg} in en, {grados} in es']);
    expect(bad({ en: '{deg}°', es: '°' })).toEqual(['T.k: slots {deg} in en, (none) in es']);
    expect(bad({ en: '{deg°', es: '{deg°' })).toEqual(['T.k: a brace that is not part of a {slot}']);
    expect(bad({ en: 'a <b>bold</b> word', es: 'una palabra' })).toEqual(['T.k: HTML-looking markup']);
    expect(bad({ en: 'a&nbsp;b', es: 'a b' })).toEqual(['T.k: HTML-looking markup']);
    expect(bad({ en: ' Near.', es: 'Cerca.' })).toEqual([
      'T.k: leading or trailing space in one language only',
    ]);
    expect(bad('just a string')[0]).toMatch(/neither an \{en, es\} entry nor a table/);
    expect(bad({})).toEqual(['T.k: an empty table']);
    expect(catalogueProblems({ T: { en: 'a', es: 'b' } })[0]).toMatch(/not a single entry/);
    expect(catalogueProblems([])).toHaveLength(1);
  });
});

const sceneIds = readdirSync(join(SRC, 'scenes'))
  .filter((n) => statSync(join(SRC, 'scenes', n)).isDirectory())
  .sort();

function walkTs(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...walkTs(path));
    else if (/\.ts$/.test(name)) out.push(path);
  }
  return out;
}

describe('every catalogue', () => {
  it('is found: each scene’s strings.json and the shell’s i18n, dialogs and notices', () => {
    const expected = [
      ...sceneIds.map((id) => `src/scenes/${id}/strings.json`),
      'src/app/i18n.json',
      'src/app/dialogs.json',
      'src/app/notices.json',
    ].sort();
    expect([...CATALOGUES.keys()].sort()).toEqual(expected);
  });

  for (const [file, data] of CATALOGUES) {
    it(`${file}: every entry is exactly { en, es }, both non-empty text with the same {slot}s`, () => {
      const problems = catalogueProblems(data);
      expect(problems, `${file}:\n${problems.join('\n')}`).toEqual([]);
    });

    it(`${file}: every table is read by ${basename(file, '.json')}.ts beside it, the only importer`, () => {
      const module = join(ROOT, dirname(file), `${basename(file, '.json')}.ts`);
      expect(existsSync(module), `${module} exists`).toBe(true);
      const source = readFileSync(module, 'utf8');
      // The default import with its attribute: the form both Vite and Node (the browser tests'
      // runner imports scene modules) accept; Node gives a JSON module no named exports.
      expect(source).toMatch(
        new RegExp(`import strings from '\\./${basename(file)}' with \\{ type: 'json' \\};`),
      );
      const unread = Object.keys(data as object).filter((t) => !source.includes(`strings.${t}`));
      expect(unread, `tables of ${file} that ${basename(module)} never reads`).toEqual([]);
      const importers = walkTs(SRC)
        .filter((f) =>
          [...readFileSync(f, 'utf8').matchAll(/from '([^']+\.json)'/g)].some(
            (m) => resolve(dirname(f), m[1]) === join(ROOT, file),
          ),
        )
        .map((f) => relative(ROOT, f).split('\\').join('/'));
      expect(importers, `the modules that import ${file}`).toEqual([`${dirname(file)}/${basename(module)}`]);
    });
  }
});
