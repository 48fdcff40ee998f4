/**
 * The registry of parameter kinds: every `src/kit/kind-<name>.ts` exports its definition as `default`
 * (param-kind.ts says what a definition holds); this module finds them at build time, so a new kind
 * touches no shared file. The shell's validation (src/app/params.ts) and its controls
 * (src/app/controls.ts) look a spec's kind up here.
 */
import type { ParamKindDef, ParamSpec, ParamValue } from './param-kind';

/** A kind as the code that handles any spec sees it. */
export type AnyParamKind = ParamKindDef<ParamSpec, ParamValue>;

const found = import.meta.glob<{ default: AnyParamKind }>('./kind-*.ts', { eager: true });

const KINDS: ReadonlyMap<string, AnyParamKind> = new Map(
  Object.values(found).map((m) => [m.default.kind, m.default]),
);

/** The definition of a spec's kind (a spec's `kind` is checked by the types; a stray one throws). */
export function kindOf(spec: ParamSpec): AnyParamKind {
  const def = KINDS.get(spec.kind);
  if (!def) throw new RangeError(`kindOf: no parameter kind "${String(spec.kind)}" is defined`);
  return def;
}

/** The names of every defined kind. */
export function kindNames(): string[] {
  return [...KINDS.keys()].sort();
}
