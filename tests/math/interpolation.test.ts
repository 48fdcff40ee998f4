import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  angleBetween,
  EULER_ORDERS,
  fromEuler,
  mul,
  nlerp,
  normalize,
  slerp,
  toEuler,
  type EulerOrder,
  type MutQuat,
  type Quat,
} from '../../src/math';
import {
  eulerAngularSpeed,
  greatCircleBasis,
  integrate01,
  mulF32,
  nlerpAngularSpeed,
  nlerpSafe,
  planeCoordinates,
  precisionDrift,
  slerpAngularSpeed,
  slerpArc,
  slerpF32,
  slerpRounded,
  slerpWeights,
} from '../../src/math/interpolation';
import { unitQuat } from '../arbitraries';

const tIn01 = fc.double({ min: 0, max: 1, noNaN: true });

/** |ω| = 2|q′| by a central difference of a unit path. */
function numericSpeed(path: (t: number) => Quat, t: number, h = 1e-5): number {
  const a = path(Math.max(0, t - h));
  const b = path(Math.min(1, t + h));
  const dt = Math.min(1, t + h) - Math.max(0, t - h);
  // q and −q are one rotation: align b with a before differencing.
  const s = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  return (2 * Math.hypot(s * b[0] - a[0], s * b[1] - a[1], s * b[2] - a[2], s * b[3] - a[3])) / dt;
}

function negate(q: Quat): Quat {
  return [-q[0], -q[1], -q[2], -q[3]];
}

function finiteDeep(x: unknown): boolean {
  if (typeof x === 'number') return Number.isFinite(x);
  if (Array.isArray(x) || ArrayBuffer.isView(x)) return Array.from(x as ArrayLike<unknown>).every(finiteDeep);
  if (x && typeof x === 'object') return Object.values(x).every(finiteDeep);
  return true;
}

describe('slerpArc and slerpWeights', () => {
  it('θ matches arccos of the (flipped) dot and the weights rebuild slerp', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tIn01, fc.boolean(), (qs, qf, t, shortestArc) => {
        const arc = slerpArc(qs, qf, { shortestArc });
        const d = qs[0] * qf[0] + qs[1] * qf[1] + qs[2] * qf[2] + qs[3] * qf[3];
        expect(arc.dot).toBeCloseTo(d, 14);
        expect(arc.flipped).toBe(shortestArc && d < 0);
        const dEff = arc.flipped ? -d : d;
        if (Math.abs(dEff) < 0.99) expect(arc.theta).toBeCloseTo(Math.acos(dEff), 10);
        // Below sin θ = 1e-8 slerp renormalises (the weights are huge and cancel): compare above it.
        // Near the long way round (θ near π) sin((1 − t)θ) is known to about 1e-16 absolutely while
        // sin θ is small, so each weight carries an error of about 1e-16 / sin θ: the tolerance grows
        // so (fast-check found [−1, 0, 0, 0] to [1 − 8e-15, 0, −1.3e-7, 0], 5.0e-10 apart).
        if (arc.regime === 'general' && arc.sinTheta > 1e-7) {
          const [a, m] = slerpWeights(arc, t);
          const sg = arc.flipped ? -1 : 1;
          const q = slerp(qs, qf, t, { shortestArc });
          const tol = 5e-10 + 1e-15 / arc.sinTheta;
          for (let i = 0; i < 4; i++)
            expect(Math.abs(a * qs[i] + m * sg * qf[i] - q[i])).toBeLessThanOrEqual(tol);
        }
      }),
      { examples: [[[-1, 0, 0, 0], [0.999999999999992, 0, -1.272021103644248e-7, 0], 0, false]] },
    );
  });

  it('does not flip on the tie qs·qf = 0 and says which regime the ends are in', () => {
    expect(slerpArc([1, 0, 0, 0], [0, 1, 0, 0]).flipped).toBe(false);
    expect(slerpArc([1, 0, 0, 0], [0, 1, 0, 0]).theta).toBeCloseTo(Math.PI / 2, 15);
    expect(slerpArc([1, 0, 0, 0], [1, 0, 0, 0]).regime).toBe('near-equal');
    expect(slerpArc([1, 0, 0, 0], [-1, 0, 0, 0]).regime).toBe('near-equal'); // flipped onto qs
    expect(slerpArc([1, 0, 0, 0], [-1, 0, 0, 0], { shortestArc: false }).regime).toBe('antipodal');
    const [a, m] = slerpWeights(slerpArc([1, 0, 0, 0], [1, 0, 0, 0]), 0.3);
    expect(a).toBeCloseTo(0.7, 15);
    expect(m).toBeCloseTo(0.3, 15);
  });

  it('refuses ends that are not unit quaternions', () => {
    expect(() => slerpArc([2, 0, 0, 0], [1, 0, 0, 0])).toThrow(RangeError);
    expect(() => slerpArc([1, 0, 0, 0], [0, 0, 0, 0])).toThrow(/unit/);
  });
});

