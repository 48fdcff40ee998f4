/**
 * The `screw` scene's model against src/math, computed here: ScLERP's σ(t) and pose, the helix (its
 * axis is Δ's screw axis; the marked point keeps its distance to the axis while its angle and height
 * grow linearly in t, at constant speed), σ and −σ as one motion and the long way, the product as the
 * composed 4x4, the reflections that make Δ and the query that opens the reflections scene at them,
 * and the candy wrapper's pinch measured (LBS against DQS), with an independent check of the
 * collapse. Plus the definition, `derived`, the derivation's steps and the spoken sentence.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  composeReflections,
  dualQuatConj,
  dualQuatFromRotationTranslation,
  dualQuatMul,
  dualQuatToMatrix4,
  dualQuatToRotationTranslation,
  dualQuatToScrew,
  dualQuatTransformPoint,
  fromAxisAngle,
  mat4Mul,
  mat4MulPoint,
  rotate,
  sameMotion,
  sclerp,
  slerp,
  type Vec3,
} from '../../src/math';
import { validateParam } from '../../src/app/params';
import type { ParamValue, SceneState } from '../../src/kit/types';
import { chiralBodyMarkers } from '../../src/render/chiral-body';
import screwScene from '../../src/scenes/screw/index';
import { PARAMS, STEPS, type Params } from '../../src/scenes/screw/params';
import { PARAMS as REFLECTIONS_PARAMS } from '../../src/scenes/reflections/params';
import * as scene from '../../src/scenes/screw/scene';
import { extentOf, viewDirectionOf, type ScrewSnapshot } from '../../src/scenes/screw/model';
import {
  BODY_SCALE,
  MARKER,
  SAMPLES,
  createSample,
  pathModel,
  sampleAt,
} from '../../src/scenes/screw/model-path';
import {
  BAR_HALF,
  BEND_DEG,
  JOINT,
  RIG,
  STATIONS,
  RING,
  blendModel,
  ringArea,
} from '../../src/scenes/screw/model-blend';
import { unitQuat } from '../arbitraries';
import { defaultsOf, maxDiff, sceneState, snapshotOf } from './helpers';

const state = (params: Record<string, ParamValue> = {}, extra: Partial<SceneState> = {}): ScrewSnapshot =>
  snapshotOf(scene, sceneState(defaultsOf(PARAMS), params, extra) as SceneState<Params>);

const vec = fc.tuple(
  fc.double({ min: -3, max: 3, noNaN: true }),
  fc.double({ min: -3, max: 3, noNaN: true }),
  fc.double({ min: -3, max: 3, noNaN: true }),
);
const t01 = fc.double({ min: 0, max: 1, noNaN: true });
const pose = fc.record({ q: unitQuat, t: vec });

const sub = (a: ArrayLike<number>, b: ArrayLike<number>): number[] => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot3 = (a: ArrayLike<number>, b: ArrayLike<number>): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len3 = (a: ArrayLike<number>): number => Math.hypot(a[0], a[1], a[2]);
const neg = (s: ArrayLike<number>): number[] => Array.from(s, (x) => -x);

/** Every number anywhere in x is finite (a null stands for an infinite pitch only). */
function finiteDeep(x: unknown, path = '$'): string[] {
  if (typeof x === 'number') return Number.isFinite(x) ? [] : [path];
  if (Array.isArray(x)) return x.flatMap((v, i) => finiteDeep(v, `${path}[${i}]`));
  if (x && typeof x === 'object') return Object.entries(x).flatMap(([k, v]) => finiteDeep(v, `${path}.${k}`));
  return [];
}

describe('screw scene: definition', () => {
  it('is scene 7 with six steps, its parameters of the documented kinds, every preset valid', () => {
    expect(screwScene.id).toBe('screw');
    expect(screwScene.order).toBe(7);
    expect(screwScene.steps).toHaveLength(6);
    expect(Object.keys(PARAMS).sort()).toEqual(
      ['play', 'qa', 'qb', 'speed', 't', 'ta', 'tb', 'twist'].sort(),
    );
    expect(PARAMS.qa).toMatchObject({ kind: 'quat', nonzero: true, normalize: true });
    expect(PARAMS.qb).toMatchObject({ kind: 'quat', nonzero: true, normalize: true });
    expect(PARAMS.ta).toMatchObject({ kind: 'vec3' });
    expect(PARAMS.t).toMatchObject({ kind: 'number', min: 0, max: 1 });
    expect(PARAMS.twist).toMatchObject({ kind: 'number', min: 0, max: 180 });
    for (const q of [PARAMS.qa.default, PARAMS.qb.default]) expect(Math.hypot(...q)).toBeCloseTo(1, 4);
    for (const s of STEPS)
      for (const [name, value] of Object.entries(s.preset ?? {})) {
        const spec = (PARAMS as Record<string, (typeof PARAMS)[keyof typeof PARAMS]>)[name];
        expect(validateParam(name, spec, value).ok, `${s.title.en}: ${name}`).toBe(true);
      }
  });

  it('marks the reflections scene’s traced point: the tip of the F’s top bar', () => {
    expect([...MARKER]).toEqual(chiralBodyMarkers(BODY_SCALE).barTip);
  });
});

