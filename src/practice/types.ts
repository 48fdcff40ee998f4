/**
 * The practice core's types: answer specs (what an exercise asks for, and how strictly), the values
 * each answer kind reads, and the results of parsing and checking. Conventions as src/math:
 * quaternions scalar first [a0, a1, a2, a3], angles in radians inside (degrees only where a
 * student reads or types them), the active rotation x ↦ q x q⁻¹.
 */
import type { Complex } from '../math/complex';
import type { Quat, Vec3 } from '../math/types';
import type { Lang, ParamValue, Text } from '../kit/types';

export type { Lang, Text };

/** The six scenes, the exercises' homes. */
export type SceneId = 'algebra' | 'reflections' | 'gimbal' | 'double-cover' | 'slerp' | 'stereographic';

/**
 * A quaternion answer. `match`: `exact` (this very quaternion, sign included), `rotation` (q or −q:
 * the question is about the rotation R_q), `scaled` (any non-zero real multiple λq: R_λq = R_q, so a
 * question about a rotation may allow an unnormalised answer). `tolerance` per component (after
 * normalising both for `scaled`).
 */
export interface QuaternionSpec {
  readonly kind: 'quaternion';
  readonly match?: 'exact' | 'rotation' | 'scaled';
  readonly tolerance?: number;
}
/** A vector of ℝ³, within `tolerance` per component. */
export interface VectorSpec {
  readonly kind: 'vector';
  readonly tolerance?: number;
}
/**
 * An angle, asked in `unit` (a bare number is read in it), within `tolerance` in that unit; with
 * `modulo`, angles that differ by whole turns (360°) are equal.
 */
export interface AngleSpec {
  readonly kind: 'angle';
  readonly unit: 'deg' | 'rad';
  readonly tolerance?: number;
  readonly modulo?: boolean;
}
/** A real number within `tolerance`. */
export interface NumberSpec {
  readonly kind: 'number';
  readonly tolerance?: number;
}
/** A complex number a + b i within `tolerance` per part. */
export interface ComplexSpec {
  readonly kind: 'complex';
  readonly tolerance?: number;
}
/** One of a fixed list of options, each with an id, a label (en, es) and optional TeX (from our data). */
export interface ChoiceOption {
  readonly id: string;
  readonly label: Text;
  readonly tex?: string;
}
export interface ChoiceSpec {
  readonly kind: 'choice';
  readonly options: readonly ChoiceOption[];
}
/**
 * A state of the scene ("make the figure with the handles"): the scene hands over the values of
 * `params` (its own parameter names), and the exercise's checker judges them. `tolerance` is the
 * one the statement states (per coordinate of the resulting motion).
 */
export interface SceneStateSpec {
  readonly kind: 'scene-state';
  readonly params: readonly string[];
  readonly tolerance?: number;
  /** The statement's sentence on the tolerance, with a `{tol}` slot (what is compared, in its unit). */
  readonly note: Text;
}

export type AnswerSpec =
  QuaternionSpec | VectorSpec | AngleSpec | NumberSpec | ComplexSpec | ChoiceSpec | SceneStateSpec;

/** A scene's parameter values, as the scene hands them over. */
export type SceneParams = Readonly<Record<string, ParamValue>>;

/** What each kind reads: angles in radians, a choice as its option id. */
export interface AnswerValues {
  quaternion: Quat;
  vector: Vec3;
  angle: number;
  number: number;
  complex: Complex;
  choice: string;
  'scene-state': SceneParams;
}
export type KindName = AnswerSpec['kind'];
export type SpecOf<K extends KindName> = Extract<AnswerSpec, { kind: K }>;
export type ValueOf<K extends KindName> = AnswerValues[K];

/** A parse: the value, or a message in the reader's language that says what does not parse. */
export type Parsed<V> =
  { readonly ok: true; readonly value: V } | { readonly ok: false; readonly message: string };

/** A checker's verdict: `score` in [0, 1]; `feedbackKey` names a mistake or an exercise's own note. */
export interface CheckResult {
  readonly correct: boolean;
  readonly score: number;
  readonly feedbackKey?: string;
}
