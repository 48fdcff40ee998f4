/**
 * URL and message parameters: parsing, validation and serialisation. Pure (no DOM), so the unit
 * tests run it directly. Everything that enters the app (the query string, `qlab:set-state`, a
 * scene's own changes, the steps' presets, the controls) goes through `applyValues` and
 * `validateParam`: each value's kind (src/kit/kind-*.ts, found through src/kit/param-kinds.ts) parses
 * and checks it, and a bad value keeps the value it had (the default, for a URL) with a `Notice` that
 * names the parameter. Values never reach TeX or HTML: the notice carries only the parameter's name,
 * shortened and stripped of control characters, and the page shows it with `textContent`.
 *
 * URL forms: each kind's file says its own (`1.5`, `a0,a1,a2,a3`, `x,y,z`, `1|0`, an option's name…).
 */
import type { ThemeName } from '../render/colors';
import type { Notice, NoticeKey } from './notices';
import { MAX_VALUE_CHARS, isProblem } from '../kit/param-kind';
import { kindOf } from '../kit/param-kinds';
import type { AnyParams, Lang, ParamSpec, ParamValue, SceneDefinition } from '../kit/types';

export type { Notice };

export const LANGS: readonly Lang[] = ['en', 'es'];
export const THEMES: readonly ThemeName[] = ['light', 'dark', 'projector'];
/** The parameters every scene has; the shell owns them. */
export const COMMON_PARAMS = ['scene', 'step', 'lang', 'embed', 'theme'] as const;

/**
 * Page options: how the page is laid out, not what it shows (`layout=stage`, `embedHeight=auto`),
 * each with the one value it may take. No notice for them; the store keeps them (`StoreState.page`)
 * and the URL carries them as the page set them.
 */
export const PAGE_PARAMS = { layout: 'stage', embedHeight: 'auto' } as const;
export type PageOptions = { readonly [K in keyof typeof PAGE_PARAMS]?: (typeof PAGE_PARAMS)[K] };

/** A query string longer than this is ignored as a whole (no legitimate state comes close). */
export const MAX_QUERY_CHARS = 4000;
/** A parameter name is shown in a notice at most this long. */
const MAX_NAME_CHARS = 32;

const has = (o: object, k: string): boolean => Object.prototype.hasOwnProperty.call(o, k);

/** A parameter name as it may appear in a notice: short, printable. */
export function safeName(name: string): string {
  // eslint-disable-next-line no-control-regex
  const clean = name.replace(/[\u0000-\u001f\u007f-\u009f\u2028\u2029]/g, '?');
  return clean.length > MAX_NAME_CHARS ? `${clean.slice(0, MAX_NAME_CHARS)}…` : clean;
}

function bad(name: string, why: NoticeKey, whyVars: Readonly<Record<string, string | number>> = {}): Notice {
  return { key: 'noticeBadValue', vars: { name: safeName(name), why, ...prefix(whyVars) } };
}
// The reason is itself a UI key; its slots travel with a `why.` prefix (see `noticeText`).
function prefix(vars: Readonly<Record<string, string | number>>): Record<string, string | number> {
  const out: Record<string, string | number> = {};
  for (const [k, v] of Object.entries(vars)) out[`why.${k}`] = v;
  return out;
}

type Result = { ok: true; value: ParamValue; notice?: Notice } | { ok: false; notice: Notice };

/**
 * Validates one parameter given either as the URL writes it (a string) or parsed (number, boolean,
 * array of numbers), as `qlab:set-state` may send it: its kind (src/kit/kind-*.ts) parses and checks
 * it, and a problem becomes a notice that names the parameter. On failure the caller keeps the value
 * it had (the default, for a URL).
 */
export function validateParam(name: string, spec: ParamSpec, raw: unknown): Result {
  const kind = kindOf(spec);
  if (typeof raw === 'string' && raw.length > (kind.maxChars ?? MAX_VALUE_CHARS))
    return { ok: false, notice: bad(name, 'whyTooLong') };
  const parsed = kind.parse(raw);
  const r = isProblem(parsed) ? parsed : kind.validate(spec, parsed);
  if (!r.ok) return { ok: false, notice: bad(name, r.why, r.vars) };
  if (r.clamped === undefined) return { ok: true, value: r.value };
  return {
    ok: true,
    value: r.value,
    notice: { key: 'noticeClamped', vars: { name: safeName(name), max: r.clamped } },
  };
}