describe('screw scene: ScLERP and the pose at t', () => {
  it('derived.dualQuaternion is sclerp(σ_A, σ_B, t), its pose the rotation and translation of it', () => {
    fc.assert(
      fc.property(pose, pose, t01, (a, b, t) => {
        const snap = state({ qa: a.q, ta: a.t, qb: b.q, tb: b.t, t });
        const d = scene.derive(snap);
        const sa = dualQuatFromRotationTranslation(a.q, a.t);
        const sb = dualQuatFromRotationTranslation(b.q, b.t);
        const s = sclerp(sa, sb, t);
        expect(maxDiff(d.dualQuaternion as number[], s)).toBeLessThan(1e-12);
        const rt = dualQuatToRotationTranslation(s);
        const p = d.poseAt as { rotation: number[]; translation: number[]; t: number };
        expect(p.t).toBe(t);
        expect(maxDiff(p.rotation, rt.rotation)).toBeLessThan(1e-12);
        expect(maxDiff(p.translation, rt.translation)).toBeLessThan(1e-12);
        expect(maxDiff(d.quaternion as number[], rt.rotation)).toBeLessThan(1e-12);
        expect(finiteDeep(d)).toEqual([]);
      }),
      { numRuns: 60 },
    );
  });

  it('at t = 0 the body is at A, at t = 1 at B; SLERP + LERP reaches the same ends', () => {
    fc.assert(
      fc.property(pose, pose, (a, b) => {
        const m = pathModel(a.q, a.t, b.q, b.t);
        const s = sampleAt(m, 0, createSample());
        expect(
          maxDiff(s.point, dualQuatTransformPoint(dualQuatFromRotationTranslation(a.q, a.t), MARKER)),
        ).toBeLessThan(1e-12);
        sampleAt(m, 1, s);
        const atB = dualQuatTransformPoint(dualQuatFromRotationTranslation(b.q, b.t), MARKER);
        expect(maxDiff(s.point, atB)).toBeLessThan(1e-9);
        expect(maxDiff(s.lerpPoint, atB)).toBeLessThan(1e-9);
        expect(maxDiff(s.longPoint, atB)).toBeLessThan(1e-9);
        expect(maxDiff(s.lerpRotation, slerp(a.q, b.q, 1))).toBeLessThan(1e-12);
      }),
      { numRuns: 60 },
    );
  });
});

