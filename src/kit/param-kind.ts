/**
 * Parameter kinds, defined the way KaTeX defines its functions: one file per kind
 * (`src/kit/kind-<name>.ts`) holds everything about it, its spec's type, its value's type, how a
 * value is parsed from the URL or a message, validated against its spec, written back to the URL, and
 * the shell's control for it. The registry (param-kinds.ts) finds the files at build time, and the
 * types below are inferred from what the files declare, so adding a kind touches one file.
 *
 * A kind file declares its types by adding an entry to `ParamKinds` (TypeScript merges the
 * declarations), then defines the kind:
 *
 *   declare module './param-kind' {
 *     interface ParamKinds<_S> { bool: { spec: BoolParam; value: boolean } }
 *   }
 *   export default defineParamKind<BoolParam, boolean>({ kind: 'bool', parse, validate, format, control });
 *
 * `_S` is the spec the value type is asked for, so a value type may depend on its spec (an enum's
 * value is one of its options); the other kinds leave it unused. Parsing and validation are pure (the unit tests run them in Node);
 * only `control` touches the DOM. A problem names a reason (a notice's key, `Why`), never the value.
 */
import type { Lang, Text } from './lang';

/**
 * Every parameter kind: `ParamKinds<S>[kind]` is `{ spec, value }`, the spec's type and the type of
 * the value a spec `S` of that kind validates to. Each `kind-*.ts` adds its entry.
 */
// eslint-disable-next-line @typescript-eslint/no-empty-object-type -- the kind files fill it in
export interface ParamKinds<_S = unknown> {}

/** What every spec has, whatever its kind. */
export interface ParamBase {
  /** The label next to the control. */
  readonly label: Text;
  /** Shown after the label, e.g. '°' or 'rad'. */
  readonly unit?: string;
  /** Longer help (the control's accessible description). */
  readonly help?: Text;
  /** When false, the shell draws no control for it (the scene has its own UI, or it is internal). */
  readonly control?: boolean;
}

/** A parameter's spec, of any kind. */
export type ParamSpec = ParamKinds[keyof ParamKinds] extends infer E
  ? E extends { readonly spec: infer S }
    ? S
    : never
  : never;

/** The value type a spec validates to: what `state.params[name]` holds in the scene's code. */
export type ParamValueOf<S extends ParamSpec> = S extends ParamSpec
  ? S['kind'] extends infer K extends keyof ParamKinds<S>
    ? ParamKinds<S>[K] extends { readonly value: infer V }
      ? V
      : never
    : never
  : never;

/** A parsed parameter value, of any kind, as `qlab:state` reports it and `SceneState.params` holds it. */
export type ParamValue = ParamValueOf<ParamSpec>;

/**
 * Why a value was refused: the key of the notice's reason (src/app/notices.json has a sentence for
 * each, in both languages; a unit test checks it). Its slots travel in `vars`.
 */
export type Why =
  | 'whyTooLong'
  | 'whyNotNumber'
  | 'whyNotFinite'
  | 'whyNotInteger'
  | 'whyOutOfRange'
  | 'whyCount'
  | 'whyType'
  | 'whyZero'
  | 'whyNotBool'
  | 'whyNotOption';

/** A value refused, and why. */
export interface Problem {
  readonly ok: false;
  readonly why: Why;
  readonly vars?: Readonly<Record<string, string | number>>;
}

/** A value accepted; `clamped`: its components were clamped to this magnitude on the way. */
export type Checked<V> = { readonly ok: true; readonly value: V; readonly clamped?: number } | Problem;

/** A problem, as the parse and validate steps return it. */
export function problem(why: Why, vars?: Readonly<Record<string, string | number>>): Problem {
  return vars ? { ok: false, why, vars } : { ok: false, why };
}

/** Whether a parse step's result is a problem (parsed values are numbers, strings, booleans, arrays). */
export function isProblem(x: unknown): x is Problem {
  return (
    typeof x === 'object' &&
    x !== null &&
    (x as Problem).ok === false &&
    typeof (x as Problem).why === 'string'
  );
}

/** What the shell gives a kind's control. */
export interface ControlContext<V> {
  /** The label with its unit, as the reader sees it. */
  readonly label: string;
  /** The label alone (a component's accessible name starts with it: "Axis x"). */
  readonly name: string;
  readonly lang: Lang;
  /** A fresh element id, unique in the controls panel. */
  id(): string;
  /** The reader changed the value; `live` while a slider is being dragged. */
  onChange(value: V, live: boolean): void;
}

/** One parameter kind: the registry's entry. */
export interface ParamKindDef<S extends ParamBase & { readonly kind: string }, V, P = unknown> {
  readonly kind: S['kind'];
  /** The longest text the URL or a message may give for one value (default `MAX_VALUE_CHARS`). */
  readonly maxChars?: number;
  /**
   * The value as the URL writes it (a string) or a message sends it (number, boolean, array) -> the
   * kind's raw value `P`, or a problem. Checks the form only; the spec's bounds are `validate`'s.
   */
  parse(raw: unknown): P | Problem;
  /** A parsed value against the spec: bounds, clamping, normalising. */
  validate(spec: S, parsed: P): Checked<V>;
  /** The value as the URL writes it; parsing it back gives (nearly) the same value. */
  format(spec: S, value: V): string;
  /**
   * Builds the shell's control into `parent` and returns how to show a value in it; absent: the kind
   * has no generated control (the scene draws its own).
   */
  control?(spec: S, parent: HTMLElement, ctx: ControlContext<V>): (value: V) => void;
}

/** Declares a kind (its file's default export); the types come from its `ParamKinds` entry. */
export function defineParamKind<S extends ParamBase & { readonly kind: string }, V, P = unknown>(
  def: ParamKindDef<S, V, P>,
): ParamKindDef<S, V, P> {
  return def;
}

// ---------- What several kinds share ----------

/** A single value longer than this is refused. */
export const MAX_VALUE_CHARS = 200;
/** Default bound on a quaternion's or vector's components (`maxAbs`). */
export const DEFAULT_MAX_ABS = 1e6;
/** Below this norm a quaternion or vector counts as zero for `nonzero` parameters. */
export const ZERO_NORM = 1e-12;

const NUMBER_RE = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;

/** Parses one number written as text; null when it is not a plain finite decimal. */
export function parseNumber(s: string): number | null {
  const t = s.trim();
  if (t.length === 0 || t.length > MAX_VALUE_CHARS || !NUMBER_RE.test(t)) return null;
  const x = Number(t);
  return Number.isFinite(x) ? x : null;
}

/** Why a text is not a number: written like one but out of range (1e400), or not one at all. */
export function notANumber(s: string): Problem {
  return problem(NUMBER_RE.test(s.trim()) ? 'whyNotFinite' : 'whyNotNumber');
}

/** A number as the URL writes it: short, and parses back to (nearly) the same value. */
export function formatNumber(x: number): string {
  if (x === 0) return '0';
  const r = Number(x.toPrecision(12));
  return String(r);
}

/** The largest magnitude among the components. */
export function maxAbsOf(v: readonly number[]): number {
  let m = 0;
  for (const x of v) m = Math.max(m, Math.abs(x));
  return m;
}
