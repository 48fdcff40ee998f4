/**
 * What a student reads, for EVERY registered scene: each step, in English and Spanish,
 * with the defaults and with the step's preset. Every derivation line typesets in KaTeX
 * (throwOnError); in Spanish no English word stands inside `\text{...}` and sin is written sen; no
 * file, module or function name (src/…, *.ts, “notes”, toEuler, camelCase identifiers, foo()) appears
 * in student-visible text: the scene's title and summary, step titles, parameter labels and help,
 * derivation titles, notes and errata, the words inside the TeX, and the screen-reader sentence; and
 * that prose (everything but the TeX) holds no TeX command and no `{slot}` left unfilled.
 */
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { SCENES } from '../../src/app/registry';
import type {
  Lang,
  ParamSpec,
  ParamValue,
  SceneDefinition,
  SceneModule,
  SceneState,
  Text,
} from '../../src/kit/types';
import { defaultsOf, snapshotOf } from './helpers';

/** English words that must not stand inside \text{} in Spanish mode (none is also Spanish). */
const ENGLISH = [
  'the',
  'of',
  'and',
  'pure',
  'onto',
  'lock',
  'tie',
  'not',
  'flipped',
  'kept',
  'raw',
  'formula',
  'direct',
  'axis',
  'is',
  'with',
  'for',
  'from',
  'to',
  'where',
  'when',
  'if',
  'then',
  'only',
  'or',
  'on',
  'in',
  'at',
  'by',
  'as',
  'angle',
  'rotation',
  'plane',
  'lost',
  'finite',
  'exact',
  'inverse',
  'unit',
  'path',
  'shortest',
  'isometry',
  'reflection',
  'identity',
  'translation',
  'screw',
];

/** Names of files, modules and functions that a student has no use for. */
const CODE_NAMES: readonly RegExp[] = [
  /\bsrc\//,
  /\b[\w-]+\.(?:ts|js|mjs|md|css|json)\b/,
  /\bnotes\b/i,
  /\btoEuler\b/,
  /\breflectionsOf\b/,
  /\bfromAxisAngle\b/,
  /\bslerpF32\b/,
  /\b[a-z]+[A-Z][A-Za-z0-9]*\b/, // camelCase identifiers
  /\b[A-Za-z_]\w*\(\)/, // a call such as foo()
];