describe('angular speeds', () => {
  it('SLERP: |ω| = 2θ at every t (flat within 1e-9) and agrees with a central difference of slerp', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), (qs, qf, shortestArc) => {
        const arc = slerpArc(qs, qf, { shortestArc });
        const speeds = [0, 0.1, 0.25, 0.5, 0.77, 0.9, 1].map((t) =>
          slerpAngularSpeed(qs, qf, t, { shortestArc }),
        );
        const expected = arc.regime === 'antipodal' ? 2 * Math.PI : 2 * arc.theta;
        for (const v of speeds) expect(Math.abs(v - expected)).toBeLessThan(1e-9);
        if (arc.regime === 'general' && arc.sinTheta > 1e-3) {
          const num = numericSpeed((t) => slerp(qs, qf, t, { shortestArc }), 0.37);
          expect(Math.abs(num - speeds[0])).toBeLessThan(1e-6 * Math.max(1, expected));
        }
      }),
    );
  });

  it('SLERP at the degenerate ends: qf = ±qs, θ → 0, qs·qf = 0', () => {
    const qs = normalize([0.3, -0.2, 0.9, 0.1]);
    expect(slerpAngularSpeed(qs, qs, 0.5)).toBe(0);
    expect(slerpAngularSpeed(qs, negate(qs), 0.5)).toBe(0);
    expect(slerpAngularSpeed(qs, negate(qs), 0.5, { shortestArc: false })).toBeCloseTo(2 * Math.PI, 12);
    // The antipodal path slerp follows really has that speed.
    const num = numericSpeed((t) => slerp(qs, negate(qs), t, { shortestArc: false }), 0.4);
    expect(num).toBeCloseTo(2 * Math.PI, 6);
    const tiny = normalize([qs[0] + 1e-9, qs[1], qs[2] - 1e-9, qs[3]]);
    const v = slerpAngularSpeed(qs, tiny, 0.3);
    expect(v).toBeCloseTo(2 * slerpArc(qs, tiny).theta, 15);
    expect(slerpAngularSpeed([1, 0, 0, 0], [0, 1, 0, 0], 0.5)).toBeCloseTo(Math.PI, 14);
  });

  it('NLERP: agrees with a central difference of src/math nlerp, is not flat, and has the same total as SLERP', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tIn01, (qs, qf, t) => {
        const tt = 0.02 + 0.96 * t;
        const num = numericSpeed((u) => nlerp(qs, qf, u), tt);
        expect(Math.abs(num - nlerpAngularSpeed(qs, qf, tt))).toBeLessThan(1e-5 * Math.max(1, num));
      }),
    );
    const qs: Quat = [1, 0, 0, 0];
    const qf = normalize([0.2, 0.9, 0.3, -0.2]);
    const ends = nlerpAngularSpeed(qs, qf, 0);
    const middle = nlerpAngularSpeed(qs, qf, 0.5);
    expect(middle).toBeGreaterThan(ends * 1.5);
    const totalN = integrate01((u) => nlerpAngularSpeed(qs, qf, u), 256);
    const totalS = integrate01((u) => slerpAngularSpeed(qs, qf, u), 256);
    expect(totalS).toBeCloseTo(2 * slerpArc(qs, qf).theta, 12);
    expect(totalN).toBeCloseTo(totalS, 6);
  });

  it('NLERP with antipodal ends and no flip: zero speed, and nlerpSafe does not throw at the chord zero', () => {
    const qs = normalize([0.5, 0.1, -0.7, 0.2]);
    const qf = negate(qs);
    expect(() => nlerp(qs, qf, 0.5, { shortestArc: false })).toThrow(RangeError);
    const q = nlerpSafe(qs, qf, 0.5, { shortestArc: false });
    expect(q).toEqual([...qs]);
    for (const t of [0, 0.2, 0.5, 0.8, 1])
      expect(nlerpAngularSpeed(qs, qf, t, { shortestArc: false })).toBeLessThan(1e-12);
    fc.assert(
      fc.property(unitQuat, unitQuat, tIn01, fc.boolean(), (a, b, t, shortestArc) => {
        const mine = nlerpSafe(a, b, t, { shortestArc });
        let ref: MutQuat;
        try {
          ref = nlerp(a, b, t, { shortestArc });
        } catch {
          return;
        }
        for (let i = 0; i < 4; i++) expect(mine[i]).toBeCloseTo(ref[i], 14);
      }),
    );
  });

  it('Euler LERP: the Euler-rate formula agrees with a central difference of fromEuler, for all 24 orders', () => {
    const angle = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(
        fc.tuple(angle, angle, angle),
        fc.tuple(angle, angle, angle),
        fc.constantFrom(...(EULER_ORDERS as readonly EulerOrder[])),
        tIn01,
        (a, b, order, t) => {
          const path = (u: number): Quat =>
            fromEuler([a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])], order);
          const tt = 0.05 + 0.9 * t;
          const num = numericSpeed(path, tt);
          expect(Math.abs(num - eulerAngularSpeed(a, b, tt, order))).toBeLessThan(1e-5 * Math.max(1, num));
        },
      ),
      { numRuns: 300 },
    );
  });

  it("Euler LERP in the lecture's order: |ω|² = θ′² + φ′² + ψ′² − 2θ′ψ′ sin φ", () => {
    const a: [number, number, number] = [0.3, -0.4, 1.2];
    const b: [number, number, number] = [-0.8, 0.9, 0.1];
    for (const t of [0, 0.3, 0.6, 1]) {
      const r = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
      const phi = a[1] + t * r[1];
      const expected = Math.sqrt(r[0] ** 2 + r[1] ** 2 + r[2] ** 2 - 2 * r[0] * r[2] * Math.sin(phi));
      expect(eulerAngularSpeed(a, b, t)).toBeCloseTo(expected, 14);
    }
    expect(() => eulerAngularSpeed(a, b, 0.5, 'abc' as EulerOrder)).toThrow(RangeError);
  });

  it('no path turns less than the angle between its ends; the SLERP total is that angle (short arc)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (qs, qf) => {
        const between = angleBetween(qs, qf);
        const es = toEuler(qs).angles;
        const ef = toEuler(qf).angles;
        const totalE = integrate01((u) => eulerAngularSpeed(es, ef, u), 256);
        const totalS = integrate01((u) => slerpAngularSpeed(qs, qf, u), 64);
        expect(totalS).toBeCloseTo(between, 9);
        expect(totalE).toBeGreaterThan(between - 1e-6);
      }),
      { numRuns: 60 },
    );
  });

  it('integrate01 is Simpson (exact for cubics) and refuses odd interval counts', () => {
    expect(integrate01((t) => t * t * t - 2 * t + 1, 2)).toBeCloseTo(0.25, 15);
    expect(() => integrate01((t) => t, 3)).toThrow(RangeError);
  });
});

