import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { boundingSphere, boxOfPoints, fitDistance } from '../../src/render/framing';

describe('render/framing', () => {
  it('a sphere at fitDistance spans exactly `fill` of the shorter side', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        fc.double({ min: 20, max: 90, noNaN: true }),
        fc.double({ min: 0.3, max: 3, noNaN: true }),
        fc.double({ min: 0.1, max: 1, noNaN: true }),
        (r, fov, aspect, fill) => {
          const d = fitDistance(r, fov, aspect, fill);
          // The silhouette's half-angle, projected: tan(asin(r/d)) over the shorter half-field's tan.
          const halfV = (fov * Math.PI) / 360;
          const tanShort = Math.min(Math.tan(halfV), Math.tan(halfV) * aspect);
          const share = Math.tan(Math.asin(r / d)) / tanShort;
          expect(share).toBeCloseTo(fill, 9);
        },
      ),
    );
  });
  it('a wide view is limited by its height, a tall one by its width', () => {
    expect(fitDistance(1, 45, 0.5)).toBeGreaterThan(fitDistance(1, 45, 2));
    expect(fitDistance(1, 45, 2)).toBeCloseTo(fitDistance(1, 45, 1), 12);
  });
  it('refuses a zero or non-finite radius and a fill outside (0, 1]', () => {
    expect(() => fitDistance(0, 45, 1)).toThrow(RangeError);
    expect(() => fitDistance(NaN, 45, 1)).toThrow(RangeError);
    expect(() => fitDistance(1, 45, 1, 1.5)).toThrow(RangeError);
  });
  it('boxes and their spheres', () => {
    const box = boxOfPoints([
      [0, 0, 0],
      [2, -2, 1],
    ]);
    expect(box).toEqual({ min: [0, -2, 0], max: [2, 0, 1] });
    const s = boundingSphere(box);
    expect(s.centre).toEqual([1, -1, 0.5]);
    expect(s.radius).toBeCloseTo(1.5, 12);
    expect(() => boxOfPoints([])).toThrow(RangeError);
  });
});