/**
 * The one way values reach a scene's parameters (a URL, a message, a scene's own change, a step's
 * preset, a control): each is validated against its spec, a bad one keeps the value it had, and
 * every problem goes to `notices`. Names that are not the scene's are skipped, or reported with
 * `reportUnknown` (a URL, a message); the common parameters and page options are never the scene's
 * and pass silently. Returns the new parameters, or null when no value was applied.
 */
export function applyValues(
  def: SceneDefinition,
  params: AnyParams,
  values: Iterable<readonly [string, unknown]>,
  notices: Notice[],
  reportUnknown = false,
): Record<string, ParamValue> | null {
  let next: Record<string, ParamValue> | null = null;
  for (const [name, value] of values) {
    if ((COMMON_PARAMS as readonly string[]).includes(name) || has(PAGE_PARAMS, name)) continue;
    const spec = has(def.params, name) ? def.params[name] : undefined;
    if (!spec) {
      if (reportUnknown) notices.push({ key: 'noticeUnknownParam', vars: { name: safeName(name) } });
      continue;
    }
    const r = validateParam(name, spec, value);
    if (r.notice) notices.push(r.notice);
    if (r.ok) (next ??= { ...params })[name] = r.value;
  }
  return next;
}

/** Every parameter of a scene at its default. */
export function defaultParams(def: SceneDefinition): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [name, spec] of Object.entries(def.params)) {
    const d = spec.default;
    out[name] = Array.isArray(d) ? [...d] : (d as ParamValue);
  }
  return out;
}

/** The shell's common parameters, validated. */
export interface Common {
  sceneId: string;
  step: number;
  lang: Lang;
  embed: boolean;
  theme: ThemeName;
}

export interface ParsedQuery extends Common {
  /** The scene's own parameters, every one present. */
  params: AnyParams;
  /** Whether lang / theme were given (else the browser's defaults apply and stay out of the URL). */
  langGiven: boolean;
  themeGiven: boolean;
  /** The page options the URL sets. */
  page: PageOptions;
  notices: Notice[];
  /** Every name the query string set (valid or not), in order: a URL that sets none of the scene's
   * own parameters gets its step's preset (store.ts). */
  given: string[];
}

export interface Env {
  defaultLang: Lang;
  defaultTheme: ThemeName;
}

/** Validates a step against a scene: a whole number in 1..steps. */
export function validateStep(def: SceneDefinition, raw: unknown): Result {
  const n = def.steps.length;
  let x: number | null = null;
  if (typeof raw === 'number') x = raw;
  else if (typeof raw === 'string') x = /^\s*\+?\d{1,6}\s*$/.test(raw) ? Number(raw) : null;
  if (x === null || !Number.isInteger(x) || x < 1 || x > n) {
    return { ok: false, notice: bad('step', 'whyOutOfRange', { min: 1, max: n }) };
  }
  return { ok: true, value: x };
}

/**
 * Applies raw values (from the URL or a message) over `base`, scene first: `scene` picks the
 * definition (unknown: the current one stays, with a notice), then the scene's parameters and the
 * common ones are checked (`applyValues`); unknown names are reported.
 */
export function applyRaw(
  scenes: readonly SceneDefinition[],
  base: { common: Common; params: AnyParams },
  raw: ReadonlyMap<string, unknown>,
  notices: Notice[],
): { common: Common; params: AnyParams; def: SceneDefinition } {
  const common: Common = { ...base.common };
  let def = scenes.find((s) => s.id === common.sceneId) ?? scenes[0];
  let params = base.params;
  if (raw.has('scene')) {
    const want = raw.get('scene');
    const found = typeof want === 'string' ? scenes.find((s) => s.id === want) : undefined;
    if (found) {
      if (found.id !== def.id) {
        def = found;
        params = defaultParams(found);
        common.step = 1;
      }
    } else {
      notices.push({
        key: 'noticeUnknownScene',
        vars: { name: safeName(typeof want === 'string' ? want : String(want)) },
      });
    }
  }
  common.sceneId = def.id;
  params = applyValues(def, params, raw, notices, true) ?? params;
  if (raw.has('step')) {
    const r = validateStep(def, raw.get('step'));
    if (r.ok) common.step = r.value as number;
    else {
      notices.push(r.notice);
      common.step = 1;
    }
  }
  if (raw.has('lang')) {
    const v = raw.get('lang');
    if (typeof v === 'string' && (LANGS as readonly string[]).includes(v)) common.lang = v as Lang;
    else notices.push(bad('lang', 'whyNotOption', { options: LANGS.join(', ') }));
  }
  if (raw.has('theme')) {
    const v = raw.get('theme');
    if (typeof v === 'string' && (THEMES as readonly string[]).includes(v)) common.theme = v as ThemeName;
    else notices.push(bad('theme', 'whyNotOption', { options: THEMES.join(', ') }));
  }
  if (raw.has('embed')) {
    const r = validateParam('embed', EMBED_SPEC, raw.get('embed'));
    if (r.ok) common.embed = r.value as boolean;
    else notices.push(r.notice);
  }
  return { common, params, def };
}