describe('screw scene: the helix', () => {
  it('its axis is the screw axis of Δ = σ_B σ̄_A: every σ(t) σ̄_A turns about the same line', () => {
    fc.assert(
      fc.property(pose, pose, fc.double({ min: 0.05, max: 0.95, noNaN: true }), (a, b, t) => {
        const m = pathModel(a.q, a.t, b.q, b.t);
        fc.pre(m.screw.angleRad > 0.05);
        const s = sampleAt(m, t, createSample());
        const part = dualQuatToScrew(dualQuatMul(s.sigma, dualQuatConj(m.sigmaA)));
        // Δ is σ_B σ̄_A (or −σ_B σ̄_A: one motion) and its screw is the model's.
        const whole = dualQuatToScrew(dualQuatMul(m.end, dualQuatConj(m.sigmaA)));
        expect(maxDiff(whole.axisDirection, m.screw.axisDirection)).toBeLessThan(1e-12);
        expect(Math.abs(dot3(part.axisDirection, m.screw.axisDirection))).toBeGreaterThan(1 - 1e-9);
        expect(maxDiff(part.axisPoint, m.screw.axisPoint)).toBeLessThan(1e-7 * (1 + len3(m.screw.axisPoint)));
        expect(part.angleRad).toBeCloseTo(t * m.screw.angleRad, 9);
        expect(part.slide).toBeCloseTo(t * m.screw.slide, 8);
      }),
      { numRuns: 80 },
    );
  });

  it('the marked point’s ScLERP trail keeps its distance to the axis; its angle and height grow linearly in t', () => {
    fc.assert(
      fc.property(pose, pose, (a, b) => {
        const m = pathModel(a.q, a.t, b.q, b.t);
        fc.pre(m.screw.angleRad > 0.05);
        const u = m.screw.axisDirection;
        const p0 = m.screw.axisPoint;
        const e = sub(m.markerA, p0);
        const eh = dot3(e, u);
        const e0 = [e[0] - eh * u[0], e[1] - eh * u[1], e[2] - eh * u[2]];
        const r = len3(e0);
        fc.pre(r > 0.05);
        expect(m.radius).toBeCloseTo(r, 12);
        for (let k = 0; k < SAMPLES; k += 10) {
          const t = k / (SAMPLES - 1);
          const x = sub(m.trails.sclerp.subarray(3 * k, 3 * k + 3), p0);
          const h = dot3(x, u);
          const w = [x[0] - h * u[0], x[1] - h * u[1], x[2] - h * u[2]];
          expect(len3(w)).toBeCloseTo(r, 9);
          expect(h - eh).toBeCloseTo(t * m.screw.slide, 9);
          const c = [e0[1] * w[2] - e0[2] * w[1], e0[2] * w[0] - e0[0] * w[2], e0[0] * w[1] - e0[1] * w[0]];
          // The angle about u from the start, compared modulo 2π (θ = π is reported as ±π).
          const off = Math.atan2(dot3(c, u), dot3(e0, w)) - t * m.screw.angleRad;
          expect(Math.abs(Math.atan2(Math.sin(off), Math.cos(off)))).toBeLessThan(1e-9);
        }
      }),
      { numRuns: 60 },
    );
  });

  it('runs at constant speed √((rθ)² + h²), where SLERP + LERP does not (the default poses)', () => {
    fc.assert(
      fc.property(pose, pose, (a, b) => {
        const m = pathModel(a.q, a.t, b.q, b.t);
        const [lo, hi] = m.speedRange.sclerp;
        expect(hi - lo).toBeLessThan(1e-6 * (1 + hi));
        expect(Math.abs(hi - m.helixSpeed)).toBeLessThan(1e-6 * (1 + hi));
      }),
      { numRuns: 40 },
    );
    const d = pathModel(PARAMS.qa.default, PARAMS.ta.default, PARAMS.qb.default, PARAMS.tb.default);
    expect(d.speedRange.lerp[1] - d.speedRange.lerp[0]).toBeGreaterThan(1);
    // The speed of SLERP + LERP at t, by its formula: |θ u × R(t) m + (t_B − t_A)|.
    const snap = state({ t: 0.3 });
    const rm = rotate(slerp(d.qa, d.qb, 0.3), MARKER);
    const u = d.screw.axisDirection;
    const th = d.screw.angleRad;
    const v = [
      th * (u[1] * rm[2] - u[2] * rm[1]) + d.tb[0] - d.ta[0],
      th * (u[2] * rm[0] - u[0] * rm[2]) + d.tb[1] - d.ta[1],
      th * (u[0] * rm[1] - u[1] * rm[0]) + d.tb[2] - d.ta[2],
    ];
    expect(snap.model.speeds.lerp).toBeCloseTo(len3(v), 6);
    expect(snap.model.speeds.sclerp).toBeCloseTo(d.helixSpeed, 6);
  });
});

