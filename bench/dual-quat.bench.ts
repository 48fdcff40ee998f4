/**
 * `npm run bench`: src/math's dual quaternions against gl-matrix's quat2 on the same inputs, in one
 * run, the way bench/math.bench.ts compares the quaternion kernels.
 *
 * Kernels: the product (dualQuatMul against quat2.multiply) and moving a point (dualQuatTransformPoint
 * against gl-matrix's fastest correct way: quat2.getTranslation, vec3.transformQuat on the real part
 * (the first four entries of a quat2 are its rotation, so no copy), vec3.add). gl-matrix has no
 * ScLERP; the last group sets ours beside quat2.lerp + quat2.normalize (a different, cheaper path
 * that is not constant speed), to show what the screw costs. Our `out` variants compute in float64
 * on plain arrays; gl-matrix stores in Float32Array by default (glMatrix.ARRAY_TYPE), so it rounds
 * every stored result to float32.
 *
 * Each timed call runs a batch of BATCH operations over 1024 pre-built inputs (deterministic PRNG),
 * so the harness overhead is shared by all peers. At the end a summary prints ns/op and the ratio to
 * gl-matrix's fastest row in the group (ratio ≤ 1: as fast as gl-matrix or faster).
 */
import { glMatrix, quat2 as glQuat2, vec3 as glVec3 } from 'gl-matrix';
import { afterAll, bench, describe } from 'vitest';
import * as M from '../src/math';
import type { DualQuat, MutDualQuat, MutVec3, Vec3 } from '../src/math';
import { mulberry32 } from '../tests/seeded-random';

// Vite's SSR transform turns `M.f(...)` into a getter call at every call: bind the functions once.
const { dualQuatMul, dualQuatTransformPoint, dualQuatFromRotationTranslation, sclerp, normalize } = M;
const { multiply: glMul, getTranslation: glGetTranslation, lerp: glLerp, normalize: glNormalize } = glQuat2;
const { transformQuat: glTransformQuat, add: glAdd } = glVec3;

const N = 1024;
const BATCH = 256;

const rnd = mulberry32(20261214);
const r = () => rnd() * 2 - 1;

const A: DualQuat[] = [];
const B: DualQuat[] = [];
const V: Vec3[] = [];
const T: number[] = [];
for (let i = 0; i < N; i++) {
  A.push(dualQuatFromRotationTranslation(normalize([r(), r(), r(), r()]), [r() * 10, r() * 10, r() * 10]));
  B.push(dualQuatFromRotationTranslation(normalize([r(), r(), r(), r()]), [r() * 10, r() * 10, r() * 10]));
  V.push([r() * 10, r() * 10, r() * 10]);
  T.push(rnd());
}
/** gl-matrix's quat2 layout: [x, y, z, w, dx, dy, dz, dw]. */
const gl = (s: DualQuat) => [s[1], s[2], s[3], s[0], s[5], s[6], s[7], s[4]];
// gl-matrix: its default storage (Float32Array) only, so its functions see one array type (as in
// bench/math.bench.ts, where it is called the same way)
const glA = A.map((s) =>
  glQuat2.fromValues(...(gl(s) as [number, number, number, number, number, number, number, number])),
);
const glB = B.map((s) =>
  glQuat2.fromValues(...(gl(s) as [number, number, number, number, number, number, number, number])),
);
const glV = V.map((v) => glVec3.fromValues(v[0], v[1], v[2]));

// outputs (allocated once)
const oD: MutDualQuat = [0, 0, 0, 0, 0, 0, 0, 0];
const oV: MutVec3 = [0, 0, 0];
const glOD = glQuat2.create();
const glOV = glVec3.create();
const glOT = glVec3.create();

let sink = 0;

type Peer = 'ours' | 'gl-matrix';
interface Case {
  group: string;
  name: string;
  peer: Peer;
  fn: () => void;
}

