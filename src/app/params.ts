/**
 * URL and message parameters: parsing, validation and serialisation. Pure (no DOM), so the unit
 * tests run it directly. Everything that enters the app (the query string, `qlab:set-state`, the
 * controls) goes through `validateParam`; a bad value becomes the default plus a `Notice` that names
 * the parameter. Values never reach TeX or HTML: the notice carries only the parameter's name,
 * shortened and stripped of control characters, and the page shows it with `textContent`.
 *
 * URL forms: a number `1.5` (angles in degrees), a quaternion `a0,a1,a2,a3` (scalar first), a vector
 * `x,y,z`, a boolean `1|0|true|false`, an enum by its option name.
 */
import { normalize } from '../math/quat';
import type { ThemeName } from '../render/colors';
import type { Notice, NoticeKey } from './notices';
import type { Lang, ParamSpec, ParamValue, SceneDefinition, Vec3ListParam } from '../kit/types';

export type { Notice };

export const LANGS: readonly Lang[] = ['en', 'es'];
export const THEMES: readonly ThemeName[] = ['light', 'dark', 'projector'];
/** The parameters every scene has; the shell owns them. */
export const COMMON_PARAMS = ['scene', 'step', 'lang', 'embed', 'theme'] as const;

/**
 * Page options: how the page is laid out, not what it shows (`layout=stage`, `embedHeight=auto`).
 * They are no part of the state: no notice, and the URL keeps them as the page set them.
 */
export const PAGE_PARAMS: Readonly<Record<string, readonly string[]>> = {
  layout: ['stage'],
  embedHeight: ['auto'],
};
const pageParams = new Map<string, string>();
/** Sets (or with null clears) a page option; the query strings written from now on carry it. */
export function setPageParam(name: string, value: string | null): void {
  if (value !== null && PAGE_PARAMS[name]?.includes(value)) pageParams.set(name, value);
  else pageParams.delete(name);
}

/** A query string longer than this is ignored as a whole (no legitimate state comes close). */
export const MAX_QUERY_CHARS = 4000;
/** A single value longer than this is refused. */
export const MAX_VALUE_CHARS = 200;
/** A list value (`vec3list`: up to 16 vectors at full precision) may be this long. */
export const MAX_LIST_CHARS = 1200;
/** A parameter name is shown in a notice at most this long. */
const MAX_NAME_CHARS = 32;
/** Default bound on a quaternion's or vector's components (types.ts: QuatParam.maxAbs). */
export const DEFAULT_MAX_ABS = 1e6;
/** Below this norm a quaternion or vector counts as zero for `nonzero` parameters. */
export const ZERO_NORM = 1e-12;

const NUMBER_RE = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;

/** A parameter name as it may appear in a notice: short, printable. */
export function safeName(name: string): string {
  // eslint-disable-next-line no-control-regex
  const clean = name.replace(/[\u0000-\u001f\u007f-\u009f\u2028\u2029]/g, '?');
  return clean.length > MAX_NAME_CHARS ? `${clean.slice(0, MAX_NAME_CHARS)}…` : clean;
}

function bad(name: string, why: NoticeKey, whyVars: Record<string, string | number> = {}): Notice {
  return { key: 'noticeBadValue', vars: { name: safeName(name), why, ...prefix(whyVars) } };
}
// The reason is itself a UI key; its slots travel with a `why.` prefix (see `noticeText`).
function prefix(vars: Record<string, string | number>): Record<string, string | number> {
  const out: Record<string, string | number> = {};
  for (const [k, v] of Object.entries(vars)) out[`why.${k}`] = v;
  return out;
}

/** Parses one number written as text; null when it is not a plain finite decimal. */
export function parseNumber(s: string): number | null {
  const t = s.trim();
  if (t.length === 0 || t.length > MAX_VALUE_CHARS || !NUMBER_RE.test(t)) return null;
  const x = Number(t);
  return Number.isFinite(x) ? x : null;
}

type Result = { ok: true; value: ParamValue; notice?: Notice } | { ok: false; notice: Notice };

function numbersFrom(raw: unknown, n: number): number[] | 'count' | 'nan' | 'inf' | 'type' | 'long' {
  let parts: unknown[];
  if (typeof raw === 'string') {
    if (raw.length > MAX_VALUE_CHARS) return 'long';
    parts = raw.split(',');
  } else if (Array.isArray(raw)) parts = raw;
  else return 'type';
  if (parts.length !== n) return 'count';
  const out: number[] = [];
  for (const p of parts) {
    if (typeof p === 'number') {
      if (Number.isNaN(p)) return 'nan';
      if (!Number.isFinite(p)) return 'inf';
      out.push(p);
    } else if (typeof p === 'string') {
      const x = parseNumber(p);
      if (x === null) return NUMBER_RE.test(p.trim()) ? 'inf' : 'nan';
      out.push(x);
    } else return 'type';
  }
  return out;
}