describe('screw scene: σ and −σ', () => {
  it('σ and −σ give the same pose; ScLERP takes the short way, the other sign turns 2π − θ the other way', () => {
    fc.assert(
      fc.property(pose, pose, t01, (a, b, t) => {
        const snap = state({ qa: a.q, ta: a.t, qb: b.q, tb: b.t, t });
        const m = snap.model.path;
        expect(maxDiff(dualQuatToMatrix4(m.sigmaB), dualQuatToMatrix4(m.minusB))).toBeLessThan(1e-12);
        expect(sameMotion(m.sigmaB, m.minusB)).toBe(true);
        const d = scene.derive(snap).sign as { sameMotion: boolean; flipped: boolean; dot: number };
        expect(d.sameMotion).toBe(true);
        expect(d.flipped).toBe(d.dot < 0);
        expect(m.screw.angleRad).toBeLessThanOrEqual(Math.PI + 1e-12);
        expect(m.longAngleRad).toBeCloseTo(2 * Math.PI - m.screw.angleRad, 12);
        // Storing −q_B instead of q_B changes no pose and no path.
        const flipped = state({ qa: a.q, ta: a.t, qb: neg(b.q), tb: b.t, t });
        expect(maxDiff(flipped.model.sample.point, snap.model.sample.point)).toBeLessThan(1e-9);
        expect(maxDiff(flipped.model.sample.longPoint, snap.model.sample.longPoint)).toBeLessThan(1e-9);
      }),
      { numRuns: 60 },
    );
  });

  it('the long way keeps the axis and the slide and turns θ − 2π', () => {
    const m = state({ t: 0.5 }).model.path;
    const s = sampleAt(m, 0.5, createSample());
    const part = dualQuatToScrew(dualQuatMul(s.longSigma, dualQuatConj(m.sigmaA)));
    // Half of 2π − θ about −u is a turn of π − θ/2, reported as an angle in (0, π] about ±u.
    expect(Math.abs(dot3(part.axisDirection, m.screw.axisDirection))).toBeGreaterThan(1 - 1e-9);
    expect(part.angleRad).toBeCloseTo(Math.PI - m.screw.angleRad / 2, 9);
    expect(part.slide * Math.sign(dot3(part.axisDirection, m.screw.axisDirection))).toBeCloseTo(
      m.screw.slide / 2,
      9,
    );
  });
});

describe('screw scene: composing is multiplying', () => {
  it('σ₂σ₁ has the 4x4 M₂M₁ and σ₁σ₂ has M₁M₂; they differ for the default poses', () => {
    fc.assert(
      fc.property(pose, pose, (a, b) => {
        const m = state({ qa: a.q, ta: a.t, qb: b.q, tb: b.t }).model;
        const c = m.poses.compose;
        expect(maxDiff(dualQuatToMatrix4(c.ba), mat4Mul(m.poses.matB, m.poses.matA))).toBeLessThan(1e-9);
        expect(maxDiff(dualQuatToMatrix4(c.ab), mat4Mul(m.poses.matA, m.poses.matB))).toBeLessThan(1e-9);
      }),
      { numRuns: 60 },
    );
    const d = scene.derive(state({}, { step: 2 })).compose as { commute: boolean; gap: number };
    expect(d.commute).toBe(false);
    expect(d.gap).toBeGreaterThan(1);
    // Two screws about one axis commute.
    const q1 = fromAxisAngle([0, 0, 1], 0.7);
    const q2 = fromAxisAngle([0, 0, 1], -1.9);
    const same = scene.derive(state({ qa: q1, ta: [0, 0, 0.4], qb: q2, tb: [0, 0, -1] })).compose as {
      commute: boolean;
    };
    expect(same.commute).toBe(true);
  });
});