const CASES: Case[] = [
  {
    group: 'mul',
    name: 'ours dualQuatMul(σ, τ, out)',
    peer: 'ours',
    fn: () => {
      for (let k = 0, i = (sink & 1023) >>> 0; k < BATCH; k++, i = (i + 1) & 1023)
        dualQuatMul(A[i], B[i], oD);
      sink += oD[0] !== 0 ? 1 : 0;
    },
  },
  {
    group: 'mul',
    name: 'gl-matrix quat2.multiply (Float32Array)',
    peer: 'gl-matrix',
    fn: () => {
      for (let k = 0, i = (sink & 1023) >>> 0; k < BATCH; k++, i = (i + 1) & 1023)
        glMul(glOD, glA[i], glB[i]);
      sink += glOD[3] !== 0 ? 1 : 0;
    },
  },
  {
    group: 'transformPoint',
    name: 'ours dualQuatTransformPoint(σ, x, out)',
    peer: 'ours',
    fn: () => {
      for (let k = 0, i = (sink & 1023) >>> 0; k < BATCH; k++, i = (i + 1) & 1023)
        dualQuatTransformPoint(A[i], V[i], oV);
      sink += oV[0] !== 0 ? 1 : 0;
    },
  },
  {
    group: 'transformPoint',
    name: 'gl-matrix getTranslation + transformQuat + add (Float32Array)',
    peer: 'gl-matrix',
    fn: () => {
      for (let k = 0, i = (sink & 1023) >>> 0; k < BATCH; k++, i = (i + 1) & 1023) {
        glGetTranslation(glOT, glA[i]);
        glTransformQuat(glOV, glV[i], glA[i] as unknown as Float32Array);
        glAdd(glOV, glOV, glOT);
      }
      sink += glOV[0] !== 0 ? 1 : 0;
    },
  },
  {
    group: 'interpolate (not the same path)',
    name: 'ours sclerp(σ0, σ1, t, undefined, out): the screw, constant speed',
    peer: 'ours',
    fn: () => {
      for (let k = 0, i = (sink & 1023) >>> 0; k < BATCH; k++, i = (i + 1) & 1023)
        sclerp(A[i], B[i], T[i], undefined, oD);
      sink += oD[0] !== 0 ? 1 : 0;
    },
  },
  {
    group: 'interpolate (not the same path)',
    name: 'gl-matrix quat2.lerp + normalize (Float32Array): no constant speed',
    peer: 'gl-matrix',
    fn: () => {
      for (let k = 0, i = (sink & 1023) >>> 0; k < BATCH; k++, i = (i + 1) & 1023) {
        glLerp(glOD, glA[i], glB[i], T[i]);
        glNormalize(glOD, glOD);
      }
      sink += glOD[3] !== 0 ? 1 : 0;
    },
  },
];

const groups = [...new Set(CASES.map((c) => c.group))];
for (const g of groups) {
  describe(`dual quaternions: ${g}`, () => {
    for (const c of CASES.filter((x) => x.group === g)) bench(c.name, c.fn, { time: 400, warmupTime: 100 });
  });
}

/** CPU time of this process in ms (user + system): it does not count the time other processes hold the cores. */
function cpuMs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}

/** ns per operation: 15 rounds, the cases of a group interleaved, ~20 ms of CPU each; the best round counts. */
function nsPerOp(cs: Case[]): Map<Case, number> {
  const best = new Map<Case, number>(cs.map((c) => [c, Infinity]));
  for (const c of cs) for (let k = 0; k < 50; k++) c.fn();
  for (let round = 0; round < 15; round++) {
    for (const c of cs) {
      let calls = 0;
      const t0 = cpuMs();
      let t1 = t0;
      while (t1 - t0 < 20) {
        for (let k = 0; k < 4; k++) c.fn();
        calls += 4;
        t1 = cpuMs();
      }
      best.set(c, Math.min(best.get(c)!, ((t1 - t0) * 1e6) / (calls * BATCH)));
    }
  }
  return best;
}

afterAll(() => {
  const rows: string[] = [''];
  rows.push(
    `src/math dual quaternions vs gl-matrix quat2 ${glMatrix.ARRAY_TYPE === Float32Array ? '(default Float32Array storage)' : ''}, Node ${process.version}`,
  );
  rows.push(
    'ratio = ns/op divided by the fastest gl-matrix row in the same group; ≤ 1.00: as fast or faster',
  );
  rows.push('');
  rows.push(
    `${'group'.padEnd(32)} ${'implementation'.padEnd(70)} ${'ns/op'.padStart(9)} ${'ratio'.padStart(7)}`,
  );
  for (const g of groups) {
    const cs = CASES.filter((x) => x.group === g);
    const t = nsPerOp(cs);
    const peerBest = Math.min(...cs.filter((c) => c.peer === 'gl-matrix').map((c) => t.get(c)!));
    for (const c of cs) {
      const ns = t.get(c)!;
      rows.push(
        `${g.padEnd(32)} ${c.name.padEnd(70)} ${ns.toFixed(2).padStart(9)} ${(ns / peerBest).toFixed(2).padStart(7)}`,
      );
    }
  }
  rows.push(`(sink ${sink > 0 ? 'ok' : '0'})`);
  console.log(rows.join('\n'));
});
