/** The screen-reader sentence for the state, and the plain readouts it is built from. */
import { fill, fmt, fmtDeg, fmtQuat, fmtVec } from '../../kit/format';
import type { Complex } from '../../math';
import type { StereoSnapshot } from './model';
import { PANEL, DESCRIBE } from './strings';

/** A complex number in plain text: 0.5 + 0.2i, ∞ for null. */
export function fmtComplex(z: Complex | null, digits = 3): string {
  if (z === null) return '∞';
  const re = fmt(z[0], digits);
  const im = fmt(Math.abs(z[1]), digits);
  if (im === '0') return re;
  if (re === '0') return `${z[1] < 0 ? '−' : ''}${im}i`;
  return `${re} ${z[1] < 0 ? '−' : '+'} ${im}i`;
}

export function describe(snap: StereoSnapshot): string {
  const m = snap.model;
  const L = snap.lang;
  switch (snap.step) {
    case 1:
      return fill(DESCRIBE.s1[L], {
        x: fmtVec(m.s1.x),
        t: m.s1.image === null ? DESCRIBE.infinity[L] : fmt(m.s1.image),
      });
    case 2: {
      const img = m.circle.image;
      return fill(DESCRIBE.s2[L], {
        n: fmtVec(m.circle.normal),
        d: fmt(m.circle.offset),
        image:
          img.kind === 'circle'
            ? fill(DESCRIBE.circleImage[L], { c: fmtComplex(img.centre), r: fmt(img.radius) })
            : DESCRIBE.lineImage[L],
      });
    }
    case 3:
      return fill(DESCRIBE.s3[L], {
        q: fmtQuat(m.q),
        angle: fmtDeg(m.angleRad),
        u: fmtVec(m.axis),
        // z (k read as i) is the map's a, and w its −b
        z: fmtComplex([m.mobius[0], m.mobius[1]]),
        w: fmtComplex([-m.mobius[2], -m.mobius[3]]),
        fixed: m.fixedPoints
          ? `${fmtComplex(m.fixedPoints[0])}, ${fmtComplex(m.fixedPoints[1])}`
          : DESCRIBE.identity[L],
      });
    case 4:
      return fill(DESCRIBE.s4[L], {
        c: fmtComplex(m.centre),
        alpha: fmtDeg(m.centreTurnRad),
        left: (m.euclidean ? PANEL.euclideanYes : PANEL.euclideanNo)[L],
      });
    default:
      return fill(DESCRIBE.s5[L], { n: m.base.length });
  }
}