describe('screw scene: the same motion from reflections', () => {
  it('the planes compose to Δ’s 4x4, and the query opens the reflections scene with valid values', () => {
    fc.assert(
      fc.property(pose, pose, (a, b) => {
        const m = state({ qa: a.q, ta: a.t, qb: b.q, tb: b.t }).model;
        const r = m.poses.reflections;
        expect([0, 2, 4]).toContain(r.planes.length);
        const want = dualQuatToMatrix4(m.path.delta);
        const got = composeReflections(r.planes);
        // Near a pure translation the axis (and the planes through it) is far away: scale by the offsets.
        const far = Math.max(1, ...r.planes.map((pl) => Math.abs(pl.offset)));
        expect(maxDiff(got, want)).toBeLessThan(1e-9 * far);
        if (r.query === null) {
          expect(r.planes.length === 0 || r.planes.some((p) => Math.abs(p.offset) > 5)).toBe(true);
          return;
        }
        const q = new URLSearchParams(r.query.slice(1));
        expect(q.get('scene')).toBe('reflections');
        expect(Number(q.get('count'))).toBe(r.planes.length);
        expect(q.get('t')).toBe('1');
        const specs = REFLECTIONS_PARAMS as Record<
          string,
          (typeof REFLECTIONS_PARAMS)[keyof typeof REFLECTIONS_PARAMS]
        >;
        for (const [name, value] of q)
          if (name in specs)
            expect(validateParam(name, specs[name], value).ok, `${name}=${value}`).toBe(true);
        // Rebuilt from the URL's six digits, the planes still make Δ.
        const planes = r.planes.map((_, i) => ({
          normal: q
            .get(`n${i + 1}`)!
            .split(',')
            .map(Number) as unknown as Vec3,
          offset: Number(q.get(`d${i + 1}`)),
        }));
        expect(maxDiff(composeReflections(planes), want)).toBeLessThan(1e-4);
      }),
      { numRuns: 60 },
    );
  });

  it('the defaults need four planes, opened at the reflections scene’s screw step', () => {
    const r = state().model.poses.reflections;
    expect(r.planes).toHaveLength(4);
    expect(r.query).toMatch(/^\?scene=reflections&count=4&n1=.*&step=5$/);
  });

  it('a rotation needs two planes, the identity none (no link)', () => {
    const rot = state({
      qa: [1, 0, 0, 0],
      ta: [0, 0, 0],
      qb: fromAxisAngle([0, 0, 1], 1),
      tb: [0, 0, 0],
    }).model;
    expect(rot.poses.reflections.planes).toHaveLength(2);
    expect(rot.poses.reflections.query).toMatch(/count=2.*step=2$/);
    const id = state({ qb: PARAMS.qa.default, tb: PARAMS.ta.default }).model;
    expect(id.poses.reflections.planes).toHaveLength(0);
    expect(id.poses.reflections.query).toBeNull();
    expect(finiteDeep(scene.derive(state({ qb: PARAMS.qa.default, tb: PARAMS.ta.default })))).toEqual([]);
  });
});

describe('screw scene: blending (the candy wrapper)', () => {
  it('at a twist of 180° LBS flattens the joint’s cross-section (area 0) and loses volume; DQS keeps every cross-section', () => {
    const b = blendModel(180);
    expect(b.lbs.jointArea).toBeLessThan(1e-6);
    expect(b.lbs.minArea).toBeLessThan(1e-6);
    expect(b.lbs.volume).toBeLessThan(0.8);
    for (let i = 0; i < STATIONS; i++) expect(Math.abs(b.dqs.areas[i] - 1)).toBeLessThan(1e-6);
    expect(b.dqs.volume).toBeGreaterThan(0.99);
    expect(b.dqs.volume).toBeLessThan(1.01);
    const d = scene.derive(state({ twist: 180 }, { step: 6 })).blend as {
      lbs: { jointArea: number; volume: number };
      dqs: { jointArea: number; volume: number };
    };
    expect(d.lbs.jointArea).toBeLessThan(1e-6);
    expect(d.dqs.jointArea).toBeCloseTo(1, 6);
    expect(d.dqs.volume - d.lbs.volume).toBeGreaterThan(0.2);
  });

  it('the pinch grows with the twist; untwisted, only the 30° bend costs LBS a little (cos 15°)', () => {
    let last = Infinity;
    for (const twist of [0, 45, 90, 135, 180]) {
      const b = blendModel(twist);
      expect(b.lbs.jointArea).toBeLessThan(last + 1e-12);
      last = b.lbs.jointArea;
      expect(b.dqs.minArea).toBeGreaterThan(1 - 1e-6);
    }
    expect(blendModel(0).lbs.jointArea).toBeCloseTo(Math.cos((BEND_DEG * Math.PI) / 360), 6);
  });

  it('the collapse, checked without the model’s blend: ½ (x + M₂x) puts the joint ring on one line', () => {
    // M₂: twist 180° about x, then bend about y through the joint J, as 4x4s of src/math.
    const q = fromAxisAngle([0, -1, 0], (BEND_DEG * Math.PI) / 180);
    const qt = fromAxisAngle([1, 0, 0], Math.PI);
    const rot = dualQuatToMatrix4(
      dualQuatMul(
        dualQuatFromRotationTranslation(q, [0, 0, 0]),
        dualQuatFromRotationTranslation(qt, [0, 0, 0]),
      ),
    );
    const toJ = dualQuatToMatrix4(dualQuatFromRotationTranslation([1, 0, 0, 0], JOINT));
    const fromJ = dualQuatToMatrix4(dualQuatFromRotationTranslation([1, 0, 0, 0], [-JOINT[0], 0, 0]));
    const m2 = mat4Mul(toJ, mat4Mul(rot, fromJ));
    const ring: number[][] = [];
    for (let j = 0; j < RING; j++) {
      const phi = (2 * Math.PI * j) / RING;
      const x: Vec3 = [BAR_HALF, 0.36 * Math.cos(phi), 0.36 * Math.sin(phi)];
      const y = mat4MulPoint(m2, x);
      ring.push([0.5 * (x[0] + y[0]), 0.5 * (x[1] + y[1]), 0.5 * (x[2] + y[2])]);
    }
    // All on one line: every (p_j − p_0) × (p_1 − p_0) is 0.
    const d1 = sub(ring[1], ring[0]);
    for (const p of ring) {
      const d = sub(p, ring[0]);
      expect(
        len3([d[1] * d1[2] - d[2] * d1[1], d[2] * d1[0] - d[0] * d1[2], d[0] * d1[1] - d[1] * d1[0]]),
      ).toBeLessThan(1e-12);
    }
    // And the model's LBS joint ring is that ring (float32 buffers).
    const lbs = blendModel(180).frame.lbs;
    const mid = (STATIONS - 1) / 2;
    for (let j = 0; j < RING; j++)
      expect(
        maxDiff(Array.from(lbs.subarray(3 * (mid * RING + j), 3 * (mid * RING + j) + 3)), ring[j]),
      ).toBeLessThan(1e-6);
    expect(ringArea(lbs, mid)).toBeLessThan(1e-6 * RIG.restArea);
  });

  it('the rest bar is a closed tube: its volume is the prism of its cross-section', () => {
    expect(RIG.restVolume).toBeCloseTo(RIG.restArea * 2 * BAR_HALF, 9);
  });
});