function maxAbsOf(v: readonly number[]): number {
  let m = 0;
  for (const x of v) m = Math.max(m, Math.abs(x));
  return m;
}

/**
 * Validates one parameter given either as the URL writes it (a string) or parsed (number, boolean,
 * array of numbers), as `qlab:set-state` may send it. On failure the caller keeps the default.
 */
export function validateParam(name: string, spec: ParamSpec, raw: unknown): Result {
  if (typeof raw === 'string' && raw.length > (spec.kind === 'vec3list' ? MAX_LIST_CHARS : MAX_VALUE_CHARS))
    return { ok: false, notice: bad(name, 'whyTooLong') };
  switch (spec.kind) {
    case 'vec3list':
      return validateVec3List(name, spec, raw);
    case 'number': {
      let x: number | null;
      if (typeof raw === 'number') x = raw;
      else if (typeof raw === 'string') {
        x = parseNumber(raw);
        if (x === null)
          return {
            ok: false,
            notice: bad(name, NUMBER_RE.test(raw.trim()) ? 'whyNotFinite' : 'whyNotNumber'),
          };
      } else return { ok: false, notice: bad(name, 'whyType') };
      if (!Number.isFinite(x)) return { ok: false, notice: bad(name, 'whyNotFinite') };
      if (spec.integer && !Number.isInteger(x)) return { ok: false, notice: bad(name, 'whyNotInteger') };
      if (x < spec.min || x > spec.max)
        return { ok: false, notice: bad(name, 'whyOutOfRange', { min: spec.min, max: spec.max }) };
      return { ok: true, value: x === 0 ? 0 : x };
    }
    case 'quat':
    case 'vec3': {
      const n = spec.kind === 'quat' ? 4 : 3;
      const parsed = numbersFrom(raw, n);
      if (parsed === 'count') return { ok: false, notice: bad(name, 'whyCount', { n }) };
      if (parsed === 'type') return { ok: false, notice: bad(name, 'whyType') };
      if (parsed === 'long') return { ok: false, notice: bad(name, 'whyTooLong') };
      if (parsed === 'nan') return { ok: false, notice: bad(name, 'whyNotNumber') };
      if (parsed === 'inf') return { ok: false, notice: bad(name, 'whyNotFinite') };
      const limit = spec.maxAbs ?? DEFAULT_MAX_ABS;
      let notice: Notice | undefined;
      let v = parsed.map((x) => (x === 0 ? 0 : x));
      if (maxAbsOf(v) > limit) {
        v = v.map((x) => Math.max(-limit, Math.min(limit, x)));
        notice = { key: 'noticeClamped', vars: { name: safeName(name), max: limit } };
      }
      const big = maxAbsOf(v);
      // Scale-free zero test: the largest component decides (no underflow in a sum of squares).
      if (spec.nonzero && big < ZERO_NORM) return { ok: false, notice: bad(name, 'whyZero') };
      if (spec.kind === 'quat' && spec.normalize) {
        if (big === 0) return { ok: false, notice: bad(name, 'whyZero') };
        // Divide by the largest component first so that tiny and huge inputs normalise exactly.
        const s = v.map((x) => x / big) as [number, number, number, number];
        v = [...normalize(s)];
      }
      return notice ? { ok: true, value: v, notice } : { ok: true, value: v };
    }
    case 'bool': {
      if (typeof raw === 'boolean') return { ok: true, value: raw };
      if (raw === 1 || raw === '1' || raw === 'true') return { ok: true, value: true };
      if (raw === 0 || raw === '0' || raw === 'false') return { ok: true, value: false };
      return { ok: false, notice: bad(name, 'whyNotBool') };
    }
    case 'enum': {
      if (typeof raw === 'string' && spec.options.includes(raw)) return { ok: true, value: raw };
      return {
        ok: false,
        notice: bad(name, 'whyNotOption', { options: spec.options.join(', ') }),
      };
    }
  }
}

/**
 * A `vec3list` value: a string `x,y,z;x,y,z;…` (empty: no vectors), or, from a message, a flat array
 * of numbers or an array of triples. Each vector is checked like a `vec3` (count, finite, clamped to
 * `maxAbs`); with `normalize`, a zero vector is refused and the others are normalised.
 */