/** `embed=1`: read like a scene's boolean parameter. */
const EMBED_SPEC: ParamSpec = { kind: 'bool', default: false, label: { en: '', es: '' } };

/**
 * A query string's names and values, as written: a string over MAX_QUERY_CHARS is ignored as a whole
 * and a name given twice keeps its first value (each with a notice).
 */
function readQuery(search: string, notices: Notice[]): Map<string, string> {
  const raw = new Map<string, string>();
  let q = search.startsWith('?') ? search.slice(1) : search;
  if (q.length > MAX_QUERY_CHARS) {
    notices.push({ key: 'noticeTooLong', vars: {} });
    q = '';
  }
  let sp: URLSearchParams;
  try {
    sp = new URLSearchParams(q);
  } catch {
    notices.push({ key: 'noticeBadEncoding', vars: {} });
    sp = new URLSearchParams();
  }
  const repeated = new Set<string>();
  for (const [name, value] of sp) {
    if (raw.has(name)) {
      if (!repeated.has(name)) notices.push({ key: 'noticeRepeated', vars: { name: safeName(name) } });
      repeated.add(name);
      continue;
    }
    raw.set(name, value);
  }
  return raw;
}

/** The page options a query string sets (each only with its one value). */
function pageOptions(raw: ReadonlyMap<string, string>): PageOptions {
  const out: Record<string, string> = {};
  for (const [name, value] of Object.entries(PAGE_PARAMS)) if (raw.get(name) === value) out[name] = value;
  return out as PageOptions;
}

/** Parses a query string (`?a=b&…` or `a=b&…`) into a validated state. Never throws. */
export function parseQuery(search: string, scenes: readonly SceneDefinition[], env: Env): ParsedQuery {
  const notices: Notice[] = [];
  const raw = readQuery(search, notices);
  // The scene comes first: its definition says which names are known.
  const want = raw.get('scene');
  const def = scenes.find((s) => s.id === want) ?? scenes[0];
  const common: Common = {
    sceneId: def.id,
    step: 1,
    lang: env.defaultLang,
    embed: false,
    theme: env.defaultTheme,
  };
  const out = applyRaw(scenes, { common, params: defaultParams(def) }, raw, notices);
  return {
    ...out.common,
    params: out.params,
    langGiven: raw.has('lang') && out.common.lang === raw.get('lang'),
    themeGiven: raw.has('theme') && out.common.theme === raw.get('theme'),
    page: pageOptions(raw),
    notices,
    given: [...raw.keys()],
  };
}

/** One parameter's value as the URL writes it. */
export function formatParam(spec: ParamSpec, value: ParamValue): string {
  return kindOf(spec).format(spec, value);
}

/** The query string of a state: scene, its parameters, step, lang / theme / embed when set, page options. */
export function serializeQuery(
  def: SceneDefinition,
  params: AnyParams,
  common: Common,
  opts: { includeLang: boolean; includeTheme: boolean; page?: PageOptions },
): string {
  const sp = new URLSearchParams();
  sp.set('scene', def.id);
  for (const [name, spec] of Object.entries(def.params)) {
    if (params[name] !== undefined) sp.set(name, formatParam(spec, params[name]));
  }
  sp.set('step', String(common.step));
  if (opts.includeLang) sp.set('lang', common.lang);
  if (opts.includeTheme) sp.set('theme', common.theme);
  if (common.embed) sp.set('embed', '1');
  for (const [name, value] of Object.entries(opts.page ?? {})) if (value) sp.set(name, value);
  // Commas stay readable: q=1,0,0,0 rather than q=1%2C0%2C0%2C0 (and a list's ; too).
  return `?${sp.toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';')}`;
}

/** Plain JSON copy of the parameters for `qlab:state` (arrays copied, nothing shared). */
export function paramsForMessage(params: AnyParams): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [k, v] of Object.entries(params)) out[k] = Array.isArray(v) ? [...v] : v;
  return out;
}
