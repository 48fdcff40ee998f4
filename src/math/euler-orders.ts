/**
 * The Euler orders' names alone (euler.ts has the angles themselves): a module with no work at load,
 * so that the gimbal scene's parameter specs, in the first chunk, take only this list.
 */
import type { EulerOrder } from './types';

/**
 * The 24 order names, as scipy names them: the 12 sequences — Tait–Bryan xyz, xzy, yxz, yzx, zxy,
 * zyx and proper Euler xyx, xzx, yxy, yzy, zxz, zyz — first in lowercase (extrinsic: about the
 * fixed axes) then in uppercase (intrinsic: about the moving axes). The letters name the axes in
 * the order the rotations are applied. Lecture 2.1 h.
 */
// prettier-ignore
export const EULER_ORDERS: readonly EulerOrder[] = Object.freeze([
  'xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx',
  'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz',
  'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX',
  'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ',
] as const);
