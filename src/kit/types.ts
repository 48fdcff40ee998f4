/**
 * The contract between the shell (src/app) and the scenes (src/scenes/<id>). Read this first.
 *
 * A scene is declared once with `defineScene` in `src/scenes/<id>/index.ts` (id, titles, the
 * parameter specs of its `params.ts`, steps, and a lazy `load()` that imports the rest of the scene
 * as its own chunk). `defineScene` infers the parameters' types from their specs (`ParamsOf`), so in
 * the scene's own code `state.params.yaw` is a number and `state.params.order` one of its options.
 * The shell validates every value once; a scene never re-checks them or copies its defaults.
 *
 * The loaded module implements `SceneModule`: `model(state)`, pure, builds the scene's model once per
 * state; the shell hands the pair to everything that shows it as a `Snapshot` (the state with its
 * `model`): the pure `derive`, `derivation` and `describe`, and the one lifecycle every scene follows:
 *
 *   mount(host, snapshot, ctx) -> { update(snapshot), dispose() }
 *
 * Data flows one way: URL / controls / embed messages -> the shell validates them into a
 * `SceneState` -> `model` -> view, panel and derivation. A scene that changes its own parameters (a
 * drag, the end of an animation) calls `ctx.setParams`; a change asked for while the shell is
 * updating is queued and applied right after, so nothing ever sees a stale state.
 */
import type { ThemeName } from '../render/colors';
import type { Viewport } from '../render/viewport';
import type { MotionClock } from './motion';
import type { Lang, Text } from './lang';
import type { ParamSpec, ParamValue, ParamValueOf } from './param-kind';

export { tr, type Lang, type Text, type Texts } from './lang';

// Parameters: each kind is defined in one file (src/kit/kind-*.ts; param-kind.ts says how), and the
// types below come from those files.
export type { ParamBase, ParamSpec, ParamValue, ParamValueOf } from './param-kind';
export type { NumberParam } from './kind-number';
export type { QuatParam } from './kind-quat';
export type { Vec3Param } from './kind-vec3';
export type { BoolParam } from './kind-bool';
export type { EnumParam } from './kind-enum';
export type { Vec3ListParam } from './kind-vec3list';

/** A scene's parameter specs, by URL name. */
export type ParamSpecs = Readonly<Record<string, ParamSpec>>;

/** The typed parameters of a scene, from its specs: `ParamsOf<typeof PARAMS>` in its `params.ts`. */
export type ParamsOf<P extends ParamSpecs> = string extends keyof P
  ? AnyParams
  : { readonly [K in keyof P]: ParamValueOf<P[K]> };

/** Parameters whose types the shell does not know (the registry's view of every scene). */
export type AnyParams = Readonly<Record<string, ParamValue>>;

/** A presenter step: what the step is called (the help overlay and the step indicator show it). */
export interface StepSpec<V = AnyParams> {
  readonly title: Text;
  /**
   * The parameters this step's figure needs. A URL that sets none of the scene's own parameters
   * gets them (the step as it looks at the end of its animation); reached by keys or messages, the
   * scene may animate towards them.
   */
  readonly preset?: Partial<V>;
}

/** What the registry holds for each scene: small, in the main chunk; the rest loads with `load()`. */
export interface SceneDefinition<P extends ParamSpecs = ParamSpecs, M = unknown> {
  /** The URL's `scene=` value: algebra, reflections, gimbal, double-cover, slerp. */
  readonly id: string;
  /** Position in the scene menu and the 1–9 keys: the lecture's order (algebra 1, reflections 2, gimbal 3, double-cover 4, slerp 5). */
  readonly order: number;
  readonly title: Text;
  /** One line for the scene menu. */
  readonly summary: Text;
  /** The scene's own parameters, by URL name (the common ones, scene/step/lang/embed/theme, are the shell's). */
  readonly params: P;
  /** Presenter steps, counted from 1 in the URL. At least one. */
  readonly steps: readonly StepSpec<ParamsOf<P>>[];
  readonly load: () => Promise<SceneModule<ParamsOf<P>, M>>;
}

/** The validated state a scene receives. Plain and serialisable. */
export interface SceneState<V = AnyParams> {
  /** The scene's own parameters, parsed and validated, every one present (defaults filled in). */
  readonly params: V;
  /** The presenter step, 1 .. steps.length. */
  readonly step: number;
  readonly lang: Lang;
  readonly theme: ThemeName;
  /** `prefers-reduced-motion: reduce`: animations become jumps to their end. */
  readonly reducedMotion: boolean;
  /** Embedded in an iframe (`embed=1`). */
  readonly embed: boolean;
}

/** A state with the model built from it: what view, panel, derivation and `derive` all read. */
export type Snapshot<V = AnyParams, M = unknown> = SceneState<V> & {
  /** `SceneModule.model(state)`, built once per state by the shell. */
  readonly model: M;
};

/** How often an animation's live values (the motion clock's live tick) reach the derivation, readout and host, at most. */
export const LIVE_THROTTLE_MS = 100;

