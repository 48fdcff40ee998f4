/** fast-check arbitraries shared by the property tests. */
import fc from 'fast-check';
import { normalize, type Quat } from '../src/math';

/** Unit quaternions: four components in [−1, 1], away from zero (norm > 0.1), normalised. */
export const unitQuat: fc.Arbitrary<Quat> = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => normalize(q) as Quat);
