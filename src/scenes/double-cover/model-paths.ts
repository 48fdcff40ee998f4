/**
 * The view's geometry builders, pure and allocation-free (no three.js): each fills the buffer it is
 * given and returns it, so the view computes a path or a belt strip into buffers made once, and the
 * unit tests run them in Node.
 */
import type { MutQuat, Vec3 } from '../../math';
import { BELT_SAMPLE_STRIDE, beltFrame, polarQuatDeg } from '../../math/double-cover';

const _q: MutQuat = [1, 0, 0, 0];

/** Writes _q as the i-th quaternion of `out` and −_q as the i-th of `outMinus`. */
function putPair(i: number, out: Float64Array, outMinus: Float64Array): void {
  for (let c = 0; c < 4; c++) {
    out[4 * i + c] = _q[c];
    outMinus[4 * i + c] = -_q[c];
  }
}

/**
 * The loop's path on S³: q(θ') = (cos θ'/2, sin θ'/2 u) for θ' = 0°, stepDeg, 2·stepDeg, ...
 * (`count` quaternions, flat a0, a1, a2, a3), into `out`; −q(θ') into `outMinus`. Returns `out`.
 */
export function fillLoopPath(
  u: Vec3,
  stepDeg: number,
  count: number,
  out: Float64Array,
  outMinus: Float64Array,
): Float64Array {
  if (out.length < 4 * count || outMinus.length < 4 * count)
    throw new RangeError('fillLoopPath: the buffers are too short for the number of points');
  for (let i = 0; i < count; i++) {
    polarQuatDeg(u, i * stepDeg, _q);
    putPair(i, out, outMinus);
  }
  return out;
}

/**
 * The attempt at untwisting the belt at θ = angleRad: the body's end f(τ', 1) of `beltFrame` for
 * τ' = 0, 1/(count − 1), ..., 1 (`count` ≥ 2 quaternions) into `out`, their antipodes into
 * `outMinus`. At θ = 2π it runs from −1 back to 1: the body has to turn once more. Returns `out`.
 */
export function fillAttemptPath(
  u: Vec3,
  w: Vec3,
  angleRad: number,
  count: number,
  out: Float64Array,
  outMinus: Float64Array,
): Float64Array {
  if (count < 2) throw new RangeError('fillAttemptPath: the path needs at least 2 points');
  if (out.length < 4 * count || outMinus.length < 4 * count)
    throw new RangeError('fillAttemptPath: the buffers are too short for the number of points');
  for (let i = 0; i < count; i++) {
    beltFrame(u, w, angleRad, i / (count - 1), 1, _q);
    putPair(i, out, outMinus);
  }
  return out;
}

/**
 * The belt's triangle strip from `beltCurve`'s samples: two vertices per sample (the centre ∓ half
 * the width across), both with the sample's normal, the centre line scaled to `length`. Writes
 * `positions` and `normals` (3 × 2 × (samples + 1) floats each) in place and returns `positions`.
 */
export function fillBeltStrip(
  beltSamples: Float64Array,
  samples: number,
  length: number,
  width: number,
  positions: Float32Array,
  normals: Float32Array,
): Float32Array {
  if (beltSamples.length < BELT_SAMPLE_STRIDE * (samples + 1))
    throw new RangeError('fillBeltStrip: the samples are fewer than asked for');
  if (positions.length < 6 * (samples + 1) || normals.length < 6 * (samples + 1))
    throw new RangeError('fillBeltStrip: the buffers are too short for the number of samples');
  const hw = width / 2;
  for (let i = 0; i <= samples; i++) {
    const o = BELT_SAMPLE_STRIDE * i;
    const cx = length * beltSamples[o];
    const cy = length * beltSamples[o + 1];
    const cz = length * beltSamples[o + 2];
    const ax = hw * beltSamples[o + 3];
    const ay = hw * beltSamples[o + 4];
    const az = hw * beltSamples[o + 5];
    const v = 6 * i;
    positions[v] = cx - ax;
    positions[v + 1] = cy - ay;
    positions[v + 2] = cz - az;
    positions[v + 3] = cx + ax;
    positions[v + 4] = cy + ay;
    positions[v + 5] = cz + az;
    for (let e = 0; e < 6; e += 3) {
      normals[v + e] = beltSamples[o + 6];
      normals[v + e + 1] = beltSamples[o + 7];
      normals[v + e + 2] = beltSamples[o + 8];
    }
  }
  return positions;
}
