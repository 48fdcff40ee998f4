/**
 * The double-cover view's allocation-free builders (src/scenes/double-cover/paths.ts) and the S³
 * trace's `reveal`, in Node: each builder writes the buffer it is given, returns that same buffer,
 * and gives what the view used to compute inline per frame.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Vec3 } from '../../src/math';
import {
  BELT_SAMPLE_STRIDE,
  beltCurve,
  beltFrame,
  perpendicularTowards,
  polarQuatDeg,
  unitAxis,
} from '../../src/math/double-cover';
import { createS3Frame, createS3Trace } from '../../src/render/s3-frame';
import { fillAttemptPath, fillBeltStrip, fillLoopPath } from '../../src/scenes/double-cover/model-paths';

const axisArb = fc
  .tuple(
    fc.double({ min: -3, max: 3, noNaN: true }),
    fc.double({ min: -3, max: 3, noNaN: true }),
    fc.double({ min: -3, max: 3, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-2)
  .map((a) => unitAxis(a as Vec3));

describe('fillLoopPath', () => {
  it('writes q(θ′) and −q(θ′) into the given buffers and returns the first', () => {
    fc.assert(
      fc.property(axisArb, fc.double({ min: 0.1, max: 4, noNaN: true }), (u, step) => {
        const out = new Float64Array(4 * 50);
        const minus = new Float64Array(4 * 50);
        expect(fillLoopPath(u, step, 50, out, minus)).toBe(out);
        for (let i = 0; i < 50; i++) {
          const q = polarQuatDeg(u, i * step);
          for (let c = 0; c < 4; c++) {
            expect(out[4 * i + c]).toBe(q[c]);
            expect(minus[4 * i + c]).toBe(-q[c]);
          }
        }
      }),
    );
  });

  it('refuses buffers that are too short', () => {
    expect(() => fillLoopPath([0, 0, 1], 1, 10, new Float64Array(39), new Float64Array(40))).toThrow(
      RangeError,
    );
  });
});

describe('fillAttemptPath', () => {
  it('is the body end f(τ′, 1) of beltFrame, from −1 back to 1 at 360°', () => {
    fc.assert(
      fc.property(axisArb, (u) => {
        const w = perpendicularTowards(u, [1, 0, 0]);
        const out = new Float64Array(4 * 61);
        const minus = new Float64Array(4 * 61);
        expect(fillAttemptPath(u, w, 2 * Math.PI, 61, out, minus)).toBe(out);
        for (let i = 0; i < 61; i++) {
          const q = beltFrame(u, w, 2 * Math.PI, i / 60, 1);
          for (let c = 0; c < 4; c++) {
            expect(out[4 * i + c]).toBe(q[c]);
            expect(minus[4 * i + c]).toBe(-q[c]);
          }
        }
        expect(out[0]).toBeCloseTo(-1, 12);
        expect(out[4 * 60]).toBeCloseTo(1, 12);
      }),
    );
  });

  it('needs two points and long enough buffers', () => {
    const b = new Float64Array(8);
    expect(() => fillAttemptPath([0, 0, 1], [1, 0, 0], 1, 1, b, b)).toThrow(RangeError);
    expect(() => fillAttemptPath([0, 0, 1], [1, 0, 0], 1, 3, b, b)).toThrow(RangeError);
  });
});

describe('fillBeltStrip', () => {
  it('gives the strip the view computed inline: centre ∓ half the width across, the normal twice', () => {
    fc.assert(
      fc.property(
        axisArb,
        fc.double({ min: 0, max: 4 * Math.PI, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (u, angle, tau) => {
          const n = 24;
          const samples = new Float64Array(BELT_SAMPLE_STRIDE * (n + 1));
          const w = perpendicularTowards(u, [1, 0, 0]);
          beltCurve(u, w, angle, tau, { along: [0, 0, -1], across: [1, 0, 0] }, n, 1.6, samples);
          const positions = new Float32Array(6 * (n + 1));
          const normals = new Float32Array(6 * (n + 1));
          expect(fillBeltStrip(samples, n, 3, 0.55, positions, normals)).toBe(positions);
          const expectP = new Float32Array(6 * (n + 1));
          const expectN = new Float32Array(6 * (n + 1));
          for (let i = 0; i <= n; i++) {
            const o = BELT_SAMPLE_STRIDE * i;
            for (let k = 0; k < 3; k++) {
              expectP[6 * i + k] = 3 * samples[o + k] - 0.275 * samples[o + 3 + k];
              expectP[6 * i + 3 + k] = 3 * samples[o + k] + 0.275 * samples[o + 3 + k];
              expectN[6 * i + k] = samples[o + 6 + k];
              expectN[6 * i + 3 + k] = samples[o + 6 + k];
            }
          }
          expect(positions).toEqual(expectP);
          expect(normals).toEqual(expectN);
        },
      ),
      { numRuns: 50 },
    );
  });

  it('refuses buffers that are too short', () => {
    const samples = new Float64Array(BELT_SAMPLE_STRIDE * 5);
    expect(() => fillBeltStrip(samples, 4, 1, 1, new Float32Array(29), new Float32Array(30))).toThrow(
      RangeError,
    );
    expect(() => fillBeltStrip(samples, 5, 1, 1, new Float32Array(36), new Float32Array(36))).toThrow(
      RangeError,
    );
  });
});

describe('S3Trace.reveal', () => {
  it('draws exactly the segments setPath draws for that many points, without recomputing', () => {
    const frame = createS3Frame({ bound: 2.4 });
    const whole = createS3Trace(frame, { color: '#000', maxPoints: 721 });
    const prefix = createS3Trace(frame, { color: '#000', maxPoints: 721 });
    fc.assert(
      fc.property(axisArb, fc.integer({ min: 0, max: 721 }), (u, count) => {
        const quats = new Float64Array(4 * 721);
        fillLoopPath(u, 1, 721, quats, new Float64Array(4 * 721));
        whole.setPath(quats, 721);
        whole.reveal(count);
        prefix.setPath(quats, count);
        expect(whole.segmentCount()).toBe(prefix.segmentCount());
      }),
      { numRuns: 60 },
    );
    whole.dispose();
    prefix.dispose();
    frame.dispose();
  });
});