function validateVec3List(name: string, spec: Vec3ListParam, raw: unknown): Result {
  let items: unknown[];
  if (typeof raw === 'string') items = raw.trim() === '' ? [] : raw.split(';');
  else if (Array.isArray(raw) && raw.every((x) => Array.isArray(x))) items = raw;
  else if (Array.isArray(raw) && raw.length % 3 === 0) {
    items = [];
    for (let i = 0; i < raw.length; i += 3) items.push(raw.slice(i, i + 3));
  } else return { ok: false, notice: bad(name, 'whyType') };
  if (items.length > spec.maxCount)
    return { ok: false, notice: bad(name, 'whyOutOfRange', { min: 0, max: spec.maxCount }) };
  const out: number[] = [];
  let notice: Notice | undefined;
  for (const item of items) {
    const r = validateParam(
      name,
      { kind: 'vec3', label: spec.label, default: [0, 0, 0], nonzero: spec.normalize, maxAbs: spec.maxAbs },
      item,
    );
    if (!r.ok) return r;
    if (r.notice) notice = r.notice;
    const v = r.value as number[];
    if (spec.normalize) {
      const big = maxAbsOf(v);
      const s = v.map((x) => x / big);
      const l = Math.hypot(s[0], s[1], s[2]);
      out.push(s[0] / l, s[1] / l, s[2] / l);
    } else out.push(v[0], v[1], v[2]);
  }
  return notice ? { ok: true, value: out, notice } : { ok: true, value: out };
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
  params: Record<string, ParamValue>;
  /** Whether lang / theme were given (else the browser's defaults apply and stay out of the URL). */
  langGiven: boolean;
  themeGiven: boolean;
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
 * definition (unknown: `fallbackScene`), then the scene's parameters and the common ones are checked.
 * Unknown names are reported; `kept` says which names may pass silently (none by default).
 */
export function applyRaw(
  scenes: readonly SceneDefinition[],
  base: { common: Common; params: Record<string, ParamValue> },
  raw: ReadonlyMap<string, unknown>,
  notices: Notice[],
): { common: Common; params: Record<string, ParamValue>; def: SceneDefinition } {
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
  params = { ...params };
  for (const [name, value] of raw) {
    if ((COMMON_PARAMS as readonly string[]).includes(name)) continue;
    if (Object.prototype.hasOwnProperty.call(PAGE_PARAMS, name)) continue;
    const spec = Object.prototype.hasOwnProperty.call(def.params, name) ? def.params[name] : undefined;
    if (!spec) {
      notices.push({ key: 'noticeUnknownParam', vars: { name: safeName(name) } });
      continue;
    }
    const r = validateParam(name, spec, value);
    if (r.notice) notices.push(r.notice);
    if (r.ok) params[name] = r.value;
  }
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
    const r = validateParam(
      'embed',
      { kind: 'bool', default: false, label: { en: '', es: '' } },
      raw.get('embed'),
    );
    if (r.ok) common.embed = r.value as boolean;
    else notices.push(r.notice);
  }
  return { common, params, def };
}

/** Parses a query string (`?a=b&…` or `a=b&…`) into a validated state. Never throws. */
export function parseQuery(search: string, scenes: readonly SceneDefinition[], env: Env): ParsedQuery {
  const notices: Notice[] = [];
  const first = scenes[0];
  const common: Common = {
    sceneId: first.id,
    step: 1,
    lang: env.defaultLang,
    embed: false,
    theme: env.defaultTheme,
  };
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
  // The scene comes first: its definition says which names are known.
  const want = raw.get('scene');
  const def0 = scenes.find((s) => s.id === want) ?? first;
  const out = applyRaw(
    scenes,
    { common: { ...common, sceneId: def0.id }, params: defaultParams(def0) },
    raw,
    notices,
  );
  return {
    ...out.common,
    params: out.params,
    langGiven: raw.has('lang') && out.common.lang === raw.get('lang'),
    themeGiven: raw.has('theme') && out.common.theme === raw.get('theme'),
    notices,
    given: [...raw.keys()],
  };
}

/** A number as the URL writes it: short, and parses back to (nearly) the same value. */
export function formatNumber(x: number): string {
  if (x === 0) return '0';
  const r = Number(x.toPrecision(12));
  return String(r);
}

/** One parameter's value as the URL writes it. */
export function formatParam(spec: ParamSpec, value: ParamValue): string {
  switch (spec.kind) {
    case 'number':
      return formatNumber(value as number);
    case 'quat':
    case 'vec3':
      return (value as readonly number[]).map(formatNumber).join(',');
    case 'bool':
      return value ? '1' : '0';
    case 'enum':
      return String(value);
    case 'vec3list': {
      const v = value as readonly number[];
      const parts: string[] = [];
      for (let i = 0; i + 2 < v.length; i += 3)
        parts.push(`${formatNumber(v[i])},${formatNumber(v[i + 1])},${formatNumber(v[i + 2])}`);
      return parts.join(';');
    }
  }
}

/** The query string of a state: scene, its parameters, step, then lang / theme / embed when set. */
export function serializeQuery(
  def: SceneDefinition,
  params: Readonly<Record<string, ParamValue>>,
  common: Common,
  opts: { includeLang: boolean; includeTheme: boolean },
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
  for (const [name, value] of pageParams) sp.set(name, value);
  // Commas stay readable: q=1,0,0,0 rather than q=1%2C0%2C0%2C0 (and a list's ; too).
  return `?${sp.toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';')}`;
}

/** Plain JSON copy of the parameters for `qlab:state` (arrays copied, nothing shared). */
export function paramsForMessage(params: Readonly<Record<string, ParamValue>>): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [k, v] of Object.entries(params)) out[k] = Array.isArray(v) ? [...v] : v;
  return out;
}
