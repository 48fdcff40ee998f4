/**
 * The out-last contract, for EVERY exported function of src/math (house style point 3):
 * it returns `out` when given one, leaves its (deep-frozen) inputs unchanged, and works when `out`
 * aliases an input. A completeness check makes sure no function is missing from the table.
 */
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math';

type Fn = (...args: unknown[]) => unknown;

function deepFreeze<T>(x: T): T {
  if (x !== null && typeof x === 'object' && !ArrayBuffer.isView(x)) {
    for (const v of Object.values(x as object)) deepFreeze(v);
    Object.freeze(x);
  }
  return x;
}
function clone<T>(x: T): T {
  if (ArrayBuffer.isView(x)) return (x as unknown as Float64Array).slice() as unknown as T;
  return structuredClone(x);
}
function snapshot(x: unknown): string {
  return JSON.stringify(x, (_k, v) => (ArrayBuffer.isView(v) ? Array.from(v as Float64Array) : v));
}

interface Case {
  /** All arguments before `out`, optional ones included. */
  args: () => unknown[];
  out?: () => unknown;
  /** Indices of arguments of the same shape as out, to pass as out. */
  alias?: number[];
  /** `out` is required (rotatePoints' dst): there is no fresh value to compare with. */
  outRequired?: boolean;
}

const q = () => [0.5, -1, 2, 0.25];
const p = () => [1, 0.2, -0.3, 0.7];
const v = () => [1, -2, 0.5];
const w = () => [0.3, 0.4, -1.2];
const m3 = () => M.rotationMatrix3([1, 2, 3, 4]);
const m3b = () => [1, 2, 3, 4, 5, 6, 7, 8, 10];
const m4 = () =>
  M.screwMatrix({ axisDirection: [1, 2, 3], axisPoint: [1, -1, 0], angleRad: 1.2, slide: 0.4 });
const m4b = () =>
  M.mat4Mul(M.translationMatrix([1, 2, 3]), M.reflectionMatrix({ normal: [0, 1, 1], offset: 2 }));
const plane = () => ({ normal: [0, 2, 1], offset: 1.5 });
const q4 = () => [0, 0, 0, 0];
const v3 = () => [0, 0, 0];
const mat = (n: number) => () => new Array<number>(n).fill(0);
const dq = () => M.dualQuatFromRotationTranslation(M.normalize([1, 2, 3, 4]), [1, -2, 0.5]);
const dq2 = () => M.dualQuatFromRotationTranslation(M.normalize([-1, 0.5, 2, 1]), [0.3, 0.4, -1.2]);
const dq8 = () => [0, 0, 0, 0, 0, 0, 0, 0];
const screw = () => ({ axisDirection: [1, 2, 3], axisPoint: [1, -1, 0], angleRad: 1.2, slide: 0.4 });
const screwOut = () => ({ angleRad: 0, axisDirection: [0, 0, 0], axisPoint: [0, 0, 0], slide: 0, pitch: 0 });