describe('the plane of the arc', () => {
  it('is orthonormal, puts q_s at (1, 0), q_f at angle arccos(qs·qf), and the SLERP path on the unit circle', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), (qs, qf, shortestArc) => {
        const b = greatCircleBasis(qs, qf);
        const dot = (p: Quat, q: Quat): number => p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
        expect(dot(b.e1, b.e1)).toBeCloseTo(1, 12);
        expect(dot(b.e2, b.e2)).toBeCloseTo(1, 12);
        expect(Math.abs(dot(b.e1, b.e2))).toBeLessThan(1e-12);
        const [x, y] = planeCoordinates(b, qf);
        expect(y).toBeGreaterThanOrEqual(-1e-12);
        expect(Math.hypot(x, y)).toBeCloseTo(1, 9);
        // Nearly parallel ends: the plane's direction is as noisy as slerp's own (tested below).
        if (slerpArc(qs, qf, { shortestArc: false }).sinTheta < 1e-6) return;
        for (const t of [0.2, 0.5, 0.9]) {
          const [u, v] = planeCoordinates(b, slerp(qs, qf, t, { shortestArc }));
          expect(Math.hypot(u, v)).toBeCloseTo(1, 9);
        }
      }),
    );
  });

  it('for q_f = ±q_s uses the circle through q_s·i, as slerp does for antipodal ends', () => {
    const qs = normalize([0.5, 0.1, -0.7, 0.2]);
    for (const qf of [qs, negate(qs)]) {
      const b = greatCircleBasis(qs, qf);
      const qsi = mul(qs, [0, 1, 0, 0]);
      for (let i = 0; i < 4; i++) expect(b.e2[i]).toBeCloseTo(qsi[i], 12);
      expect(finiteDeep(b)).toBe(true);
    }
  });
});

