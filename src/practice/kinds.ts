/**
 * The registry of answer kinds: each defined once in its own file, found here by name by the code
 * that needs one (the checker, the answer box, the SCORM client), never by a `switch` over kinds.
 */
import type { AnswerKind } from './kind';
import { ANGLE } from './kind-angle';
import { CHOICE, SCENE_STATE } from './kind-choice';
import { COMPLEX, NUMBER } from './kind-number';
import { QUATERNION } from './kind-quaternion';
import { VECTOR } from './kind-vector';
import type { KindName } from './types';

const KINDS: { readonly [K in KindName]: AnswerKind<K> } = {
  quaternion: QUATERNION,
  vector: VECTOR,
  angle: ANGLE,
  number: NUMBER,
  complex: COMPLEX,
  choice: CHOICE,
  'scene-state': SCENE_STATE,
};

/** The kind called `name`. */
export function answerKind<K extends KindName>(name: K): AnswerKind<K> {
  return KINDS[name];
}

/** Every kind's name. */
export const KIND_NAMES = Object.keys(KINDS) as readonly KindName[];