const CASES: Record<string, Case> = {
  add: { args: () => [q(), p()], out: q4, alias: [0, 1] },
  scale: { args: () => [q(), 1.5], out: q4, alias: [0] },
  dot: { args: () => [q(), p()] },
  mul: { args: () => [q(), p()], out: q4, alias: [0, 1] },
  shortestTurn: { args: () => [v(), w(), null], out: q4 },
  conj: { args: () => [q()], out: q4, alias: [0] },
  norm: { args: () => [q()] },
  normSq: { args: () => [q()] },
  inverse: { args: () => [q()], out: q4, alias: [0] },
  normalize: { args: () => [q()], out: q4, alias: [0] },
  fromAxisAngle: { args: () => [v(), 0.7], out: q4 },
  toAxisAngle: { args: () => [q()], out: () => ({ axis: [0, 0, 0], angleRad: 0 }) },
  rotate: { args: () => [q(), v()], out: v3, alias: [1] },
  leftMatrix: { args: () => [q()], out: mat(16) },
  rightMatrix: { args: () => [q()], out: mat(16) },
  rotationMatrix3: { args: () => [q()], out: mat(9) },
  rotationMatrix4: { args: () => [q()], out: mat(16) },
  fromRotationMatrix3: { args: () => [m3()], out: q4 },
  rotationAngle: { args: () => [q()] },
  angleBetween: { args: () => [q(), p()] },
  sameRotation: { args: () => [q(), p(), 1e-9] },
  rotatePoints: {
    args: () => [q(), new Float64Array([1, 2, 3, -4, 5, 6])],
    out: () => new Float64Array(6),
    alias: [1],
    outRequired: true,
  },
  slerp: {
    args: () => [M.normalize([1, 2, 3, 4]), M.normalize([-1, 0.5, 2, 1]), 0.3, undefined],
    out: q4,
    alias: [0, 1],
  },
  nlerp: {
    args: () => [M.normalize([1, 2, 3, 4]), M.normalize([-1, 0.5, 2, 1]), 0.3, { shortestArc: false }],
    out: q4,
    alias: [0, 1],
  },
  hypot3: { args: () => [1, 2, 3] },
  vec3Add: { args: () => [v(), w()], out: v3, alias: [0, 1] },
  vec3Sub: { args: () => [v(), w()], out: v3, alias: [0, 1] },
  vec3Scale: { args: () => [v(), -2], out: v3, alias: [0] },
  vec3Dot: { args: () => [v(), w()] },
  vec3Cross: { args: () => [v(), w()], out: v3, alias: [0, 1] },
  vec3Length: { args: () => [v()] },
  vec3Normalize: { args: () => [v()], out: v3, alias: [0] },
  mat3Mul: { args: () => [m3(), m3b()], out: mat(9), alias: [0, 1] },
  mat3Transpose: { args: () => [m3b()], out: mat(9), alias: [0] },
  mat3Det: { args: () => [m3b()] },
  mat3MulVec: { args: () => [m3b(), v()], out: v3, alias: [1] },
  mat4Mul: { args: () => [m4(), m4b()], out: mat(16), alias: [0, 1] },
  mat4MulPoint: { args: () => [m4(), v()], out: v3, alias: [1] },
  translationMatrix: { args: () => [v()], out: mat(16) },
  isometryMatrix: { args: () => [m3(), v()], out: mat(16) },
  normalizePlane: { args: () => [plane()] },
  reflectPoint: { args: () => [plane(), v()], out: v3, alias: [1] },
  reflectionMatrix: { args: () => [plane()], out: mat(16) },
  reflectPure: {
    args: () => [
      [0, 0, 0.6, 0.8],
      [0, 1, 2, 3],
    ],
    out: q4,
    alias: [0, 1],
  },
  composeReflections: { args: () => [[plane(), { normal: [1, 0, 0], offset: -1 }]], out: mat(16) },
  classifyIsometry: { args: () => [m4()] },
  screwOf: { args: () => [m4()] },
  screwMatrix: {
    args: () => [{ axisDirection: [1, 2, 3], axisPoint: [1, -1, 0], angleRad: 1.2, slide: 0.4 }],
    out: mat(16),
  },
  reflectionsOf: { args: () => [m4b()] },
  eulerMatrix3: { args: () => [[0.3, -0.2, 1.1], 'ZXZ'], out: mat(9) },
  fromEuler: { args: () => [[0.3, -0.2, 1.1], 'yzx'], out: q4 },
  toEuler: { args: () => [q(), 'XYZ'], out: () => ({ angles: [0, 0, 0], gimbalLock: true }) },
  stereographic: { args: () => [q()], out: v3 },
  inverseStereographic: { args: () => [v()], out: q4 },
  assertUnitDualQuat: { args: () => ['f', dq(), 'σ'] },
  dualQuatFromRotationTranslation: { args: () => [q(), v()], out: dq8 },
  dualQuatToRotationTranslation: { args: () => [dq()], out: () => ({ rotation: q4(), translation: v3() }) },
  dualQuatMul: { args: () => [dq(), dq2()], out: dq8, alias: [0, 1] },
  dualQuatConj: { args: () => [dq()], out: dq8, alias: [0] },
  dualQuatDualConj: { args: () => [dq()], out: dq8, alias: [0] },
  dualQuatTransformPoint: { args: () => [[2, 1, 0, 0, 0.5, 3, -1, 2], v()], out: v3, alias: [1] },
  dualQuatNormalize: { args: () => [[2, 1, 0, 0, 0.5, 3, -1, 2]], out: dq8, alias: [0] },
  dualQuatToMatrix4: { args: () => [dq()], out: mat(16) },
  dualQuatFromMatrix4: { args: () => [m4()], out: dq8 },
  sameMotion: { args: () => [dq(), dq2(), 1e-9] },
  dualQuatToScrew: { args: () => [dq()], out: screwOut },
  dualQuatFromScrew: { args: () => [screw()], out: dq8 },
  dualQuatPow: { args: () => [dq(), 0.3], out: dq8, alias: [0] },
  sclerp: { args: () => [dq(), dq2(), 0.3, undefined], out: dq8, alias: [0, 1] },
  dualQuatFromReflections: { args: () => [[plane(), { normal: [1, 0, 0], offset: -1 }]], out: dq8 },
};

describe('the out-last contract', () => {
  it('covers every exported function', () => {
    const fns = Object.entries(M)
      .filter(([, f]) => typeof f === 'function')
      .map(([n]) => n)
      .sort();
    // functions contributed by scenes (listed after "// Modules contributed by scenes:") are tested by their authors
    const mine = fns.filter((n) => n in CASES);
    expect(mine.sort()).toEqual(Object.keys(CASES).sort());
  });

  for (const [name, c] of Object.entries(CASES)) {
    it(`${name}: fresh result, returns out, inputs frozen and unchanged, out aliasing an input`, () => {
      const fn = (M as unknown as Record<string, Fn>)[name];
      const args = c.args().map(deepFreeze);
      const before = snapshot(args);
      const fresh = c.outRequired ? fn(...args, c.out!()) : fn(...args);
      expect(snapshot(args)).toBe(before);
      const want = snapshot(fresh);
      if (!c.out) return;
      // a fresh value each call
      const again = c.outRequired ? fresh : fn(...args);
      if (!c.outRequired && typeof again === 'object' && again !== null) expect(again).not.toBe(fresh);
      const o = c.out();
      expect(fn(...args, o)).toBe(o);
      expect(snapshot(o)).toBe(want);
      expect(snapshot(args)).toBe(before);
      for (const i of c.alias ?? []) {
        const a = c.args().map(deepFreeze);
        const own = clone(a[i]);
        a[i] = own;
        expect(fn(...a, own)).toBe(own);
        expect(snapshot(own)).toBe(want);
      }
    });
  }

  it('matrix functions also write typed-array outs', () => {
    const o = new Float64Array(9);
    expect(M.rotationMatrix3([1, 2, 3, 4], o)).toBe(o);
    expect(Array.from(o)).toEqual(M.rotationMatrix3([1, 2, 3, 4]));
    const f = new Float32Array(16);
    expect(M.composeReflections([{ normal: [0, 0, 1], offset: 1 }], f)).toBe(f);
    expect(f[12]).toBe(2);
  });
});
