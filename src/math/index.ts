/**
 * src/math: the quaternion module of Quaternion Lab, the lecture "Quaternions and Rigid Movements in
 * 3D" in code, with the conventions and corrections of docs/lecture-notes.md. Pure TypeScript: no three.js, no DOM.
 *
 * Conventions (said once; details in types.ts):
 * - Quaternions scalar first, q = (a0, x) = [a0, a1, a2, a3]; Hamilton's product, ij = k.
 * - Active rotations x ↦ q x q⁻¹ (right-hand rule: counterclockwise seen from the tip of the axis).
 * - Matrices row-major as the lecture prints them (m[r * n + c]), acting on column vectors; an
 *   isometry's 4x4 is [[1, 0], [v, A]], homogeneous coordinate first.
 * - Planes x·n = d; compositions read right to left (S2∘S1: plane 1 first).
 * - Euler orders as scipy: lowercase extrinsic, uppercase intrinsic; default 'xyz' is
 *   M = Rz(ψ) Ry(φ) Rx(θ) for [θ, φ, ψ].
 * - Every function returns a fresh value or writes and returns an optional `out`, its last argument,
 *   which may alias an input. Angles in radians. Thresholds live in tolerances.ts.
 */
export * from './types';
export * from './tolerances';
export * from './vec3';
export * from './quat';
export * from './quat-matrix';
export * from './mat';
export * from './slerp';
export * from './isometry';
export * from './reflection';
export * from './euler';
export * from './stereographic';

// Modules contributed by scenes:
export * from './euler-rates';
export * from './euler-equivalent';
export * from './interpolation';
export * from './double-cover';
export * from './complex';
export * from './mobius';
export * from './hopf';
export * from './turn';
export * from './dual-quat';
export * from './dual-quat-screw';