describe('float32 emulation', () => {
  const isF32 = (q: ArrayLike<number>): boolean => Array.from(q).every((x) => Math.fround(x) === x);

  it('mulF32 rounds every result to float32 and stays within float32 resolution of mul', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (p, q) => {
        const a = mulF32(p, q);
        const b = mul(p, q);
        expect(isF32(a)).toBe(true);
        for (let i = 0; i < 4; i++) expect(Math.abs(a[i] - b[i])).toBeLessThan(1e-6);
      }),
    );
    const p: MutQuat = [0.5, 0.5, 0.5, 0.5];
    expect(mulF32(p, [0, 1, 0, 0], p)).toBe(p); // aliasing out
  });

  it('slerpF32 is within about 3e-7 rad of slerp (docs/lecture-notes.md §4.4), exact at the ends, float32 throughout', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, tIn01, fc.boolean(), (qs, qf, t, shortestArc) => {
        const a = slerpF32(qs, qf, t, { shortestArc });
        expect(isF32(a)).toBe(true);
        const arc = slerpArc(qs, qf, { shortestArc });
        if (arc.regime !== 'general' || arc.sinTheta < 1e-3) return;
        // A dot of denormal size rounds to ±0 in float32, so the two may decide the short-arc tie apart.
        if (Math.abs(arc.dot) < 1e-30) return;
        expect(angleBetween(a, slerp(qs, qf, t, { shortestArc }))).toBeLessThan(2e-6);
      }),
    );
    const qs = normalize([0.3, -0.2, 0.9, 0.1]);
    const qf = normalize([-0.1, 0.7, 0.2, -0.5]);
    expect(slerpF32(qs, qf, 0)).toEqual(qs.map(Math.fround));
    expect(finiteDeep(slerpF32(qs, qs, 0.5))).toBe(true);
    expect(finiteDeep(slerpF32(qs, negate(qs), 0.5, { shortestArc: false }))).toBe(true);
  });

  it("slerpF32 is slerp's algorithm step for step: with no rounding it IS slerp, bit for bit, on every branch", () => {
    const identity = (x: number): number => x;
    const check = (qs: Quat, qf: Quat, t: number, shortestArc: boolean): void => {
      const a = slerpRounded(identity, qs, qf, t, { shortestArc });
      const b = slerp(qs, qf, t, { shortestArc });
      for (let i = 0; i < 4; i++) expect(Object.is(a[i], b[i]), `${qs} ${qf} ${t} ${shortestArc}`).toBe(true);
    };
    fc.assert(
      fc.property(unitQuat, unitQuat, tIn01, fc.boolean(), (qs, qf, t, shortestArc) =>
        check(qs, qf, t, shortestArc),
      ),
      { numRuns: 500 },
    );
    // Every branch: the arccos form, the half-angle form near 0 and near π, qf = qs, the antipodal
    // circle, the renormalised nearly antipodal ends, the tie, the exact ends.
    const qs = normalize([0.5, 0.1, -0.7, 0.2]);
    const cases: Quat[] = [
      qs,
      negate(qs),
      normalize([qs[0] + 1e-9, qs[1], qs[2] - 1e-9, qs[3]]),
      normalize([-qs[0] + 1e-10, -qs[1], -qs[2], -qs[3] + 1e-10]),
      normalize([-qs[0] + 1e-4, -qs[1], -qs[2], -qs[3]]),
      mul(qs, [0, 1, 0, 0]),
      normalize([0.3, -0.2, 0.9, 0.1]),
    ];
    for (const qf of cases)
      for (const t of [0, 1e-9, 0.25, 0.5, 0.9, 1])
        for (const shortestArc of [true, false]) check(qs, qf, t, shortestArc);
  });

  it('slerpF32 agrees with slerp to float32 precision where the inputs are float32 numbers, on every branch', () => {
    // Inputs that are exact in float32 (so rounding the inputs cannot matter): the two results differ
    // only by float32 rounding inside, a few float32 ulps (6e-8 each) of each component.
    const f32q = (q: readonly number[]): Quat => {
      const r = q.map(Math.fround);
      return r as unknown as Quat;
    };
    const unit32 = unitQuat.map((q) => f32q(q));
    fc.assert(
      fc.property(unit32, unit32, tIn01.map(Math.fround), fc.boolean(), (qs, qf, t, shortestArc) => {
        const arc = slerpArc(qs, qf, { shortestArc });
        // Away from the antipodal ends (where float32 cannot tell ê's direction: see below).
        if (arc.sinTheta < 1e-3 && arc.theta > 1) return;
        if (Math.abs(arc.dot) < 1e-30) return; // a denormal dot rounds to 0: the tie decided apart
        const a = slerpF32(qs, qf, t, { shortestArc });
        const b = slerp(qs, qf, t, { shortestArc });
        for (let i = 0; i < 4; i++) expect(Math.abs(a[i] - b[i])).toBeLessThan(1e-6);
        expect(angleBetween(a, b)).toBeLessThan(2e-6);
      }),
      { numRuns: 400 },
    );
    // Exactly representable cases: both give the same numbers to float32 precision.
    const one: Quat = [1, 0, 0, 0];
    const i: Quat = [0, 1, 0, 0];
    const half: Quat = [0.5, 0.5, 0.5, 0.5];
    for (const [qs, qf] of [
      [one, i],
      [one, half],
      [half, [0.5, -0.5, 0.5, -0.5]],
      [one, [0.6, 0.8, 0, 0]],
      [one, [0.96, 0.28, 0, 0]], // the half-angle form (cos θ = 0.96 > 0.7)
    ] as [Quat, Quat][])
      for (const t of [0.125, 0.25, 0.5, 0.75]) {
        const a = slerpF32(qs, qf, t);
        const b = slerp(qs, qf, t);
        for (let k = 0; k < 4; k++) expect(Math.abs(a[k] - b[k])).toBeLessThan(3e-7);
        expect(isF32(a)).toBe(true);
      }
    // q_f = q_s: the constant, exactly; the antipodal circle: the same circle.
    expect(slerpF32(half, half, 0.3)).toEqual([0.5, 0.5, 0.5, 0.5]);
    const anti = slerpF32(one, [-1, 0, 0, 0], 0.25, { shortestArc: false });
    const anti64 = slerp(one, [-1, 0, 0, 0], 0.25, { shortestArc: false });
    for (let k = 0; k < 4; k++) expect(Math.abs(anti[k] - anti64[k])).toBeLessThan(1e-7);
  });

  it('the precision figure says what float32 does: direct ≈ 1e-7 rad, accumulated float32 drifts past 1e-4, float64 stays below 1e-10', () => {
    // The slerp scene's default ends and frame count (its figure and its derivation line).
    const qs = normalize([0.8, 0.6, 0, 0]);
    const qf = normalize([-0.6, 0, -0.8, 0]);
    const d = precisionDrift(qs, qf, 100_000, undefined, 26);
    const direct = Math.max(...d.direct32);
    expect(direct).toBeGreaterThan(1e-8);
    expect(direct).toBeLessThan(1e-6); // "about 1e-7 rad"
    const acc32 = d.accumulated32[d.accumulated32.length - 1];
    expect(acc32).toBeGreaterThan(1e-4);
    expect(acc32).toBeLessThan(1e-1);
    expect(acc32).toBeGreaterThan(100 * direct);
    expect(Math.max(...d.accumulated64)).toBeLessThan(1e-10);
  });

  it('precisionDrift: direct float32 stays ~1e-7 while accumulation drifts; float64 accumulation stays tiny', () => {
    const qs = normalize([0.8, 0.6, 0, 0]);
    const qf = normalize([-0.5, 0.5, 0.5, 0.5]);
    const d = precisionDrift(qs, qf, 20_000, undefined, 12);
    expect(d.frames[d.frames.length - 1]).toBe(20_000);
    expect(d.frames[0]).toBe(1);
    for (let i = 1; i < d.frames.length; i++) expect(d.frames[i]).toBeGreaterThan(d.frames[i - 1]);
    const directMax = Math.max(...d.direct32);
    expect(directMax).toBeLessThan(1e-6);
    expect(d.accumulated32[d.accumulated32.length - 1]).toBeGreaterThan(3 * directMax);
    expect(Math.max(...d.accumulated64)).toBeLessThan(1e-10);
    expect(Math.max(...d.norm64)).toBeLessThan(1e-10);
    expect(d.norm32[d.norm32.length - 1]).toBeGreaterThan(1e-7);
    expect(finiteDeep(d)).toBe(true);
    expect(() => precisionDrift(qs, qf, 0)).toThrow(RangeError);
    expect(() => precisionDrift(qs, qf, 1.5)).toThrow(RangeError);
  });

  it('precisionDrift survives degenerate ends without NaN', () => {
    const qs = normalize([0.5, 0.1, -0.7, 0.2]);
    for (const [qf, shortestArc] of [
      [qs, true],
      [negate(qs), true],
      [negate(qs), false],
      [mul(qs, [0, 1, 0, 0]), true], // qs·qf = 0, the tie
      [normalize([-qs[0], -qs[1], -qs[2] + 1e-6, -qs[3]]), false], // nearly antipodal, the long arc
      [normalize([-qs[0], -qs[1], -qs[2] + 1e-6, -qs[3]]), true],
    ] as [Quat, boolean][]) {
      expect(finiteDeep(precisionDrift(qs, qf, 500, { shortestArc }, 6))).toBe(true);
    }
  });
});