/** One line of the derivation panel. Only numbers from the state reach `tex`; prose is plain text. */
export interface DerivationLine {
  /** Optional heading above the formula (plain text, never HTML). */
  readonly title?: Text;
  /**
   * TeX built from a template with formatted numbers (see src/kit/tex.ts). Never user text. May be
   * a getter (`get tex() { … }`): while an animation plays, the panel reads it only for lines in view.
   */
  readonly tex: string;
  /** Plain-text prose under the formula. */
  readonly note?: Text;
  /** Where the printed lecture slips: what the print has, said politely (plain text). */
  readonly erratum?: Text;
  /** Highlighted at the current step. */
  readonly highlight?: boolean;
}

/** What the scene can ask of the shell. */
export interface SceneContext<V = AnyParams> {
  /**
   * Changes some of this scene's parameters (by URL name, parsed values). The shell validates them,
   * writes the URL (throttled), and calls `update` with the new state; called during an `update`, the
   * change is queued and applied right after it. Do not call it every frame of an animation: run the
   * animation on `host.motion`, which commits at its end.
   */
  setParams(patch: Partial<V>): void;
  /** Moves the presenter step (1-based). */
  setStep(step: number): void;
  /** Says something in the aria-live region (the shell also says `describe(state)` after changes). */
  announce(message: string): void;
}

/**
 * What the scene's view draws into. `mount` is called only where WebGL works; without it the shell
 * still shows the controls and the derivation (from `derivation` and `describe`) and says that the
 * 3D view is unavailable.
 */
export interface SceneHost<V = AnyParams, M = unknown> {
  readonly viewport: Viewport;
  /** A container beside the derivation for the scene's own DOM: tables, plots, buttons. */
  readonly panel: HTMLElement;
  /**
   * The view's motion clock (src/kit/motion.ts): every animation of the scene runs on it. It owns
   * the ease, the live tick, reduced motion and the commit at the end; the shell stops it at unmount.
   */
  readonly motion: MotionClock<V, Snapshot<V, M>>;
}

/**
 * What changed between the snapshot a scene's `update` had last and the one it gets now, said once
 * by the shell (values compared by value), so no scene compares its parameters by hand.
 */
export interface SceneChange<V = AnyParams> {
  /** The presenter step changed. */
  readonly step: boolean;
  /** The names of the scene's parameters whose values changed. */
  readonly params: ReadonlySet<keyof V & string>;
  /**
   * The step changed and no parameter did: a step reached by keys, a button or a message (the scene
   * may animate towards the step's preset).
   */
  readonly onlyStep: boolean;
  readonly lang: boolean;
  readonly theme: boolean;
  readonly reducedMotion: boolean;
}

export interface SceneHandle<V = AnyParams, M = unknown> {
  update(snapshot: Snapshot<V, M>, change: SceneChange<V>): void;
  dispose(): void;
}

export interface SceneModule<V = AnyParams, M = unknown> {
  /**
   * Pure: the validated state -> the scene's model (everything the scene computes from it). The shell
   * calls it once per state and passes the result, as `snapshot.model`, to all the functions below.
   */
  model(state: SceneState<V>): M;
  /** Builds the view (and any panel DOM) and returns its handle. */
  mount(host: SceneHost<V, M>, snapshot: Snapshot<V, M>, ctx: SceneContext<V>): SceneHandle<V, M>;
  /**
   * The computed values the scene shows, for `qlab:state`'s `derived` (plain JSON: numbers, arrays,
   * strings, booleans, null). Every scene with an orientation includes `quaternion` (scalar first).
   */
  derive(snapshot: Snapshot<V, M>): Record<string, unknown>;
  /** The derivation panel's lines for this state (language from `snapshot.lang`). */
  derivation(snapshot: Snapshot<V, M>): readonly DerivationLine[];
  /** One or two sentences that say the state in words, for the aria-live region. */
  describe(snapshot: Snapshot<V, M>): string;
}

/**
 * A scene's `mount` as the contract types it: `export const mount: SceneMount<Params, Model> =
 * (host, snapshot, ctx) => { … }` states the signature once, here, for every scene.
 */
export type SceneMount<V = AnyParams, M = unknown> = SceneModule<V, M>['mount'];

/**
 * Declares a scene. The registry (src/app/registry.ts) finds every `src/scenes/<id>/index.ts` by
 * `import.meta.glob` and lists them by `order`, so adding a scene touches no shared file. Keep
 * index.ts small (it is in the main chunk): `load` imports the heavy part, `./scene.ts`.
 */
export function defineScene<const P extends ParamSpecs, M = unknown>(
  def: SceneDefinition<P, M>,
): SceneDefinition {
  if (def.steps.length === 0) throw new RangeError(`defineScene: scene ${def.id} has no steps`);
  // The registry holds every scene under the untyped view; the shell validates values against the
  // specs, so each scene's code can rely on the types `ParamsOf<P>` promises.
  return def as unknown as SceneDefinition;
}