/** The contents of every \text{...} (and \textrm, \textbf, \textit, \textsf, \mbox) in a TeX string. */
function textGroups(tex: string): string[] {
  const out: string[] = [];
  const re = /\\(?:text(?:rm|bf|it|sf|normal)?|mbox)\s*\{/g;
  let m: RegExpExecArray | null;
  while ((m = re.exec(tex)) !== null) {
    let depth = 1;
    let j = m.index + m[0].length;
    const start = j;
    while (j < tex.length && depth > 0) {
      if (tex[j] === '\\') j++;
      else if (tex[j] === '{') depth++;
      else if (tex[j] === '}') depth--;
      j++;
    }
    out.push(tex.slice(start, j - 1));
  }
  return out;
}

/** The English words of the list found in a piece of text. */
function englishWords(s: string): string[] {
  const words = s.toLowerCase().match(/[a-záéíóúñü]+/g) ?? [];
  return words.filter((w) => ENGLISH.includes(w));
}

/** Prose is plain text: no TeX command and no `{slot}` left unfilled. */
const NOT_PROSE: readonly RegExp[] = [/\\[A-Za-z]+/, /\{[a-z][A-Za-z]*\}/];

function codeNames(s: string): string[] {
  return CODE_NAMES.filter((re) => re.test(s)).map((re) => `${re.source} in “${s}”`);
}

function notProse(s: string): string[] {
  return NOT_PROSE.filter((re) => re.test(s)).map((re) => `${re.source} in “${s}”`);
}

/** Every state a student can open with only `step` or by stepping: defaults, and the step's preset. */
function statesOf(def: SceneDefinition): SceneState[] {
  const defaults = defaultsOf(def.params as Readonly<Record<string, ParamSpec>>);
  const out: SceneState[] = [];
  def.steps.forEach((spec, i) => {
    for (const lang of ['en', 'es'] as const) {
      const base = { step: i + 1, lang, theme: 'light', reducedMotion: true, embed: false } as const;
      out.push({ params: defaults, ...base });
      if (spec.preset)
        out.push({ params: { ...defaults, ...spec.preset } as Record<string, ParamValue>, ...base });
    }
  });
  return out;
}

/** The texts of the definition a student sees (menu, step titles, controls), per language. */
function definitionTexts(def: SceneDefinition, lang: Lang): string[] {
  const texts: Text[] = [def.title, def.summary, ...def.steps.map((s) => s.title)];
  for (const spec of Object.values(def.params) as ParamSpec[]) {
    texts.push(spec.label);
    if (spec.help) texts.push(spec.help);
    if (spec.kind === 'enum' && spec.optionLabels) texts.push(...Object.values(spec.optionLabels));
  }
  return texts.map((t) => t[lang]);
}

describe.each(SCENES.map((def) => [def.id, def] as const))('student text of scene %s', (_id, def) => {
  it('every step’s derivation typesets in KaTeX, in both languages, with the defaults and the preset', async () => {
    const mod = (await def.load()) as SceneModule;
    const failures: string[] = [];
    for (const state of statesOf(def)) {
      const lines = mod.derivation(snapshotOf(mod, state));
      expect(lines.length, `step ${state.step}`).toBeGreaterThan(0);
      for (const l of lines) {
        try {
          katex.renderToString(l.tex, { throwOnError: true, trust: false, strict: 'ignore' });
        } catch (err) {
          failures.push(`step ${state.step} ${state.lang}: ${(err as Error).message}`);
        }
      }
    }
    expect(failures).toEqual([]);
  }, 60_000);

  it('in Spanish, no English word inside \\text{…} and sin is written sen', async () => {
    const mod = (await def.load()) as SceneModule;
    const failures: string[] = [];
    for (const state of statesOf(def).filter((s) => s.lang === 'es')) {
      for (const l of mod.derivation(snapshotOf(mod, state))) {
        for (const g of textGroups(l.tex)) {
          const found = englishWords(g);
          if (found.length) failures.push(`step ${state.step}: \\text{${g}} has ${found.join(', ')}`);
        }
        if (/\\sin\b|\\operatorname\s*\{\s*sin\s*\}/.test(l.tex))
          failures.push(`step ${state.step}: \\sin in Spanish (write \\operatorname{sen})`);
      }
    }
    expect(failures).toEqual([]);
  }, 60_000);

  it('no file, module or function name in what a student reads; prose has no TeX or unfilled slot', async () => {
    const mod = (await def.load()) as SceneModule;
    const failures: string[] = [];
    for (const lang of ['en', 'es'] as const)
      for (const s of definitionTexts(def, lang)) failures.push(...codeNames(s), ...notProse(s));
    for (const state of statesOf(def)) {
      const snap = snapshotOf(mod, state);
      const prose: string[] = [mod.describe(snap)];
      const inTex: string[] = [];
      for (const l of mod.derivation(snap)) {
        for (const t of [l.title, l.note, l.erratum]) if (t) prose.push(t[state.lang]);
        inTex.push(...textGroups(l.tex));
      }
      const at = `step ${state.step} ${state.lang}: `;
      for (const s of prose) failures.push(...[...codeNames(s), ...notProse(s)].map((f) => at + f));
      for (const s of inTex) failures.push(...codeNames(s).map((f) => at + f));
    }
    expect([...new Set(failures)]).toEqual([]);
  }, 60_000);
});

describe('the checks themselves', () => {
  it('find \\text groups, nested braces included, and not \\textcolor', () => {
    expect(textGroups('a \\text{ pure} b \\textcolor{#fff}{x} \\textbf{raw {formula}: }')).toEqual([
      ' pure',
      'raw {formula}: ',
    ]);
  });
  it('find the English words and the code names they are meant to find', () => {
    expect(englishWords('tie, not flipped')).toEqual(['tie', 'not', 'flipped']);
    expect(englishWords('empate, sin invertir')).toEqual([]);
    for (const s of ['see notes 4.3', 'src/math', 'view3d.ts', 'toEuler', 'eulerRatesFor', 'call slerp()'])
      expect(codeNames(s).length, s).toBeGreaterThan(0);
    for (const s of ['The Hamilton product', 'q/|q| gira 109.5° en torno a n', 'R_q(x) = q x q⁻¹'])
      expect(codeNames(s), s).toEqual([]);
    expect(notProse('about {outerSym} alone')).toHaveLength(1);
    expect(notProse('the angle \\theta')).toHaveLength(1);
    expect(notProse('the classes {q, −q}')).toEqual([]);
  });
});