describe('screw scene: the framing', () => {
  it('the step’s box holds what the step shows, and the camera never looks along its up axis', () => {
    fc.assert(
      fc.property(pose, pose, fc.integer({ min: 1, max: 5 }), (a, b, step) => {
        const m = state({ qa: a.q, ta: a.t, qb: b.q, tb: b.t }, { step }).model;
        const box = extentOf(m, step);
        const c = [0, 1, 2].map((i) => (box.min[i] + box.max[i]) / 2);
        const r = (Math.sqrt(3) * (box.max[0] - box.min[0])) / 2;
        expect(len3(sub(m.path.ta, c))).toBeLessThanOrEqual(r + 1e-9);
        if (step >= 3)
          for (let k = 0; k < SAMPLES; k += 6)
            expect(len3(sub(m.path.trails.sclerp.subarray(3 * k, 3 * k + 3), c))).toBeLessThanOrEqual(
              r + 1e-9,
            );
        const d = viewDirectionOf(m, step);
        expect(Math.abs(d[2]) / len3(d)).toBeLessThanOrEqual(0.95);
      }),
      { numRuns: 60 },
    );
  });
});

describe('screw scene: derivation and the spoken sentence', () => {
  it('each step highlights its own lines, with the state’s numbers', () => {
    for (const step of [1, 2, 3, 4, 5, 6]) {
      const lines = scene.derivation(state({}, { step }));
      expect(lines.filter((l) => l.highlight).length, `step ${step}`).toBeGreaterThan(0);
    }
    const s1 = scene.derivation(state({}, { step: 1 }));
    expect(s1.filter((l) => l.highlight).some((l) => l.tex.includes('0.906'))).toBe(true);
    const s6 = scene.derivation(state({ twist: 180 }, { step: 6 }));
    expect(s6.find((l) => l.highlight)!.note!.en).toMatch(/keeps 0\.0% of its area/);
  });

  it('each step’s first line (stage mode’s caption) is its key formula, at most two rows', () => {
    for (const step of [1, 2, 3, 4, 5, 6]) {
      const first = scene.derivation(state({}, { step })).find((l) => l.highlight)!;
      expect(first.tex.split('\\\\').length, `step ${step}: ${first.tex}`).toBeLessThanOrEqual(2);
    }
  });

  it('says the current step’s claim in both languages', () => {
    for (const step of [1, 2, 3, 4, 5, 6])
      for (const lang of ['en', 'es'] as const) {
        const text = scene.describe(state({ twist: 180 }, { step, lang }));
        expect(text.length, `step ${step} ${lang}`).toBeGreaterThan(30);
        expect(text).toMatch(/\d/);
      }
    expect(scene.describe(state({ twist: 180 }, { step: 6 }))).toMatch(/0\.0%.*100\.0%/);
    expect(scene.describe(state({}, { step: 3 }))).toMatch(/140\.0°/);
  });
});
