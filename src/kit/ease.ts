/**
 * Eases: maps from a motion's raw progress u = elapsed / duration in [0, 1] to the progress s that
 * is drawn. Every motion of the lab (a scene's glide to a step, a turn, the camera's framing glide)
 * takes its ease from here; none writes its own polynomial.
 */

/** An ease: u ∈ [0, 1] → s ∈ [0, 1] with s(0) = 0 and s(1) = 1. Inputs outside [0, 1] are clamped. */
export type Ease = (u: number) => number;

/** Smoothstep s = u²(3 − 2u): starts and ends at rest (zero speed at both ends). The default. */
export const smoothstep: Ease = (u) => (u <= 0 ? 0 : u >= 1 ? 1 : u * u * (3 - 2 * u));

/** Constant speed, s = u (a motion whose speed is the point, such as a pass of SLERP). */
export const linear: Ease = (u) => (u <= 0 ? 0 : u >= 1 ? 1 : u);
